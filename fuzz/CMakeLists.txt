# libFuzzer targets (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DGOLDBRIDGE_FUZZ=ON.
# The whole build then carries AddressSanitizer and UndefinedBehaviorSanitizer.
foreach(target IN ITEMS smd bmp mdl qc)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_smd PRIVATE goldbridge_import_smd)
target_link_libraries(fuzz_bmp PRIVATE goldbridge_import_bmp)
target_link_libraries(fuzz_mdl PRIVATE goldbridge_import_mdl)
target_link_libraries(fuzz_qc PRIVATE goldbridge_import_qc)
