gb_add_test(NAME test_mdl
  SOURCES
    anim_decode_test.cpp
    pose_test.cpp
    mdl_corpus_test.cpp
    mdl_hostile_test.cpp
    mdl_non_finite_test.cpp
    mdl_to_scene_test.cpp
  LIBS goldbridge_import_mdl goldbridge_mdl_format)
