# Bindings and install tests (README "Bindings, CMake and pkg-config"):
#   bindings_drift     include/srp/srp.h against the Python and Rust declarations (stdlib Python)
#   install_consumer   cmake --install into a scratch prefix + a separate C consumer (CMake, pkg-config)
#   python_bindings    the pytest suite of bindings/python on this build's libsrp.so (skips without
#                      numpy/pytest)
#   python_wheel       the libsrp wheel (libsrp.so bundled) built offline, installed into a fresh venv,
#                      the pytest suite run there
#   rust_bindings      Debian's cargo/rustc 1.63: cargo test --offline + the example on a copy of the
#                      crates outside the tree, against an installed prefix found through pkg-config
# The ones that load libsrp.so from an uninstrumented program (Python, cargo, the consumer) are not
# registered in sanitizer builds: the sanitized libsrp.so expects the runtime in the executable.
find_program(SRP_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SRP_PYTHON3 NAMES python3)
# Debian's toolchain (scripts/install-deps.sh: cargo), whatever else is on PATH (a rustup toolchain
# would not show whether the crates build with the rust-version they state).
find_program(SRP_DEBIAN_CARGO NAMES cargo PATHS /usr/bin NO_DEFAULT_PATH)
find_program(SRP_DEBIAN_RUSTC NAMES rustc PATHS /usr/bin NO_DEFAULT_PATH)
set(work ${CMAKE_BINARY_DIR}/test-work)

if(SRP_PYTHON3)
  add_test(NAME bindings_drift COMMAND ${SRP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_bindings.py ${CMAKE_SOURCE_DIR})
endif()

if(NOT (SRP_SANITIZE OR SRP_TSAN OR SRP_FUZZ))
  add_test(NAME install_consumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
            -DWORK=${work}/install_consumer -DLIBDIR=${CMAKE_INSTALL_LIBDIR} -DC_COMPILER=${CMAKE_C_COMPILER}
            -P ${CMAKE_SOURCE_DIR}/tests/consumer/run_consumer.cmake)
  set_tests_properties(install_consumer PROPERTIES TIMEOUT 120)

  if(SRP_PYTHON3)
    add_test(NAME python_bindings
      COMMAND ${SRP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_python.py pytest $<TARGET_FILE:srp>
              ${CMAKE_SOURCE_DIR} ${work}/python_bindings)
    add_test(NAME python_wheel
      COMMAND ${SRP_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/run_python.py wheel $<TARGET_FILE:srp>
              ${CMAKE_SOURCE_DIR} ${work}/python_wheel)
    set_tests_properties(python_bindings python_wheel PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
  endif()

  if(SRP_DEBIAN_CARGO AND SRP_DEBIAN_RUSTC)
    add_test(NAME rust_bindings
      COMMAND ${CMAKE_COMMAND} -DCARGO=${SRP_DEBIAN_CARGO} -DRUSTC=${SRP_DEBIAN_RUSTC} -DBUILD_DIR=${CMAKE_BINARY_DIR}
              -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DLIBDIR=${CMAKE_INSTALL_LIBDIR}
              -DTARGET_DIR=${CMAKE_BINARY_DIR}/rust-target -DWORK=${work}/rust_bindings
              -DC_COMPILER=${CMAKE_C_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cargo.cmake)
    set_tests_properties(rust_bindings PROPERTIES TIMEOUT 900)
  else()
    add_test(NAME rust_bindings COMMAND ${CMAKE_COMMAND} -E echo
             "Debian's cargo and rustc (/usr/bin) are missing: scripts/install-deps.sh installs them")
    set_tests_properties(rust_bindings PROPERTIES WILL_FAIL ON)
  endif()
endif()
