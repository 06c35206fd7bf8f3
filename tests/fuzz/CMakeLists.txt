# Fuzz harnesses of the scene loaders (scripts/fuzz.sh; docs/fuzzing.md): one libFuzzer
# binary per format over fuzz_loader.cpp and the contract in loader_contract.cpp (which
# tests/core/fuzz_regression_test.cpp checks too). Built only with the `fuzz` preset: clang,
# with -fsanitize=fuzzer-no-link,address,undefined for svogi_core as well, so that the loaders'
# branches guide the fuzzer and their memory errors are findings.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SVOGI_FUZZ needs clang (cmake --preset fuzz)")
endif()
add_custom_target(svogi_fuzzers)
foreach(format obj mtl off ply gltf glb png)
    add_executable(fuzz_${format} fuzz_loader.cpp loader_contract.cpp)
    target_compile_definitions(fuzz_${format} PRIVATE SVOGI_FUZZ_FORMAT="${format}")
    target_link_libraries(fuzz_${format} PRIVATE svogi_core)
    target_link_options(fuzz_${format} PRIVATE -fsanitize=fuzzer)
    add_dependencies(svogi_fuzzers fuzz_${format})
endforeach()
