# libFuzzer harnesses of every reader (docs/reliability.md). A separate build with clang:
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz -j 2
# (`make fuzz` does it and runs each harness for FUZZ_SECONDS). The readers' sources are compiled
# here with -fsanitize=fuzzer-no-link,address,undefined; LibTorch, HDF5 and libzip are Debian's.
cmake_minimum_required(VERSION 3.18)
project(arflow_fuzz CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz harnesses need clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER
      env CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${CCACHE_PROGRAM})
endif()
find_package(Torch REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS CXX)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)

set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_library(arflow_readers STATIC
  ${ROOT}/src/common/errors.cpp ${ROOT}/src/common/files.cpp ${ROOT}/src/common/json_file.cpp
  ${ROOT}/src/common/log.cpp ${ROOT}/src/common/progress.cpp
  ${ROOT}/src/motion/rotation.cpp ${ROOT}/src/motion/skeleton.cpp ${ROOT}/src/motion/pair_layout.cpp
  ${ROOT}/src/data/npy.cpp ${ROOT}/src/data/npz.cpp ${ROOT}/src/data/dataset.cpp ${ROOT}/src/io/bvh.cpp ${ROOT}/src/io/retarget.cpp
  ${ROOT}/src/run/config.cpp ${ROOT}/src/run/checkpoint.cpp ${ROOT}/src/model/decoder.cpp
  ${ROOT}/src/stream/frames.cpp ${ROOT}/src/serve/session_options.cpp ${ROOT}/src/flow/guidance.cpp
  ${ROOT}/src/flow/path.cpp ${ROOT}/src/flow/sampler.cpp ${ROOT}/src/physics/physics.cpp ${ROOT}/src/physics/body.cpp
  fuzz_target.cpp)
# Every layer's headers, public (include/<layer>/) and internal (src/<layer>/): the harnesses are not layered.
file(GLOB LAYER_INCLUDES LIST_DIRECTORIES true ${ROOT}/include/* ${ROOT}/src/*)
target_include_directories(arflow_readers PUBLIC ${LAYER_INCLUDES} ${HDF5_INCLUDE_DIRS})
target_compile_definitions(arflow_readers PUBLIC ARFLOW_WITH_HDF5=1 ARFLOW_WITH_NPZ=1)
target_compile_options(arflow_readers PUBLIC ${SANITIZE} -fsanitize=fuzzer-no-link)
target_link_libraries(arflow_readers PUBLIC ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json PkgConfig::LIBZIP
                      ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
target_precompile_headers(arflow_readers PRIVATE <torch/torch.h>)

# The server harness runs the real service: the model, the streaming engine and the server over the readers.
find_package(Boost 1.70 REQUIRED)
add_library(arflow_service STATIC
  ${ROOT}/src/common/allocator.cpp ${ROOT}/src/model/baseline.cpp
  ${ROOT}/src/model/row_ops.cpp ${ROOT}/src/model/token_pass.cpp ${ROOT}/src/model/stgcn.cpp
  ${ROOT}/src/flow/generate.cpp ${ROOT}/src/flow/diffusion.cpp ${ROOT}/src/io/motion_file.cpp
  ${ROOT}/src/data/loader.cpp ${ROOT}/src/data/role_annotation.cpp
  ${ROOT}/src/stream/reactor.cpp ${ROOT}/src/serve/batcher.cpp ${ROOT}/src/serve/server.cpp
  ${ROOT}/src/physics/foot_lock.cpp)
target_include_directories(arflow_service PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/generated/arflow/version.h "#pragma once\n#define ARFLOW_VERSION \"fuzz\"\n")
target_link_libraries(arflow_service PUBLIC arflow_readers Boost::boost mvec)
target_precompile_headers(arflow_service REUSE_FROM arflow_readers)
add_executable(fuzz_serve fuzz_serve.cpp)
target_link_libraries(fuzz_serve PRIVATE arflow_service)
target_link_options(fuzz_serve PRIVATE ${SANITIZE} -fsanitize=fuzzer)
target_precompile_headers(fuzz_serve REUSE_FROM arflow_readers)

foreach(name npy npz bvh h5 config checkpoint stream_frame session_options)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE arflow_readers)
  target_link_options(fuzz_${name} PRIVATE ${SANITIZE} -fsanitize=fuzzer)
  target_precompile_headers(fuzz_${name} REUSE_FROM arflow_readers)
endforeach()
