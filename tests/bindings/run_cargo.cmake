# ctest rust_bindings: the Rust crates as a user outside the repository builds them, with Debian's
# toolchain (cargo/rustc 1.63, the crates' rust-version): `cmake --install` into WORK/prefix, the
# crates copied to WORK/crates, then `cargo test --offline` and the tray_plan example there with
# PKG_CONFIG_PATH as the only hint (no SRP_* variables): srp-sys finds the library and the header
# through pkg-config, srp's tests the data through its pkgdatadir.
# -D: CARGO, RUSTC, BUILD_DIR, SOURCE_DIR, LIBDIR (CMAKE_INSTALL_LIBDIR), TARGET_DIR, WORK, C_COMPILER.
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/cargo-home)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
file(COPY ${SOURCE_DIR}/bindings/rust/ DESTINATION ${WORK}/crates PATTERN target EXCLUDE)
get_filename_component(toolchain ${RUSTC} DIRECTORY)
set(env ${CMAKE_COMMAND} -E env --unset=SRP_LIB_DIR --unset=SRP_INCLUDE_DIR --unset=SRP_DATA_DIR
        --unset=LD_LIBRARY_PATH --unset=RUSTUP_TOOLCHAIN PATH=${toolchain}:$ENV{PATH}
        RUSTC=${RUSTC} CARGO_HOME=${WORK}/cargo-home CARGO_TARGET_DIR=${TARGET_DIR}
        PKG_CONFIG_PATH=${WORK}/prefix/${LIBDIR}/pkgconfig SRP_TEST_WORK=${WORK} CC=${C_COMPILER})
execute_process(COMMAND ${RUSTC} --version OUTPUT_VARIABLE version)
message(STATUS "toolchain: ${version}")
set(manifest --manifest-path ${WORK}/crates/Cargo.toml)
foreach(step "test;--offline;--locked;--workspace" "run;--offline;--locked;-q;-p;srp;--example;tray_plan")
  list(INSERT step 1 ${manifest})
  execute_process(COMMAND ${env} ${CARGO} ${step} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "cargo ${step} failed (${rc})")
  endif()
endforeach()
