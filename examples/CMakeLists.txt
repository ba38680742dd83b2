# The C examples (docs/testing.md, "Examples"): short programs a user would copy, built as strict C99 against
# libsrp.so and its public header only, and run by ctest (tests/CMakeLists.txt), some under valgrind.
set(SRP_EXAMPLES plan_between_scenes tray_setting_loop)
find_package(PNG)
if(PNG_FOUND)
  list(APPEND SRP_EXAMPLES estimate_from_depth)  # reads its depth PNG with libpng
else()
  message(STATUS "libpng not found: examples/estimate_from_depth.c is not built (apt install libpng-dev)")
endif()
foreach(name ${SRP_EXAMPLES})
  add_executable(${name} ${name}.c)
  set_target_properties(${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
  target_compile_options(${name} PRIVATE -Wall -Wextra -pedantic -Werror)
  target_link_libraries(${name} PRIVATE srp m)
endforeach()
if(TARGET estimate_from_depth)
  target_link_libraries(estimate_from_depth PRIVATE PNG::PNG)
endif()
set(SRP_EXAMPLES ${SRP_EXAMPLES} PARENT_SCOPE)
