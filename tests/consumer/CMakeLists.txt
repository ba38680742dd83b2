# A separate C project using an installed libsrp, the two ways a user would:
#   cmake -S tests/consumer -B B -DCMAKE_PREFIX_PATH=PREFIX             (find_package(srp CONFIG))
#   PKG_CONFIG_PATH=PREFIX/lib/pkgconfig cmake -S tests/consumer -B B -DSRP_CONSUMER_PKGCONFIG=ON
# run_consumer.cmake drives both from ctest (install_consumer).
cmake_minimum_required(VERSION 3.20)
project(srp_consumer LANGUAGES C)
option(SRP_CONSUMER_PKGCONFIG "Find libsrp through pkg-config instead of its CMake package" OFF)

add_executable(srp_consumer main.c)
set_target_properties(srp_consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(srp_consumer PRIVATE -Wall -Wextra -pedantic -Werror)
if(SRP_CONSUMER_PKGCONFIG)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(SRP REQUIRED IMPORTED_TARGET srp)
  target_link_libraries(srp_consumer PRIVATE PkgConfig::SRP)
  message(STATUS "srp via pkg-config: ${SRP_VERSION} in ${SRP_LIBDIR}")
else()
  find_package(srp 0.1 CONFIG REQUIRED)
  target_link_libraries(srp_consumer PRIVATE srp::srp)
  message(STATUS "srp via CMake package: ${srp_VERSION} in ${srp_DIR}")
endif()
