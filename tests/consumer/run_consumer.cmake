# ctest install_consumer: `cmake --install BUILD_DIR --prefix WORK/prefix`, checks what was
# installed (files, SONAME, no private dependencies in the package or srp.pc, the include folder
# listed once), then configures, builds and runs tests/consumer with find_package(srp CONFIG) and
# with pkg-config, and compiles it once more by hand from `pkg-config --cflags --libs srp`.
# -D: BUILD_DIR, SOURCE_DIR, WORK, LIBDIR (CMAKE_INSTALL_LIBDIR), C_COMPILER.
cmake_minimum_required(VERSION 3.20)
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(run_out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
run("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
set(lib ${prefix}/${LIBDIR})
foreach(f ${lib}/libsrp.so ${lib}/libsrp.so.0 ${prefix}/include/srp/srp.h ${lib}/cmake/srp/srpConfig.cmake
          ${lib}/cmake/srp/srpConfigVersion.cmake ${lib}/cmake/srp/srpTargets.cmake ${lib}/pkgconfig/srp.pc)
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
if(NOT IS_SYMLINK ${lib}/libsrp.so OR NOT IS_SYMLINK ${lib}/libsrp.so.0)
  message(FATAL_ERROR "libsrp.so and libsrp.so.0 should be symlinks to the versioned file")
endif()
find_program(READELF readelf)
if(READELF)
  run("readelf" ${READELF} -d ${lib}/libsrp.so)
  if(NOT run_out MATCHES "SONAME\\) +Library soname: \\[libsrp\\.so\\.0\\]")
    message(FATAL_ERROR "SONAME is not libsrp.so.0:\n${run_out}")
  endif()
endif()
# Nothing private may leak into the installed package: srp::srp has no link interface and srp.pc
# no Requires; no dependency's name appears.
file(GLOB pkg_files ${lib}/cmake/srp/*.cmake)
foreach(f ${pkg_files} ${lib}/pkgconfig/srp.pc)
  file(READ ${f} text)
  if(text MATCHES "(INTERFACE_LINK_LIBRARIES|Requires|Libs\\.private|Eigen|opencv|OpenCV|assimp|[^a-z]fcl|[^a-z]ompl|Bullet|meshoptimizer|nlohmann|OSMESA|osmesa|urdfdom|cholmod|srp_internal)")
    message(FATAL_ERROR "${f} mentions a private dependency (${CMAKE_MATCH_1})")
  endif()
endforeach()

# srp::srp's include folder is listed once (an INCLUDES DESTINATION beside the INSTALL_INTERFACE
# include directory would list it twice).
file(READ ${lib}/cmake/srp/srpTargets.cmake targets_text)
if(NOT targets_text MATCHES "INTERFACE_INCLUDE_DIRECTORIES \"([^\"]*)\"")
  message(FATAL_ERROR "srpTargets.cmake sets no INTERFACE_INCLUDE_DIRECTORIES")
endif()
set(include_dirs "${CMAKE_MATCH_1}")
set(unique_dirs ${include_dirs})
list(REMOVE_DUPLICATES unique_dirs)
if(NOT include_dirs STREQUAL unique_dirs)
  message(FATAL_ERROR "srpTargets.cmake lists an include folder more than once: ${include_dirs}")
endif()

set(scene ${SOURCE_DIR}/data/tray_init.json)
# 1. find_package(srp CONFIG REQUIRED)
run("configure (CMake package)" ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK}/cmake
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_BUILD_TYPE=Release)
run("build (CMake package)" ${CMAKE_COMMAND} --build ${WORK}/cmake)
run("run (CMake package)" ${WORK}/cmake/srp_consumer ${scene})
message(STATUS "find_package: ${run_out}")
# 2. pkg-config through CMake's FindPkgConfig
set(pcenv ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${lib}/pkgconfig)
run("configure (pkg-config)" ${pcenv} ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK}/pkgconfig
    -DSRP_CONSUMER_PKGCONFIG=ON -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_BUILD_TYPE=Release)
run("build (pkg-config)" ${CMAKE_COMMAND} --build ${WORK}/pkgconfig)
run("run (pkg-config)" ${WORK}/pkgconfig/srp_consumer ${scene})
message(STATUS "pkg-config (CMake): ${run_out}")
# 3. plain pkg-config on a compiler command line
find_program(PKG_CONFIG pkg-config REQUIRED)
run("pkg-config" ${pcenv} ${PKG_CONFIG} --cflags --libs srp)
separate_arguments(flags UNIX_COMMAND "${run_out}")
run("pkg-config --variable=libdir" ${pcenv} ${PKG_CONFIG} --variable=libdir srp)
string(STRIP "${run_out}" pc_libdir)
run("cc (pkg-config)" ${C_COMPILER} -std=c99 -Wall -Wextra -pedantic -Werror ${SOURCE_DIR}/tests/consumer/main.c
    ${flags} -Wl,-rpath,${pc_libdir} -o ${WORK}/srp_consumer_cc)
run("run (cc)" ${WORK}/srp_consumer_cc ${scene})
message(STATUS "pkg-config (cc): ${run_out}")
