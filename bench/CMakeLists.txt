# Each bench/bench_*.cpp is a benchmark program that prints JSON (never part of ctest).
file(GLOB SRP_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${SRP_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE srp_internal)
  target_compile_options(${name} PRIVATE ${SRP_FAST_MATH})
  target_compile_definitions(${name} PRIVATE SRP_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
                                             SRP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
