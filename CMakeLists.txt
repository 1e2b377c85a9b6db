cmake_minimum_required(VERSION 3.18)
project(arflow VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# ---- Options, all here. The core needs LibTorch and nlohmann-json alone; every part below is
# optional (a CI step builds with all of them OFF and runs the tests that apply).
option(ARFLOW_WITH_HDF5 "ReGenNet-format .h5 datasets (HDF5 C++ API)" ON)
option(ARFLOW_WITH_NPZ "Read/write .npz files and SMPL-X model files (libzip)" ON)
option(ARFLOW_WITH_SYNTH "The synthetic interaction benchmark generator (Eigen3)" ON)
option(ARFLOW_WITH_PNG "PNG pictures (libpng)" ON)
option(ARFLOW_WITH_GIF "Animated GIFs (giflib)" ON)
option(ARFLOW_WITH_DISTRIBUTED "Data-parallel training on LibTorch's c10d (Gloo; NCCL with a CUDA LibTorch): needs the gloo headers" ON)
option(ARFLOW_WITH_SERVE "arflow serve: the reaction service over HTTP and WebSocket (Boost.Beast, header-only, libboost-dev)" ON)
option(ARFLOW_BUILD_CLI "Build the arflow command line (needs CLI11)" ON)
option(ARFLOW_WITH_PYTHON "The Python package arflow, build/python/arflow (pybind11, Debian's python3-torch)" ON)
option(ARFLOW_BUILD_TESTS "Build the GoogleTest suite" ON)
option(ARFLOW_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(ARFLOW_SANITIZE "Build everything with AddressSanitizer + UndefinedBehaviorSanitizer (gcc or clang; make test-asan)" OFF)

option(ARFLOW_TSAN "Build everything with ThreadSanitizer (make test-tsan: the server's and the streaming engine's threads)" OFF)

if(ARFLOW_SANITIZE)
  set(ARFLOW_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${ARFLOW_SANITIZE_FLAGS})
  add_link_options(${ARFLOW_SANITIZE_FLAGS})
endif()
if(ARFLOW_TSAN)
  if(ARFLOW_SANITIZE)
    message(FATAL_ERROR "ARFLOW_TSAN and ARFLOW_SANITIZE cannot be combined (ThreadSanitizer excludes ASan)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # Sloppiness settings let ccache cache translation units built with a precompiled header. The
  # base directory makes paths below the source tree relative, so that a clone in another folder
  # (CI's, a second checkout) hits what this one compiled.
  set(CMAKE_CXX_COMPILER_LAUNCHER
      env CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
      CCACHE_BASEDIR=${CMAKE_CURRENT_SOURCE_DIR} ${CCACHE_PROGRAM})
endif()

find_package(Torch REQUIRED)
include(GNUInstallDirs)

configure_file(include/common/arflow/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/arflow/version.h @ONLY)
find_package(nlohmann_json 3 REQUIRED)

# ---- The library: one static library per layer (docs/architecture.md). Each layer names the
# layers it uses, as a list (`uses`: exactly the layers whose headers its sources and headers
# include, checked by tests/scripts/test_scripts.py), links them, and sees only their headers,
# those of the layers they use, and its own (include/<layer>/arflow/), so an #include that reaches
# a layer it does not use, or one above it, fails to build: "arflow/x.h: No such file or directory".
function(arflow_layer name uses)
  add_library(arflow_${name} STATIC ${ARGN})
  # Position-independent: the layers go into shared objects too (the Python module, a user's plugin).
  set_target_properties(arflow_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # Public headers (installed): include/<layer>/arflow/x.h, spelled "arflow/x.h". Internal ones sit
  # beside the sources, src/<layer>/x.h, spelled "x.h": seen by this layer, those above, the CLI and
  # the tests, never installed (docs/architecture.md lists both).
  target_include_directories(arflow_${name} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include/${name}>
                                                   $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/${name}>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(arflow_${name} PRIVATE -Wall -Wextra)
  if(uses)
    list(TRANSFORM uses PREPEND arflow_)
    target_link_libraries(arflow_${name} PUBLIC ${uses})
    # LibTorch's headers dominate compile time: parse them once, in the bottom layer.
    target_precompile_headers(arflow_${name} REUSE_FROM arflow_common)
  endif()
endfunction()

# A program that reuses the layers' precompiled LibTorch headers must be compiled with their -fPIC
# (gcc refuses a header precompiled with other -fpic/-fpie settings, and the program would parse
# LibTorch's headers again, about 20 s a file).
function(arflow_reuse_pch target)
  target_precompile_headers(${target} REUSE_FROM arflow_common)
  target_compile_options(${target} PRIVATE -fPIC)
endfunction()

arflow_layer(common "" src/common/errors.cpp src/common/files.cpp src/common/progress.cpp src/common/allocator.cpp
             src/common/json_file.cpp src/common/log.cpp)
target_include_directories(arflow_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated>)
target_link_libraries(arflow_common PUBLIC ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
target_precompile_headers(arflow_common PRIVATE <torch/torch.h>)
arflow_layer(motion "common" src/motion/rotation.cpp src/motion/skeleton.cpp src/motion/pair_layout.cpp)
arflow_layer(data "common;motion" src/data/npy.cpp src/data/npz.cpp src/data/dataset.cpp src/data/loader.cpp
             src/data/role_annotation.cpp)
arflow_layer(physics "common;motion" src/physics/body.cpp src/physics/physics.cpp src/physics/foot_lock.cpp)
arflow_layer(io "common;motion;data;physics" src/io/render.cpp src/io/gif.cpp src/io/viewer.cpp src/io/bvh.cpp src/io/retarget.cpp src/io/motion_file.cpp
             ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_bundle.cpp)
arflow_layer(run "common;motion;data" src/run/config.cpp src/run/checkpoint.cpp)
arflow_layer(model "common;motion;run" src/model/decoder.cpp src/model/baseline.cpp src/model/stgcn.cpp src/model/row_ops.cpp
             src/model/token_pass.cpp)
target_link_libraries(arflow_model PRIVATE mvec)  # glibc's vector erf and exp (row_ops.cpp)
arflow_layer(flow "common;motion;physics;run;model" src/flow/path.cpp src/flow/sampler.cpp src/flow/guidance.cpp src/flow/generate.cpp
             src/flow/diffusion.cpp)
arflow_layer(train "common;motion;data;physics;io;run;model;flow" src/train/losses.cpp src/train/trainer.cpp src/train/distributed.cpp
             src/train/recognizer_training.cpp)
arflow_layer(stream "common;motion;physics;run;model;flow" src/stream/reactor.cpp src/stream/frames.cpp src/stream/role_switching.cpp)
arflow_layer(eval "common;motion;data;physics;run;model;flow;stream" src/eval/basic_metrics.cpp src/eval/evaluate.cpp src/eval/recognizer.cpp
             src/eval/role_classifier.cpp src/eval/role_eval.cpp)
# The whole library, what the command line, the tests and a user link.
add_library(arflow INTERFACE)
target_link_libraries(arflow INTERFACE arflow_train arflow_eval)
add_library(arflow::arflow ALIAS arflow)
set(ARFLOW_LAYERS common motion data physics io run model flow train stream eval)
if(ARFLOW_WITH_SERVE)
  # The reaction service sits on stream. Beast and Asio are header-only and stay inside its sources
  # (serve.h does not include them), so a user of the installed library needs no Boost.
  find_package(Boost 1.70 REQUIRED)
  arflow_layer(serve "common;motion;io;flow;stream" src/serve/session_options.cpp src/serve/batcher.cpp src/serve/server.cpp)
  target_link_libraries(arflow_serve PRIVATE $<BUILD_INTERFACE:Boost::boost>)
  target_compile_definitions(arflow_serve PUBLIC ARFLOW_WITH_SERVE=1)
  target_link_libraries(arflow INTERFACE arflow_serve)
  list(APPEND ARFLOW_LAYERS serve)
endif()

# The HTML viewer's script (three.js + web/src/viewer.js, built by `make web`, checked in) is
# compiled into the library so that `arflow render --out X.html` needs no files at run time.
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_bundle.cpp
  COMMAND ${CMAKE_COMMAND} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/web/dist/viewer.bundle.js
          -DOUT=${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_bundle.cpp -DNAME=kViewerBundle
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/dist/viewer.bundle.js ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the HTML viewer bundle")
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/generated/viewer_bundle.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

if(ARFLOW_WITH_NPZ)
  # Debian's libzip CMake config references tool binaries it does not ship: use pkg-config.
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
  target_link_libraries(arflow_data PRIVATE PkgConfig::LIBZIP)
  target_compile_definitions(arflow_data PUBLIC ARFLOW_WITH_NPZ=1)
endif()

if(ARFLOW_WITH_PNG)
  find_package(PNG REQUIRED)
  target_link_libraries(arflow_io PRIVATE PNG::PNG)
  target_compile_definitions(arflow_io PUBLIC ARFLOW_WITH_PNG=1)
endif()

if(ARFLOW_WITH_GIF)
  find_package(GIF 5 REQUIRED)
  target_link_libraries(arflow_io PRIVATE GIF::GIF)
  target_compile_definitions(arflow_io PUBLIC ARFLOW_WITH_GIF=1)
endif()

if(ARFLOW_WITH_HDF5)
  find_package(HDF5 REQUIRED COMPONENTS CXX)
  target_include_directories(arflow_data PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(arflow_data PRIVATE ${HDF5_CXX_LIBRARIES} ${HDF5_LIBRARIES})
  target_compile_definitions(arflow_data PUBLIC ARFLOW_WITH_HDF5=1)
endif()

if(ARFLOW_WITH_DISTRIBUTED)
  # c10d is compiled into libtorch_cpu; its Gloo process group's header includes gloo's headers,
  # which Debian ships apart (libgloo-dev). A CUDA LibTorch adds the NCCL process group.
  find_path(GLOO_INCLUDE_DIR gloo/algorithm.h HINTS ${TORCH_INCLUDE_DIRS})
  if(NOT GLOO_INCLUDE_DIR)
    message(FATAL_ERROR "ARFLOW_WITH_DISTRIBUTED: gloo/algorithm.h not found (apt install libgloo-dev, or -DARFLOW_WITH_DISTRIBUTED=OFF)")
  endif()
  target_include_directories(arflow_train PRIVATE ${GLOO_INCLUDE_DIR})
  target_compile_definitions(arflow_train PUBLIC ARFLOW_WITH_DISTRIBUTED=1)
  if(TORCH_CUDA_LIBRARIES)
    set_source_files_properties(src/train/distributed.cpp PROPERTIES COMPILE_DEFINITIONS ARFLOW_WITH_NCCL=1)
  endif()
endif()

if(ARFLOW_WITH_SYNTH)
  find_package(Eigen3 3.3 REQUIRED NO_MODULE)
  target_sources(arflow_data PRIVATE src/data/synth_rig.cpp src/data/synth.cpp src/data/synth_roles.cpp)
  target_link_libraries(arflow_data PRIVATE Eigen3::Eigen)
  target_compile_definitions(arflow_data PUBLIC ARFLOW_WITH_SYNTH=1)
endif()

if(ARFLOW_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  add_executable(arflow_cli tools/arflow/main.cpp tools/arflow/commands_motion.cpp
                            tools/arflow/commands_data.cpp tools/arflow/commands_model.cpp
                            tools/arflow/commands_stream.cpp tools/arflow/commands_bench.cpp
                            tools/arflow/commands_eval.cpp tools/arflow/commands_serve.cpp
                            tools/arflow/launcher.cpp)
  set_target_properties(arflow_cli PROPERTIES OUTPUT_NAME arflow
                        RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  target_link_libraries(arflow_cli PRIVATE arflow CLI11::CLI11 nlohmann_json::nlohmann_json)
  arflow_reuse_pch(arflow_cli)
  # Experiment programs that need the library from inside (docs/results.md says what each measured).
  set(arflow_experiments path_error)
  if(ARFLOW_WITH_SYNTH)
    list(APPEND arflow_experiments reaction_floor)  # reads the synthetic benchmark's generator
  endif()
  foreach(experiment ${arflow_experiments})
    add_executable(${experiment} scripts/experiments/${experiment}.cpp)
    target_link_libraries(${experiment} PRIVATE arflow)
    arflow_reuse_pch(${experiment})
    set_target_properties(${experiment} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/experiments)
  endforeach()
  if(TARGET reaction_floor)
    target_link_libraries(reaction_floor PRIVATE Eigen3::Eigen)
  endif()
endif()


# ---- Install: the libraries, every layer's headers into one include/arflow/, the command line, and
# a CMake package, so that a C++ user writes find_package(arflow) and links arflow::arflow
# (tests/install_consumer/ is such a user; the test Install.FindPackageLinksAndSamples builds it).
list(TRANSFORM ARFLOW_LAYERS PREPEND arflow_ OUTPUT_VARIABLE ARFLOW_LAYER_TARGETS)
install(TARGETS arflow ${ARFLOW_LAYER_TARGETS} EXPORT arflowTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
foreach(layer ${ARFLOW_LAYERS})
  install(DIRECTORY include/${layer}/arflow DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/arflow/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/arflow)
install(EXPORT arflowTargets NAMESPACE arflow:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/arflow)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/arflowConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/arflowConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/arflow)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/arflowConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/arflowConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/arflowConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/arflow)
if(TARGET arflow_cli)
  install(TARGETS arflow_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(ARFLOW_WITH_PYTHON)
  add_subdirectory(python)
endif()

if(ARFLOW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(ARFLOW_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_executable(bench_motion bench/bench_motion.cpp)
  target_link_libraries(bench_motion PRIVATE arflow benchmark::benchmark)
  arflow_reuse_pch(bench_motion)
  set_target_properties(bench_motion PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
  if(ARFLOW_WITH_SYNTH AND ARFLOW_WITH_HDF5)  # BM_TrainLoop trains on a synthetic .h5
    add_executable(bench_model bench/bench_model.cpp)
    target_link_libraries(bench_model PRIVATE arflow benchmark::benchmark)
    arflow_reuse_pch(bench_model)
    set_target_properties(bench_model PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/bench)
  endif()
endif()
