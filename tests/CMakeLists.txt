# Each tests/test_*.cpp is its own GoogleTest program linked against the internal library; each
# tests/c_*.c is a C program linked against libsrp.so only. All run under ctest.
find_package(GTest REQUIRED)
include(GoogleTest)

set(SRP_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "The project's shared test data (optional)")

file(GLOB SRP_CXX_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${SRP_CXX_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/support/test_support.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE srp_internal GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SRP_SHARED_DATA="${SRP_SHARED_DATA}"
                                             SRP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()

file(GLOB SRP_C_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/c_*.c)
foreach(src ${SRP_C_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(${name} PRIVATE -Wall -Wextra -pedantic -Werror)
  target_link_libraries(${name} PRIVATE srp m)
  add_test(NAME ${name} COMMAND ${name} ${CMAKE_BINARY_DIR}/test-work/${name})
endforeach()

# The public header alone compiles as strict C99 and as C++17.
add_test(NAME header_c99
  COMMAND ${CMAKE_C_COMPILER} -std=c99 -Wall -Wextra -pedantic -Werror -fsyntax-only
          -I${CMAKE_SOURCE_DIR}/include -x c ${CMAKE_SOURCE_DIR}/include/srp/srp.h)
add_test(NAME header_cxx17
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -Wall -Wextra -pedantic -Werror -fsyntax-only
          -I${CMAKE_SOURCE_DIR}/include -x c++ ${CMAKE_SOURCE_DIR}/include/srp/srp.h)
# The README's C tour compiles against the headers as they are.
add_test(NAME readme_c_tour
  COMMAND ${CMAKE_COMMAND} -DREADME=${CMAKE_SOURCE_DIR}/README.md -DINCLUDE=${CMAKE_SOURCE_DIR}/include
          -DCC=${CMAKE_C_COMPILER} -DOUT=${CMAKE_BINARY_DIR}/test-work/readme_c_tour.c
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_tour.cmake)
# libsrp.so exports nothing but srp_* symbols.
add_test(NAME exported_symbols
  COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:srp> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)

# ---- Hardening (docs/testing.md): the C ABI abuse suite reads the header it must cover. ----
if(TARGET c_abuse_test)
  file(GLOB SRP_ABUSE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/abuse/*.c)
  target_sources(c_abuse_test PRIVATE ${SRP_ABUSE_SOURCES})
  target_include_directories(c_abuse_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  file(GLOB SRP_PUBLIC_HEADER_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/include/srp/*.h)
  set(SRP_PUBLIC_HEADER_LIST "")
  foreach(h ${SRP_PUBLIC_HEADER_FILES})
    string(APPEND SRP_PUBLIC_HEADER_LIST "\"${h}\",")
  endforeach()
  target_compile_definitions(c_abuse_test PRIVATE "SRP_PUBLIC_HEADERS=${SRP_PUBLIC_HEADER_LIST}"
                                                  SRP_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
endif()
# test_concurrency drives the C ABI (libsrp.so) from several threads; the log-sink case uses the
# internal sink directly (srp_internal, linked above).
if(TARGET test_concurrency)
  target_link_libraries(test_concurrency PRIVATE srp)
endif()

# ---- Bindings and install (docs/c_api.md, README): tests/bindings/CMakeLists.txt -------
add_subdirectory(bindings)

# ---- Motion: the C motion test reads the bundled robot and tray scenes. ----
if(TARGET c_motion_test)
  target_compile_definitions(c_motion_test PRIVATE SRP_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
endif()
if(TARGET c_execute_test)
  target_compile_definitions(c_execute_test PRIVATE SRP_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
endif()

# ---- The srp tool: help, version, exit status, bench/eval BOP files, the installed tool moved ----
add_subdirectory(cli)

# ---- The C examples (examples/), run as a user would: tests/examples/ ---------------------------
if(SRP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
