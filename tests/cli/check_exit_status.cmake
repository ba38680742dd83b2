# ctest cli_exit_status: 0 success, 1 error (the command line is fine, the input is not), 2 usage
# error (unknown command or option, missing or malformed argument). -D: SRP, WORK.
include(${CMAKE_CURRENT_LIST_DIR}/common.cmake)
expect_rc(0 tableware ${WORK}/tableware)
expect_rc(0 catalog ${WORK}/tableware/catalog.json)
# 2: usage errors, each with a pointer to the command's help.
foreach(args "no-such-command" "catalog" "catalog;a;b" "catalog;x;--bogus" "estimate;--catalog;tableware"
             "render;s.json;--lod;two" "render;s.json;--backend;vulkan" "bench;ds;--particles" "eval;ds"
             "plan;--init;a.json" "gen;tray;out;--det-jitter;-1" "demo;extra" "version;--bogus")
  expect_rc(2 ${args})
  if(NOT args STREQUAL "no-such-command" AND NOT run_err MATCHES "usage error: .*--help lists the options")
    message(FATAL_ERROR "srp ${args}: no usage message:\n${run_err}")
  endif()
endforeach()
# 1: errors of the input.
expect_rc(1 catalog ${WORK}/no-such-catalog.json)
if(NOT run_err MATCHES "^srp catalog: error: ")
  message(FATAL_ERROR "srp catalog (missing file): ${run_err}")
endif()
expect_rc(1 eval ${WORK}/no-such-dataset ${WORK}/results.csv)
file(WRITE ${WORK}/bad.json "{ not json")
expect_rc(1 graph ${WORK}/bad.json)
