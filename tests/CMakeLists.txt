find_package(GTest REQUIRED)
include(GoogleTest)
# Per test. make test-asan raises it: the sanitized end-to-end tests (training, eval, roles) run
# 2-3x slower, and the role-switching one takes 2-4 min in Release (241 s alone on the 2-core
# project machine, 2026-12-19; it timed out at 300 s beside two other processes).
set(ARFLOW_TEST_TIMEOUT 420 CACHE STRING "seconds a test may run before it fails")

# One test program per src/ folder (tests/<folder>/test_<folder>.cpp; data and train have a second
# one for the parts that need more: the synthetic benchmark, c10d), plus the end-to-end CLI tests
# (tests/tools/). PATH is the file without .cpp; the program is named after the file.
function(arflow_test path)
  get_filename_component(name ${path} NAME)
  add_executable(${name} ${path}.cpp test_main.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # test_helpers.h
  target_link_libraries(${name} PRIVATE arflow GTest::gtest)
  arflow_reuse_pch(${name})
  target_compile_definitions(${name} PRIVATE
    ARFLOW_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
    ARFLOW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET arflow_cli)
    target_compile_definitions(${name} PRIVATE ARFLOW_BINARY="$<TARGET_FILE:arflow_cli>")
  endif()
  # SKIP_REGULAR_EXPRESSION: a GTEST_SKIP (no chromium, no node) shows as "Skipped" in ctest, not "Passed".
  # TIMEOUT: a hung Chromium, pipe or training run fails its test instead of hanging CI (the
  # slowest, Cli.RoleSwitchingDataClassifierSampleAndEval, takes about 3 min on the 2-core machine).
  # DISCOVERY_TIMEOUT: listing the tests of an ASan build (make test-asan) beside a build on the
  # other core took over CMake's default 5 s (LibTorch's start under ASan), failing the whole run.
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 120
                       PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
                                  TIMEOUT ${ARFLOW_TEST_TIMEOUT})
endfunction()

# Each program is built when the parts it tests are (with every option OFF: the core's tests).
foreach(folder common motion run model flow physics stream eval)
  arflow_test(${folder}/test_${folder})
endforeach()
if(ARFLOW_WITH_HDF5 AND ARFLOW_WITH_NPZ)
  arflow_test(data/test_data)
  target_include_directories(test_data PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(test_data PRIVATE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
endif()
if(ARFLOW_WITH_HDF5 AND ARFLOW_WITH_SYNTH)
  arflow_test(train/test_train)
  arflow_test(data/test_synth)
  target_link_libraries(test_synth PRIVATE Eigen3::Eigen)
endif()
if(ARFLOW_BUILD_CLI AND ARFLOW_WITH_HDF5 AND ARFLOW_WITH_SYNTH AND ARFLOW_WITH_NPZ AND ARFLOW_WITH_PNG)
  arflow_test(tools/test_cli)
  add_dependencies(test_cli arflow_cli)
endif()
if(ARFLOW_WITH_DISTRIBUTED AND ARFLOW_BUILD_CLI AND ARFLOW_WITH_HDF5 AND ARFLOW_WITH_SYNTH)
  # c10d in one process (two ranks on threads), then --nproc / torchrun launches of the binary
  arflow_test(train/test_distributed)
  add_dependencies(test_distributed arflow_cli)
  # The --nproc launcher itself (tools/arflow/launcher.cpp), driven in-process by its own tests.
  target_sources(test_distributed PRIVATE ${PROJECT_SOURCE_DIR}/tools/arflow/launcher.cpp)
  target_include_directories(test_distributed PRIVATE ${PROJECT_SOURCE_DIR}/tools/arflow)
endif()
if(ARFLOW_WITH_GIF AND ARFLOW_WITH_PNG AND ARFLOW_BUILD_CLI AND ARFLOW_WITH_SYNTH AND ARFLOW_WITH_HDF5 AND ARFLOW_WITH_NPZ)
  # src/io: BVH, GIF, render and the viewer (node and headless Chromium checks)
  arflow_test(io/test_io)
  target_link_libraries(test_io PRIVATE GIF::GIF PNG::PNG)
  add_dependencies(test_io arflow_cli)
endif()

# The Python package (python/, docs/python.md): its pytest suite and the example, run with the
# package as `make build` leaves it (PYTHONPATH=build/python) and the binary it is compared with.
if(TARGET arflow_python AND TARGET arflow_cli AND ARFLOW_WITH_HDF5 AND ARFLOW_WITH_SYNTH)
  set(ARFLOW_PYTHON_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "ARFLOW_BINARY=$<TARGET_FILE:arflow_cli>"
                        "ARFLOW_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "OMP_NUM_THREADS=1")
  add_test(NAME Python.Package COMMAND ${ARFLOW_PYTHON} -m pytest -q -p no:cacheprovider
                                       ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME Python.ExampleReact COMMAND ${ARFLOW_PYTHON} ${PROJECT_SOURCE_DIR}/examples/python/react.py
                                            --out ${CMAKE_CURRENT_BINARY_DIR}/example_react)
  set_tests_properties(Python.Package Python.ExampleReact PROPERTIES ENVIRONMENT "${ARFLOW_PYTHON_ENV}"
                       TIMEOUT ${ARFLOW_TEST_TIMEOUT})
endif()

# arflow serve through the real binary on loopback (tests/serve/, docs/serving.md): the WebSocket
# protocol against arflow stream, 16 concurrent sessions, the limits, SIGTERM, and the live page in
# headless Chromium. Python's websockets (Debian's python3-websockets) is the client.
if(ARFLOW_WITH_SERVE AND TARGET arflow_cli AND ARFLOW_WITH_HDF5 AND ARFLOW_WITH_SYNTH)
  if(NOT ARFLOW_PYTHON)
    set(ARFLOW_PYTHON /usr/bin/python3)
  endif()
  add_test(NAME Serve.WebSocket COMMAND ${ARFLOW_PYTHON} -m pytest -q -p no:cacheprovider
                                        ${CMAKE_CURRENT_SOURCE_DIR}/serve)
  set_tests_properties(Serve.WebSocket PROPERTIES TIMEOUT ${ARFLOW_TEST_TIMEOUT} ENVIRONMENT
                       "ARFLOW_BINARY=$<TARGET_FILE:arflow_cli>;ARFLOW_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=1")
endif()

# Every marked table in docs/ is what scripts/tables.py makes from its committed data (docs/data/);
# make bench's regression guard (scripts/bench_guard.py) flags a ratio worse than its record.
add_test(NAME Docs.TablesAreTheirData COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/tables.py --check)
add_test(NAME Scripts.BenchGuardAndTables COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                                                  ${CMAKE_CURRENT_SOURCE_DIR}/scripts)

# A C++ user of the installed library (tests/install_consumer/): install into a scratch prefix,
# find_package(arflow), link arflow::arflow, sample from models/synth-small. In the full build (the
# package then needs every optional dependency it was built with); not under the sanitizers, whose
# runtime the consumer would lack.
if(ARFLOW_WITH_HDF5 AND ARFLOW_WITH_NPZ AND NOT ARFLOW_SANITIZE)
  add_test(NAME Install.FindPackageLinksAndSamples
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer/run.cmake)
  set_tests_properties(Install.FindPackageLinksAndSamples PROPERTIES TIMEOUT ${ARFLOW_TEST_TIMEOUT})
endif()
