cmake_minimum_required(VERSION 3.20)
project(srp VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SRP_BUILD_TESTS "Build the tests" ON)
option(SRP_BUILD_BENCH "Build the benchmark programs" ON)
option(SRP_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(SRP_FUZZ "Build the libFuzzer targets in tests/fuzz (clang only; implies SRP_SANITIZE)" OFF)
option(SRP_TSAN "Build with ThreadSanitizer (clang; not with SRP_SANITIZE; scripts/tsan.sh)" OFF)
option(SRP_NATIVE "Tune for the build machine's CPU (-march=native)" OFF)
option(SRP_BUILD_BASELINES "Build the paper's baselines in bench/baselines (needs libpcl-dev)" OFF)
option(SRP_BUILD_ROS "Build the ROS 1 nodes in bindings/ros (Debian's ROS: scripts/install-deps.sh --ros)" OFF)

# ---- Dependencies: every one from Debian; a missing one names its package. -------------------
find_package(PkgConfig)
macro(srp_require found package what)
  if(NOT ${found})
    message(FATAL_ERROR "libsrp needs ${what}: install the Debian package '${package}' "
                        "(or run scripts/install-deps.sh)")
  endif()
endmacro()
srp_require(PkgConfig_FOUND pkg-config "pkg-config")
find_package(Eigen3 3.3 CONFIG QUIET)
srp_require(Eigen3_FOUND libeigen3-dev "Eigen 3")
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs rgbd)
srp_require(OpenCV_FOUND libopencv-contrib-dev "OpenCV (core, imgproc, imgcodecs; rgbd from contrib for LINEMOD)")
pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
srp_require(OSMESA_FOUND libosmesa6-dev "OSMesa")
find_package(assimp CONFIG QUIET)
srp_require(assimp_FOUND libassimp-dev "assimp")
find_package(fcl 0.7 CONFIG QUIET)
srp_require(fcl_FOUND libfcl-dev "FCL 0.7")
find_package(ompl QUIET)
srp_require(OMPL_FOUND libompl-dev "OMPL (with libboost-serialization-dev, libboost-filesystem-dev, libboost-system-dev)")
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
srp_require(CHOLMOD_LIBRARY libsuitesparse-dev "CHOLMOD (SuiteSparse)")
srp_require(CHOLMOD_INCLUDE_DIR libsuitesparse-dev "CHOLMOD headers (SuiteSparse)")
find_package(meshoptimizer CONFIG QUIET)
srp_require(meshoptimizer_FOUND libmeshoptimizer-dev "meshoptimizer")
find_package(nlohmann_json 3 CONFIG QUIET)
srp_require(nlohmann_json_FOUND nlohmann-json3-dev "nlohmann-json")
find_package(Bullet QUIET)
srp_require(BULLET_FOUND libbullet-dev "Bullet physics")
# BulletConfig.cmake gives include and library paths relative to its root.
set(SRP_BULLET_INCLUDE_DIRS "")
foreach(dir ${BULLET_INCLUDE_DIRS})
  list(APPEND SRP_BULLET_INCLUDE_DIRS ${BULLET_ROOT_DIR}/${dir})
endforeach()
find_package(urdfdom CONFIG QUIET)
srp_require(urdfdom_FOUND liburdfdom-dev "urdfdom (URDF parsing)")
find_package(Threads REQUIRED)

# ---- Compiler flags ---------------------------------------------------------------------------
set(SRP_WARNINGS -Wall -Wextra -Wpedantic -Wno-unused-parameter)
# -fno-math-errno lets sqrt vectorise in the likelihood and raster loops (DEPENDENCIES.md).
set(SRP_FAST_MATH -fno-math-errno)
if(SRP_NATIVE)
  list(APPEND SRP_FAST_MATH -march=native)
else()
  # AVX2 + FMA is the baseline of the machines this runs on (x86-64-v3).
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    list(APPEND SRP_FAST_MATH -mavx2 -mfma -mf16c)
  endif()
endif()
# ---- Sanitizers and fuzzing (docs/testing.md) ---------------------------------------------
if(SRP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SRP_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_C_COMPILER=clang "
                        "-DCMAKE_CXX_COMPILER=clang++ (Debian packages clang, libclang-rt-14-dev)")
  endif()
  set(SRP_SANITIZE ON)
endif()
if(SRP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_C_COMPILER_ID STREQUAL "Clang")
    # C programs (tests/c_*.c) linking the C++ library need UBSan's C++ half (vptr, function checks).
    add_link_options($<$<LINK_LANGUAGE:C>:-fsanitize-link-c++-runtime> $<$<LINK_LANGUAGE:C>:-lstdc++>)
  endif()
endif()
if(SRP_TSAN)
  if(SRP_SANITIZE)
    message(FATAL_ERROR "SRP_TSAN=ON cannot be combined with SRP_SANITIZE or SRP_FUZZ (one sanitizer runtime)")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

