# libFuzzer targets (clang only): cmake -DCMAKE_CXX_COMPILER=clang++ -DGOLDBRIDGE_FUZZ=ON.
# The whole build then carries AddressSanitizer and UndefinedBehaviorSanitizer.
# fuzz/README.md: seeds (fuzz/make_seeds.sh), run commands and the recorded long runs.
set(fuzz_readers smd bmp mdl qc gltf assimp)
foreach(target IN LISTS fuzz_readers)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE goldbridge_import_${target})
endforeach()

# Every fuzz target at once, for scripts/sanitize.sh.
add_custom_target(goldbridge_fuzz_targets)
foreach(target IN LISTS fuzz_readers)
  add_dependencies(goldbridge_fuzz_targets fuzz_${target})
endforeach()
