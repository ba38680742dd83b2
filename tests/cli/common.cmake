# Helpers of the tests/cli scripts: srp_run(RC OUT ERR args...) runs ${SRP} (or the program in
# SRP_PROGRAM) and sets RC and the outputs; expect_rc fails the test unless the status is the one
# wanted.
function(srp_run rc_var out_var err_var)
  set(program ${SRP})
  if(SRP_PROGRAM)
    set(program ${SRP_PROGRAM})
  endif()
  execute_process(COMMAND ${program} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${SRP_CWD})
  set(${rc_var} "${rc}" PARENT_SCOPE)
  set(${out_var} "${out}" PARENT_SCOPE)
  set(${err_var} "${err}" PARENT_SCOPE)
endfunction()

function(expect_rc want)
  srp_run(rc out err ${ARGN})
  if(NOT rc STREQUAL "${want}")
    message(FATAL_ERROR "srp ${ARGN}: exit status ${rc}, expected ${want}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(run_out "${out}" PARENT_SCOPE)
  set(run_err "${err}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
if(NOT SRP_CWD)
  set(SRP_CWD ${WORK})
endif()
