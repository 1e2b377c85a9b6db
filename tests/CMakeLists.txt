find_package(GTest REQUIRED)
include(GoogleTest)
# Per test. make test-asan raises it: the sanitized end-to-end tests (training, eval, roles) run
# 2-3x slower, and the role-switching one takes 2-4 min in Release (241 s alone on the 2-core
# project machine, 2026-12-19; it timed out at 300 s beside two other processes).
set(ARFLOW_TEST_TIMEOUT 420 CACHE STRING "seconds a test may run before it fails")

# One test program per concern, plus the end-to-end CLI tests.
function(arflow_test name)
  add_executable(${name} ${name}.cpp test_main.cpp)
  target_link_libraries(${name} PRIVATE arflow GTest::gtest)
  target_precompile_headers(${name} REUSE_FROM arflow_common)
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
arflow_test(test_motion)
arflow_test(test_flow)
arflow_test(test_eval)
arflow_test(test_physics)
arflow_test(test_stream)
if(ARFLOW_WITH_HDF5 AND ARFLOW_WITH_NPZ)
  arflow_test(test_data)
  target_include_directories(test_data PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(test_data PRIVATE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
endif()
if(ARFLOW_WITH_HDF5 AND ARFLOW_WITH_SYNTH)
  arflow_test(test_model)
  arflow_test(test_synth)
  target_link_libraries(test_synth PRIVATE Eigen3::Eigen)
  endif()
if(ARFLOW_BUILD_CLI AND ARFLOW_WITH_HDF5 AND ARFLOW_WITH_SYNTH AND ARFLOW_WITH_NPZ AND ARFLOW_WITH_PNG)
  arflow_test(test_cli)
  add_dependencies(test_cli arflow_cli)
endif()
if(ARFLOW_WITH_DISTRIBUTED AND ARFLOW_BUILD_CLI AND ARFLOW_WITH_HDF5 AND ARFLOW_WITH_SYNTH)
  # c10d in one process (two ranks on threads), then --nproc / torchrun launches of the binary
  arflow_test(test_distributed)
  add_dependencies(test_distributed arflow_cli)
endif()
if(ARFLOW_WITH_GIF AND ARFLOW_WITH_PNG AND ARFLOW_BUILD_CLI AND ARFLOW_WITH_SYNTH AND ARFLOW_WITH_HDF5 AND ARFLOW_WITH_NPZ)
  # src/io (BVH, GIF, viewer; node and headless Chromium checks) and src/physics/body
  arflow_test(test_io)
  target_link_libraries(test_io PRIVATE GIF::GIF PNG::PNG)
  add_dependencies(test_io arflow_cli)
endif()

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