# ---- The internal library (static, PIC): everything below the C boundary ---------------------
file(GLOB SRP_INTERNAL_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/core/*.cpp
  ${CMAKE_SOURCE_DIR}/src/model/*.cpp
  ${CMAKE_SOURCE_DIR}/src/io/*.cpp
  ${CMAKE_SOURCE_DIR}/src/render/*.cpp
  ${CMAKE_SOURCE_DIR}/src/scene/*.cpp
  ${CMAKE_SOURCE_DIR}/src/task/*.cpp
  ${CMAKE_SOURCE_DIR}/src/sim/*.cpp
  ${CMAKE_SOURCE_DIR}/src/eval/*.cpp
  ${CMAKE_SOURCE_DIR}/src/perceive/*.cpp
  ${CMAKE_SOURCE_DIR}/src/motion/*.cpp
  ${CMAKE_SOURCE_DIR}/src/execute/*.cpp)
add_library(srp_internal STATIC ${SRP_INTERNAL_SOURCES})
target_include_directories(srp_internal PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/include)
# The -m flags are PUBLIC: they change Eigen's alignment of fixed-size types (Isometry3f is 32-byte
# aligned with AVX, 16 without), so every target sharing srp_internal's structs (RenderItem, ...)
# must compile with the same ones or the struct layouts differ.
target_compile_options(srp_internal PRIVATE ${SRP_WARNINGS} PUBLIC ${SRP_FAST_MATH})
target_compile_definitions(srp_internal PUBLIC SRP_BUILDING_LIBRARY)
target_include_directories(srp_internal SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR} ${OMPL_INCLUDE_DIRS}
                           ${SRP_BULLET_INCLUDE_DIRS})
target_link_libraries(srp_internal
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_rgbd PkgConfig::OSMESA assimp::assimp
          meshoptimizer::meshoptimizer fcl urdfdom::urdfdom_model ${CHOLMOD_LIBRARY} ${OMPL_LIBRARIES} ${BULLET_LIBRARIES})
set_target_properties(srp_internal PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# ---- libsrp.so: the C ABI --------------------------------------------------------------------
file(GLOB SRP_CAPI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/capi/*.cpp)
add_library(srp SHARED ${SRP_CAPI_SOURCES})
target_link_libraries(srp PRIVATE srp_internal)
target_compile_options(srp PRIVATE ${SRP_WARNINGS})
target_include_directories(srp PRIVATE ${CMAKE_SOURCE_DIR})
target_include_directories(srp PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
set_target_properties(srp PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  LINK_DEPENDS ${CMAKE_SOURCE_DIR}/capi/srp.map)
target_link_options(srp PRIVATE -Wl,--version-script=${CMAKE_SOURCE_DIR}/capi/srp.map
                                 -Wl,--exclude-libs,ALL -Wl,--no-undefined)

# ---- the srp tool ----------------------------------------------------------------------------
file(GLOB SRP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/cli/*.cpp)
add_executable(srp_cli ${SRP_CLI_SOURCES})
set_target_properties(srp_cli PROPERTIES OUTPUT_NAME srp)
target_link_libraries(srp_cli PRIVATE srp_internal opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_options(srp_cli PRIVATE ${SRP_WARNINGS})
# The tool finds its data (data/: the demo and tray scenes, the robots) relative to itself:
# <prefix>/<bindir>/../<datadir>/srp/data once installed, and the same relative path in the build
# tree, where build/share/srp/data links to the source's data/ (cli/data_dir.hpp). No source path
# is compiled in, so an installed prefix can be moved. --version prints the project version.
include(GNUInstallDirs)
file(RELATIVE_PATH SRP_DATA_FROM_BIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/srp/data)
target_compile_definitions(srp_cli PRIVATE SRP_DATA_FROM_BIN="${SRP_DATA_FROM_BIN}" SRP_PROJECT_VERSION="${PROJECT_VERSION}")
get_filename_component(SRP_BUILD_DATA_DIR ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${SRP_DATA_FROM_BIN} ABSOLUTE)
if(NOT EXISTS ${SRP_BUILD_DATA_DIR})
  get_filename_component(parent ${SRP_BUILD_DATA_DIR} DIRECTORY)
  file(MAKE_DIRECTORY ${parent})
  file(CREATE_LINK ${CMAKE_SOURCE_DIR}/data ${SRP_BUILD_DATA_DIR} SYMBOLIC)
endif()

# ---- Install (README "Bindings, CMake and pkg-config") ---------------------------------------
# libsrp.so (SONAME libsrp.so.0, with the libsrp.so dev symlink), include/srp/srp.h, the CMake package
# (find_package(srp CONFIG) -> srp::srp), srp.pc (its pkgdatadir: share/srp), the srp tool and
# share/srp/data. libsrp.so links its dependencies privately and
# the header is plain C, so neither the package nor srp.pc requires anything else.
# tests/consumer/run_consumer.cmake installs into a scratch prefix and builds a C program against it.
include(CMakePackageConfigHelpers)
# The include folder comes from srp's INSTALL_INTERFACE alone (an INCLUDES DESTINATION here would
# list it a second time in srpTargets.cmake).
install(TARGETS srp EXPORT srpTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS srp_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/srp/data)
install(DIRECTORY include/srp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(SRP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/srp)
install(EXPORT srpTargets NAMESPACE srp:: DESTINATION ${SRP_INSTALL_CMAKEDIR})
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/install/srpConfig.cmake @ONLY CONTENT [=[
# libsrp @PROJECT_VERSION@: the imported target srp::srp (libsrp.so and include/srp/srp.h, plain C).
include("${CMAKE_CURRENT_LIST_DIR}/srpTargets.cmake")
]=])
write_basic_package_version_file(${CMAKE_BINARY_DIR}/install/srpConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)  # the SONAME follows the major version
install(FILES ${CMAKE_BINARY_DIR}/install/srpConfig.cmake ${CMAKE_BINARY_DIR}/install/srpConfigVersion.cmake
  DESTINATION ${SRP_INSTALL_CMAKEDIR})
# srp.pc finds its prefix from its own location, so `cmake --install --prefix P` anywhere works.
file(RELATIVE_PATH SRP_PC_UP "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
foreach(kind LIBDIR INCLUDEDIR DATADIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${kind}}")
    set(SRP_PC_${kind} "${CMAKE_INSTALL_${kind}}")
  else()
    set(SRP_PC_${kind} "\${prefix}/${CMAKE_INSTALL_${kind}}")
  endif()
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/install/srp.pc @ONLY CONTENT [=[
prefix=${pcfiledir}/@SRP_PC_UP@
libdir=@SRP_PC_LIBDIR@
includedir=@SRP_PC_INCLUDEDIR@
pkgdatadir=@SRP_PC_DATADIR@/srp

Name: srp
Description: Semantic Robot Programming with DIGEST perception (C ABI)
Version: @PROJECT_VERSION@
Libs: -L${libdir} -lsrp
Cflags: -I${includedir}
]=])
install(FILES ${CMAKE_BINARY_DIR}/install/srp.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

option(SRP_BUILD_EXAMPLES "Build the C examples in examples/" ON)
if(SRP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(SRP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SRP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(SRP_BUILD_BASELINES)
  add_subdirectory(bench/baselines)
endif()
if(SRP_BUILD_ROS)
  add_subdirectory(bindings/ros)
endif()

# ---- Sanitizer build with clang, fuzz targets (docs/testing.md) -----------------------------
if((SRP_SANITIZE OR SRP_TSAN) AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # clang links its sanitizer runtimes statically into executables only, so a sanitized shared
  # library has undefined __asan_*/__ubsan_*/__tsan_* references that the executable resolves:
  # -Wl,--no-undefined cannot hold for libsrp.so in this build (it still does in every other).
  get_target_property(srp_link_options srp LINK_OPTIONS)
  list(REMOVE_ITEM srp_link_options -Wl,--no-undefined)
  set_target_properties(srp PROPERTIES LINK_OPTIONS "${srp_link_options}")
endif()
if(SRP_FUZZ)
  # Coverage instrumentation for what the fuzzers reach: the C ABI and the parsers with what they
  # fill in (core, io, model, scene, task, the detections reader, the robot description). The
  # compute kernels no fuzzer input gets to (rendering, the particle filter and detector, IK and
  # planning, evaluation, the simulator, the symmetry search) stay uninstrumented: coverage
  # callbacks on every comparison of their inner loops slow the ASan test run and guide no fuzzer.
  # The fuzzers themselves link -fsanitize=fuzzer.
  set(SRP_FUZZ_REACHED_SOURCES ${SRP_INTERNAL_SOURCES})
  list(FILTER SRP_FUZZ_REACHED_SOURCES EXCLUDE REGEX
       "/src/(render|perceive|motion|eval|sim|execute)/|/src/model/(geometric_symmetry|surface_distance|mesh_bvh)\\.cpp$")
  list(APPEND SRP_FUZZ_REACHED_SOURCES ${CMAKE_SOURCE_DIR}/src/perceive/detections.cpp
       ${CMAKE_SOURCE_DIR}/src/motion/robot_model.cpp ${CMAKE_SOURCE_DIR}/src/motion/robot_config.cpp
       ${CMAKE_SOURCE_DIR}/src/motion/kinematics.cpp)
  set_source_files_properties(${SRP_FUZZ_REACHED_SOURCES} PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
  target_compile_options(srp PRIVATE -fsanitize=fuzzer-no-link)
  add_subdirectory(tests/fuzz)
endif()
