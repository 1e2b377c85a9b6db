find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per src/ folder, plus the end-to-end CLI tests.
function(arflow_test name)
  add_executable(${name} ${name}.cpp test_main.cpp)
  target_link_libraries(${name} PRIVATE arflow GTest::gtest)
  target_precompile_headers(${name} REUSE_FROM arflow)
  target_compile_definitions(${name} PRIVATE
    ARFLOW_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
    ARFLOW_BINARY="$<TARGET_FILE:arflow_cli>")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
                       PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")
endfunction()

arflow_test(test_motion)
arflow_test(test_data)
if(ARFLOW_BUILD_CLI)
  arflow_test(test_cli)
  add_dependencies(test_cli arflow_cli)
endif()
