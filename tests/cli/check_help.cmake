# ctest cli_help: `srp --help` lists every command; `srp COMMAND --help` (and -h, anywhere after the
# command) prints that command's page, on which every option shows its default or says it is
# required, and the exit status is stated. -D: SRP, WORK.
include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)
set(commands demo tableware catalog render gen estimate bench eval symmetries graph plan tray-demo version)
expect_rc(0 --help)
set(usage "${run_out}")
foreach(cmd ${commands})
  if(NOT usage MATCHES "\n  ${cmd} ")
    message(FATAL_ERROR "srp --help does not list ${cmd}:\n${usage}")
  endif()
endforeach()
if(NOT usage MATCHES "exit status: 0 success, 1 error[^\n]*, 2 usage error")
  message(FATAL_ERROR "srp --help does not state the exit status:\n${usage}")
endif()
expect_rc(2)  # no command: the usage on stderr, status 2
foreach(cmd ${commands})
  expect_rc(0 ${cmd} --help)
  set(page "${run_out}")
  if(NOT page MATCHES "^usage: srp ${cmd}" OR NOT page MATCHES "exit status: 0 success")
    message(FATAL_ERROR "srp ${cmd} --help is not that command's page:\n${page}")
  endif()
  # Each option line "  --name ..." has a default or "(required)"; a long option head puts its
  # description on the next line, so options are counted against defaults.
  string(REGEX MATCHALL "\n  --[a-z]" options "${page}")
  string(REGEX MATCHALL "\\(default: " defaults "${page}")
  string(REGEX MATCHALL "\\(required\\)" required "${page}")
  list(LENGTH options n_options)
  list(LENGTH defaults n_defaults)
  list(LENGTH required n_required)
  math(EXPR n_defaults "${n_defaults} + ${n_required}")
  math(EXPR n_options "${n_options} - 1")  # --help, -h
  if(NOT n_options EQUAL n_defaults)
    message(FATAL_ERROR "srp ${cmd} --help: ${n_options} options but ${n_defaults} defaults:\n${page}")
  endif()
  message(STATUS "srp ${cmd} --help: ${n_options} options, each with its default")
endforeach()
# The options of the estimator name their units and the values the code uses.
expect_rc(0 estimate -h)
foreach(want "--particles P +particles per object filter \\(default: 625\\)" "--budget SECONDS.*\\(default: 0 s"
             "--roi-side PX.*\\(default: 64 px\\)" "--detector-distances MIN:MAX:N.*metres"
             "--match-threshold P.*\\(default: 80 %\\)" "--depth D.png.*millimetres per unit.*\\(required\\)")
  if(NOT run_out MATCHES "${want}")
    message(FATAL_ERROR "srp estimate --help lacks '${want}':\n${run_out}")
  endif()
endforeach()
expect_rc(0 bench --scenes 1 --help)
if(NOT run_out MATCHES "^usage: srp bench DATASET" OR NOT run_out MATCHES "--method NAME")
  message(FATAL_ERROR "srp bench --scenes 1 --help:\n${run_out}")
endif()
