# libFuzzer targets (SRP_FUZZ=ON, clang only; docs/testing.md): one per parser of outside input.
# They link the library built with -fsanitize=fuzzer-no-link,address,undefined (top CMakeLists.txt)
# and add libFuzzer's main. fuzz_seeds writes their seed corpora into build/fuzz-corpus/<name>/ at
# build time from the bundled data; scripts/test.sh runs each for a few seconds, scripts/fuzz.sh longer.
set(SRP_FUZZ_INTERNAL catalog_json scene_json detections_json bop_json pddl mesh urdf)
foreach(name ${SRP_FUZZ_INTERNAL})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE srp_internal)
endforeach()
target_compile_definitions(fuzz_urdf PRIVATE SRP_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
# Image views go through the C ABI (srp_frame_validate, srp_estimate, srp_render in libsrp.so).
add_executable(fuzz_image fuzz_image.cpp)
target_link_libraries(fuzz_image PRIVATE srp)
set(SRP_FUZZ_TARGETS ${SRP_FUZZ_INTERNAL} image)
foreach(name ${SRP_FUZZ_TARGETS})
  target_compile_options(fuzz_${name} PRIVATE ${SRP_WARNINGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()

add_executable(fuzz_seeds fuzz_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE srp_internal)
set(SRP_FUZZ_CORPUS ${CMAKE_BINARY_DIR}/fuzz-corpus)
add_custom_command(
  OUTPUT ${SRP_FUZZ_CORPUS}/.stamp
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${SRP_FUZZ_CORPUS}
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:fuzz_seeds> ${SRP_FUZZ_CORPUS}
          ${CMAKE_SOURCE_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${SRP_FUZZ_CORPUS}/.stamp
  DEPENDS fuzz_seeds ${CMAKE_SOURCE_DIR}/data/demo_scene.json ${CMAKE_SOURCE_DIR}/data/tray_init.json
          ${CMAKE_SOURCE_DIR}/data/tray_goal.json ${CMAKE_SOURCE_DIR}/data/robots/fetch_like.urdf
          ${CMAKE_SOURCE_DIR}/data/robots/fetch_like.robot.json
  COMMENT "Writing the fuzz seed corpora into ${SRP_FUZZ_CORPUS}")
add_custom_target(fuzz_corpus ALL DEPENDS ${SRP_FUZZ_CORPUS}/.stamp)

# ctest replays every seed through its target (seconds): the corpora stay valid and crash-free.
# tests/fuzz/regressions/<name>/ keeps the inputs that once crashed or hung a target (named after
# what they did); they are replayed too, and scripts/fuzz.sh mutates them along with the seeds.
foreach(name ${SRP_FUZZ_TARGETS})
  add_test(NAME fuzz_${name}_seeds COMMAND fuzz_${name} -runs=0 ${SRP_FUZZ_CORPUS}/${name})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    add_test(NAME fuzz_${name}_regressions
             COMMAND fuzz_${name} -runs=0 -timeout=10 ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
  endif()
endforeach()
