# ctest rust_bindings: `cargo test --offline` of bindings/rust against this build's libsrp.so, then
# the tray_plan example. -D: CARGO, SOURCE_DIR, LIB_DIR, TARGET_DIR, WORK, C_COMPILER.
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(env ${CMAKE_COMMAND} -E env SRP_LIB_DIR=${LIB_DIR} SRP_INCLUDE_DIR=${SOURCE_DIR}/include
        CARGO_TARGET_DIR=${TARGET_DIR} SRP_TEST_WORK=${WORK} SRP_DATA_DIR=${SOURCE_DIR}/data CC=${C_COMPILER})
set(manifest --manifest-path ${SOURCE_DIR}/bindings/rust/Cargo.toml)
foreach(step "test;--offline;--locked;--workspace" "run;--offline;--locked;-q;-p;srp;--example;tray_plan;--;${SOURCE_DIR}/data;${WORK}/example")
  list(INSERT step 1 ${manifest})
  execute_process(COMMAND ${env} ${CARGO} ${step} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cargo ${step} failed (${rc})")
  endif()
endforeach()
