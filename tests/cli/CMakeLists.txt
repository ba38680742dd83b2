# The srp tool as a user runs it (README "The srp tool", docs/install.md):
#   cli_version           srp --version / srp version print the CMake project version
#   cli_help              every command's --help: each option with its default (or "required"),
#                         the exit status; srp --help lists every command
#   cli_exit_status       0 success, 1 error, 2 usage error, as the help states
#   cli_bench_bop         srp bench on a tiny generated set: "image i of N" progress with an ETA, the
#                         BOP-named CSV (--method) and test_targets_bop19.json; srp eval reading it
#   installed_tool_moved  cmake --install into a scratch prefix, moved, srp demo and srp tray-demo
#                         run from there with their data from the moved share/srp/data
# The last two run the estimator, the simulator and an install: not in the sanitizer builds (the
# first three cover the argument parsing there).
set(srp_tool $<TARGET_FILE:srp_cli>)
set(work ${CMAKE_BINARY_DIR}/test-work)

add_test(NAME cli_version COMMAND ${srp_tool} --version)
set_tests_properties(cli_version PROPERTIES PASS_REGULAR_EXPRESSION "^srp ${PROJECT_VERSION}\n$")
add_test(NAME cli_version_command COMMAND ${srp_tool} version)
set_tests_properties(cli_version_command PROPERTIES PASS_REGULAR_EXPRESSION "^srp ${PROJECT_VERSION}\n$")

foreach(name help exit_status)
  add_test(NAME cli_${name}
    COMMAND ${CMAKE_COMMAND} -DSRP=${srp_tool} -DWORK=${work}/cli_${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_${name}.cmake)
  set_tests_properties(cli_${name} PROPERTIES TIMEOUT 120)
endforeach()

if(NOT (SRP_SANITIZE OR SRP_TSAN OR SRP_FUZZ))
  add_test(NAME cli_bench_bop
    COMMAND ${CMAKE_COMMAND} -DSRP=${srp_tool} -DWORK=${work}/cli_bench_bop -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_bop.cmake)
  set_tests_properties(cli_bench_bop PROPERTIES TIMEOUT 300)
  add_test(NAME installed_tool_moved
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
            -DBINDIR=${CMAKE_INSTALL_BINDIR} -DDATADIR=${CMAKE_INSTALL_DATADIR} -DWORK=${work}/installed_tool_moved
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_installed_tool.cmake)
  set_tests_properties(installed_tool_moved PROPERTIES TIMEOUT 300)
endif()
