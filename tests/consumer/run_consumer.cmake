# Installs arcbench from BUILD into WORK/prefix, then configures, builds and runs the consumer,
# twice: with the compiler's default flags and with -march=native.  Both builds must be quiet:
# no warning (-Werror) and no note either (GCC's -Wpsabi notes are not errors, so the build's
# output is searched for them).
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed (${rc})\n${out}\n${err}")
endif()
foreach(flags "" "-march=native")
  set(dir ${WORK}/build${flags})
  foreach(step
      "${CMAKE_COMMAND};-S;${SOURCE}/tests/consumer;-B;${dir};-DCMAKE_PREFIX_PATH=${WORK}/prefix;-DCMAKE_CXX_FLAGS=${flags}"
      "${CMAKE_COMMAND};--build;${dir}"
      "${dir}/consumer")
    execute_process(COMMAND ${step} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "step failed (${rc}): ${step}\n${out}\n${err}")
    endif()
    if("${out}${err}" MATCHES "(warning|note):")
      message(FATAL_ERROR "the consumer build with flags '${flags}' is not quiet: ${step}\n${out}\n${err}")
    endif()
  endforeach()
  message(STATUS "consumer (flags '${flags}') ran: ${out}")
endforeach()
