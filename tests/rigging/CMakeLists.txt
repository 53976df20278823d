set(rigging_test_sources
  helper_name_test.cpp
  rebind_budget_test.cpp
  rebind_scenes_test.cpp
  rebind_test.cpp
  rig_test_scenes.cpp
  skinning_test.cpp
)
set(rigging_test_libs goldbridge_core_rigging)
# Real skins come from glTF files: the corpus and fixtures/blender.
if(TARGET goldbridge_import_gltf)
  list(APPEND rigging_test_sources rebind_real_skins_test.cpp)
  list(APPEND rigging_test_libs goldbridge_import_gltf)
endif()
gb_add_test(NAME test_rigging SOURCES ${rigging_test_sources} LIBS ${rigging_test_libs})
