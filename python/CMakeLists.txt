# The Python package `arflow` (docs/python.md): build/python/arflow/ holds the package's Python files
# and the native module _arflow (python/src/module.cpp, pybind11), so `PYTHONPATH=build/python`
# imports it. It binds to the libtorch of the Python given by ARFLOW_PYTHON (Debian's
# python3-torch links the same libtorch as libtorch-dev), so tensors cross without a copy.
set(ARFLOW_PYTHON /usr/bin/python3 CACHE FILEPATH "the Python whose torch (Debian's python3-torch) the package uses")
set(ARFLOW_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "where cmake --install puts the package, under the prefix (Debian's site directory by default)")
execute_process(COMMAND ${ARFLOW_PYTHON} -c "import os, torch; print(os.path.dirname(torch.__file__))"
                OUTPUT_VARIABLE ARFLOW_TORCH_PYTHON_DIR OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE torch_found)
if(NOT torch_found EQUAL 0)
  message(FATAL_ERROR "ARFLOW_WITH_PYTHON: ${ARFLOW_PYTHON} cannot import torch (apt install python3-torch, "
                      "or -DARFLOW_WITH_PYTHON=OFF)")
endif()
set(Python_EXECUTABLE ${ARFLOW_PYTHON})
find_package(Python 3 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 2.6 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "ARFLOW_WITH_PYTHON: pybind11 not found (apt install pybind11-dev, or -DARFLOW_WITH_PYTHON=OFF)")
endif()
find_library(ARFLOW_TORCH_PYTHON_LIBRARY torch_python HINTS ${ARFLOW_TORCH_PYTHON_DIR}/lib REQUIRED)

pybind11_add_module(arflow_python MODULE NO_EXTRAS src/module.cpp)
set_target_properties(arflow_python PROPERTIES OUTPUT_NAME _arflow
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/arflow)
target_link_libraries(arflow_python PRIVATE arflow ${ARFLOW_TORCH_PYTHON_LIBRARY})
target_compile_options(arflow_python PRIVATE -Wall -Wextra)

# The package's Python files beside the module, copied when they change.
set(ARFLOW_PYTHON_FILES __init__.py physics.py)
foreach(file ${ARFLOW_PYTHON_FILES})
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/python/arflow/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/arflow/${file}
                             ${PROJECT_BINARY_DIR}/python/arflow/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/arflow/${file})
  list(APPEND ARFLOW_PYTHON_COPIES ${PROJECT_BINARY_DIR}/python/arflow/${file})
endforeach()
add_custom_target(arflow_python_files ALL DEPENDS ${ARFLOW_PYTHON_COPIES})
add_dependencies(arflow_python arflow_python_files)

install(TARGETS arflow_python LIBRARY DESTINATION ${ARFLOW_PYTHON_INSTALL_DIR}/arflow)
install(FILES ${ARFLOW_PYTHON_COPIES} DESTINATION ${ARFLOW_PYTHON_INSTALL_DIR}/arflow)
