# cmake -DBUILD=<arflow build> -DSOURCE=<arflow source> -DWORK=<scratch> -P run.cmake: installs the
# build into WORK/prefix, builds tests/install_consumer against it and runs it on the shipped model.
# Fails on any step's error, and unless the consumer prints a finite [30,56,3] reaction.
file(REMOVE_RECURSE ${WORK})
function(step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
step(${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
step(${CMAKE_COMMAND} -S ${SOURCE}/tests/install_consumer -B ${WORK}/build -DCMAKE_BUILD_TYPE=Release
     -DCMAKE_PREFIX_PATH=${WORK}/prefix)
step(${CMAKE_COMMAND} --build ${WORK}/build)
step(${WORK}/build/consumer ${SOURCE}/models/synth-small)
message(STATUS "${out}")
if(NOT out MATCHES "reaction \\[30,56,3\\] finite")
  message(FATAL_ERROR "the installed library's consumer printed: ${out}")
endif()
