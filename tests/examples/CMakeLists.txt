# The C examples run as a user would run them (run_examples.py checks what they print); under
# valgrind too where it is installed and the build is not sanitized (docs/testing.md).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
find_program(VALGRIND valgrind)
set(run ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_examples.py)
set(bin ${CMAKE_BINARY_DIR}/bin)
set(work ${CMAKE_BINARY_DIR}/test-work/examples)
set(valgrind_ok FALSE)
if(VALGRIND AND NOT SRP_SANITIZE AND NOT SRP_FUZZ AND NOT SRP_TSAN)
  set(valgrind_ok TRUE)
endif()
if(TARGET plan_between_scenes)
  add_test(NAME example_plan_between_scenes COMMAND ${run} plan ${bin} ${CMAKE_SOURCE_DIR}/data ${work}/plan)
  if(valgrind_ok)
    add_test(NAME valgrind_plan_between_scenes
             COMMAND ${run} plan ${bin} ${CMAKE_SOURCE_DIR}/data ${work}/plan_vg --valgrind ${VALGRIND})
  endif()
endif()
if(TARGET tray_setting_loop)
  add_test(NAME example_tray_setting_loop COMMAND ${run} tray ${bin} ${CMAKE_SOURCE_DIR}/data ${work}/tray)
endif()
if(TARGET estimate_from_depth)
  add_test(NAME example_estimate_from_depth
           COMMAND ${run} estimate ${bin} ${CMAKE_SOURCE_DIR}/data ${work}/estimate)
  if(valgrind_ok)
    add_test(NAME valgrind_estimate_from_depth
             COMMAND ${run} estimate ${bin} ${CMAKE_SOURCE_DIR}/data ${work}/estimate_vg --valgrind ${VALGRIND} --quick)
  endif()
endif()
# The srp tool's perception commands on a generated set: estimate, bench, eval.
add_test(NAME cli_estimate_bench_eval COMMAND ${run} cli ${bin} ${CMAKE_SOURCE_DIR}/data ${work}/cli)
