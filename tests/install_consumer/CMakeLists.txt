# A C++ user of an installed arflow: find_package, link, sample (the test
# Install.FindPackageLinksAndSamples configures and builds it against a fresh install).
cmake_minimum_required(VERSION 3.18)
project(arflow_consumer CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(arflow 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE arflow::arflow)
