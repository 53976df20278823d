set(rigging_test_sources
  helper_name_test.cpp
  rebind_budget_test.cpp
  rebind_scenes_test.cpp
  rebind_test.cpp
  rig_test_scenes.cpp
  skinning_test.cpp
  rebind_real_skins_test.cpp # real skins from glTF files: the corpus and fixtures/blender
)
set(rigging_test_libs goldbridge_core_rigging goldbridge_import_gltf)
gb_add_test(NAME test_rigging SOURCES ${rigging_test_sources} LIBS ${rigging_test_libs})
