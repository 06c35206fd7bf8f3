# Tests mirror sources: tests/core/<unit>_test.cpp (CPU only) and tests/gpu/<unit>_test.cpp
# (OpenGL through EGL; on a machine without a GPU that is Mesa llvmpipe). GPU tests carry the
# ctest label "gpu" so a CPU-only run can leave them out: ctest -LE gpu.
find_package(GTest REQUIRED)
include(GoogleTest)

add_library(svogi_test_support INTERFACE)
target_compile_definitions(svogi_test_support INTERFACE
    SVOGI_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    SVOGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

file(GLOB SVOGI_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
# The fuzz harnesses' loader contract (tests/fuzz) serves the regression test over their corpus.
add_executable(svogi_core_tests ${SVOGI_CORE_TESTS} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/loader_contract.cpp)
target_link_libraries(svogi_core_tests PRIVATE svogi_core svogi_test_support svogi_warnings
                                               GTest::gtest GTest::gtest_main)
svogi_precompile_headers(svogi_core_tests <gtest/gtest.h>)
gtest_discover_tests(svogi_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

file(GLOB SVOGI_GPU_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cpp)
add_executable(svogi_gpu_tests ${SVOGI_GPU_TESTS})
target_link_libraries(svogi_gpu_tests PRIVATE svogi_gpu svogi_viewer svogi_test_support
                                              svogi_warnings GTest::gtest)
svogi_precompile_headers(svogi_gpu_tests <gtest/gtest.h> <epoxy/gl.h>)
gtest_discover_tests(svogi_gpu_tests PROPERTIES LABELS gpu DISCOVERY_TIMEOUT 60)

# Command-line tests: the svogi program itself, including bad input (exit code and message).
file(GLOB SVOGI_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(svogi_cli_tests ${SVOGI_CLI_TESTS})
target_link_libraries(svogi_cli_tests PRIVATE svogi_core svogi_test_support svogi_warnings
                                              GTest::gtest GTest::gtest_main)
set(SVOGI_TEST_REPORTS_DIR ${CMAKE_CURRENT_BINARY_DIR}/test_reports)
target_compile_definitions(svogi_cli_tests PRIVATE SVOGI_EXE="$<TARGET_FILE:svogi>"
                                                   SVOGI_TEST_REPORTS_DIR="${SVOGI_TEST_REPORTS_DIR}")
add_dependencies(svogi_cli_tests svogi)
svogi_precompile_headers(svogi_cli_tests <gtest/gtest.h>)
# Each CLI test keeps the reports it writes (tests/cli/cli_test_support.cpp) in a folder emptied
# first (fixture cli_report_folder), and docs.report_schemas checks them after every CLI test
# (fixture cli_reports, below).
# (DISCOVERY_TIMEOUT is gtest_discover_tests' own keyword: the properties go before it.)
gtest_discover_tests(svogi_cli_tests
                     PROPERTIES LABELS cli FIXTURES_REQUIRED cli_report_folder
                                FIXTURES_SETUP cli_reports
                     DISCOVERY_TIMEOUT 60)

# The command-level fuzz (scripts/fuzz_cli.py, `scripts/fuzz.sh cli`): its own rules, and every
# kept finding (tests/fuzz/regressions/cli) run again through svogi, no longer a finding.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
    add_test(NAME fuzz.cli_judge COMMAND ${Python3_EXECUTABLE}
                                         ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_cli_test.py)
    add_test(NAME fuzz.cli_regressions
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/fuzz_cli.py
                     --svogi $<TARGET_FILE:svogi> replay
                     ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions/cli)
    set_tests_properties(fuzz.cli_judge fuzz.cli_regressions PROPERTIES LABELS cli TIMEOUT 300)
    # Every relative link and #anchor of the README, CHANGES.md, docs/ and bench/ resolves.
    add_test(NAME docs.links COMMAND ${Python3_EXECUTABLE}
                                     ${PROJECT_SOURCE_DIR}/scripts/check_links.py ${PROJECT_SOURCE_DIR})
    # The folders' layering (docs/architecture.md): each gpu/ folder includes only those below.
    add_test(NAME docs.layers COMMAND ${Python3_EXECUTABLE}
                                      ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
    # Every stage's parameters reach its shaders through a uniform block (docs/style.md).
    add_test(NAME docs.uniform_blocks
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_uniform_blocks.py
                     ${PROJECT_SOURCE_DIR})
    set_tests_properties(docs.links docs.layers docs.uniform_blocks PROPERTIES LABELS docs
                                                                         TIMEOUT 60)
    # A bench sweep as GNU parallel jobs and as a Slurm array task (bench/slurm_matrix.sh)
    # against one serial run, and bench summarize merging hosts' folders and refusing others.
    add_test(NAME bench.parallel_sweep
             COMMAND ${CMAKE_COMMAND} -E env SVOGI_EXE=$<TARGET_FILE:svogi>
                     ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/parallel_sweep_test.py -v)
    set_tests_properties(bench.parallel_sweep PROPERTIES LABELS "cli;gpu" TIMEOUT 600)
endif()

# Validation (only with CGAL and OpenVDB): tests/validation checks the CPU references against
# each other (label validation); tests/validation_gpu checks the GPU voxelizer against them
# (labels validation and gpu; one EGL context per binary, as svogi_gpu_tests).
if(TARGET svogi_validation)
    file(GLOB SVOGI_VALIDATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
    add_executable(svogi_validation_tests ${SVOGI_VALIDATION_TESTS})
    target_link_libraries(svogi_validation_tests PRIVATE svogi_validation svogi_test_support
                                                         svogi_warnings GTest::gtest GTest::gtest_main)
    svogi_precompile_headers(svogi_validation_tests <gtest/gtest.h>)
    gtest_discover_tests(svogi_validation_tests PROPERTIES LABELS validation DISCOVERY_TIMEOUT 60)

    file(GLOB SVOGI_VALIDATION_GPU_TESTS CONFIGURE_DEPENDS
         ${CMAKE_CURRENT_SOURCE_DIR}/validation_gpu/*.cpp)
    if(SVOGI_VALIDATION_GPU_TESTS)
        add_executable(svogi_validation_gpu_tests ${SVOGI_VALIDATION_GPU_TESTS}
                                                  ${CMAKE_CURRENT_SOURCE_DIR}/gpu/gl_test_environment.cpp)
        target_link_libraries(svogi_validation_gpu_tests PRIVATE svogi_validation svogi_gpu
                                                                 svogi_test_support svogi_warnings GTest::gtest)
        gtest_discover_tests(svogi_validation_gpu_tests PROPERTIES LABELS "validation;gpu"
                                                                   DISCOVERY_TIMEOUT 60)
    endif()
endif()

# The reports the CLI tests wrote against docs/schemas (scripts/check_report_schemas.py, with
# jsonschema from the .venv), after every CLI test; the folder is emptied before the first.
add_test(NAME docs.report_folder COMMAND ${CMAKE_COMMAND} -E rm -rf ${SVOGI_TEST_REPORTS_DIR})
set_tests_properties(docs.report_folder PROPERTIES LABELS "docs;cli" FIXTURES_SETUP cli_report_folder)
add_test(NAME docs.report_schemas
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${PROJECT_SOURCE_DIR}/scripts/check_report_schemas.py
                 ${SVOGI_TEST_REPORTS_DIR} ${PROJECT_SOURCE_DIR}/docs/schemas)
set_tests_properties(docs.report_schemas PROPERTIES LABELS "docs;cli" TIMEOUT 120
                                                    FIXTURES_REQUIRED cli_reports)

# The path-traced reference (tests/reference/*.py, Python's unittest): svogi export --mitsuba
# against analytic values and against svogi's own images, with Mitsuba 3 from the .venv that
# scripts/test.sh sets up (labels reference and gpu: it runs svogi render on EGL).
set(SVOGI_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python)
file(GLOB SVOGI_REFERENCE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/test_*.py)
foreach(test_file ${SVOGI_REFERENCE_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    if(EXISTS ${SVOGI_PYTHON})
        add_test(NAME reference.${test_name}
                 COMMAND ${CMAKE_COMMAND} -E env SVOGI_EXE=$<TARGET_FILE:svogi>
                         ${SVOGI_PYTHON} ${test_file} -v)
    else()
        # Registered anyway: a missing .venv is a failure that says how to fix it, not a
        # silently smaller test run.
        add_test(NAME reference.${test_name}
                 COMMAND ${CMAKE_COMMAND} -E echo
                         "${SVOGI_PYTHON} is missing: run scripts/test.sh (it sets up .venv)")
        set_tests_properties(reference.${test_name} PROPERTIES WILL_FAIL TRUE)
    endif()
    set_tests_properties(reference.${test_name} PROPERTIES LABELS "reference;gpu" TIMEOUT 600)
endforeach()

# The installed package: cmake --install to a fresh prefix, examples/ built against it with
# find_package(svogi) and run (tests/package/install_test.sh; labels package and gpu).
add_test(NAME package.install_and_consume
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER}
                 ${PROJECT_SOURCE_DIR}/../shared/scenes/sponza/sponza.gltf)
set_tests_properties(package.install_and_consume PROPERTIES LABELS "package;gpu" TIMEOUT 600)

# The Python module (tests/python, pytest from the .venv; labels python and gpu): against the
# svogi program of the same build. A sanitized module needs the ASan run-time loaded before
# Python's own libraries, and libstdc++ with it: ASan finds the C++ run-time's __cxa_throw when
# it starts, Python does not link libstdc++, and the first C++ exception would abort. The memory
# test (python.memory, its figure printed) counts the live heap: the sanitizer's own count in
# this build, glibc's otherwise.
if(TARGET svogi_python)
    set(svogi_python_env PYTHONPATH=$<TARGET_FILE_DIR:svogi_python> SVOGI_EXE=$<TARGET_FILE:svogi>
                         SVOGI_UNIFORM_CHECKS=1)
    if(SVOGI_SANITIZE)
        execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                        OUTPUT_VARIABLE svogi_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
        execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so
                        OUTPUT_VARIABLE svogi_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
        list(APPEND svogi_python_env LD_PRELOAD=${svogi_libasan}:${svogi_libstdcxx})
    endif()
    add_test(NAME python.bindings
             COMMAND ${CMAKE_COMMAND} -E env ${svogi_python_env} ASAN_OPTIONS=detect_leaks=0
                     ${SVOGI_PYTHON} -m pytest -q -p no:cacheprovider -k "not thousand"
                     ${CMAKE_CURRENT_SOURCE_DIR}/python)
    add_test(NAME python.memory
             COMMAND ${CMAKE_COMMAND} -E env ${svogi_python_env}
                     ASAN_OPTIONS=detect_leaks=0
                     ${SVOGI_PYTHON} -m pytest -q -s -p no:cacheprovider -k thousand
                     ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python.bindings python.memory PROPERTIES LABELS "python;gpu" TIMEOUT 900)
endif()
