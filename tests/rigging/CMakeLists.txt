set(rigging_test_sources rig_test_scenes.cpp rebind_budget_test.cpp rebind_scenes_test.cpp rebind_test.cpp skinning_test.cpp)
set(rigging_test_libs goldbridge_core_rigging)
# Real skins come from the corpus glTF files.
if(TARGET goldbridge_import_gltf)
  list(APPEND rigging_test_sources rebind_real_skins_test.cpp)
  list(APPEND rigging_test_libs goldbridge_import_gltf)
endif()
gb_add_test(NAME test_rigging SOURCES ${rigging_test_sources} LIBS ${rigging_test_libs})
