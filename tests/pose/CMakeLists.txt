gb_add_test(NAME test_pose
  SOURCES pose_test.cpp model_vs_model.cpp model_vs_source.cpp source_pose.cpp
  LIBS goldbridge_import_qc goldbridge_import_mdl goldbridge_export_mdl goldbridge_mdl_format)
