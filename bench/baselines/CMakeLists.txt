# The paper's baselines (docs/benchmarks.md, "Baselines"): srp_baseline, built with -DSRP_BUILD_BASELINES=ON.
# Needs PCL 1.13 (libpcl-dev: scripts/install-deps.sh --baselines) and OpenCV's surface_matching
# (libopencv-contrib-dev). Only the PCL components used are linked: PCL_LIBRARIES of a wider
# find_package could drag VTK and libGL in (libGL before OSMesa breaks the renderer).
find_package(PCL 1.13 QUIET COMPONENTS common kdtree search features registration sample_consensus filters)
if(NOT PCL_FOUND)
  message(FATAL_ERROR "SRP_BUILD_BASELINES=ON needs PCL 1.13: install the Debian package 'libpcl-dev' "
                      "(or run scripts/install-deps.sh --baselines)")
endif()
find_package(OpenCV QUIET COMPONENTS core surface_matching)
if(NOT OpenCV_FOUND)
  message(FATAL_ERROR "SRP_BUILD_BASELINES=ON needs OpenCV's surface_matching: install 'libopencv-contrib-dev'")
endif()

add_executable(srp_baseline
  srp_baseline.cpp baseline_common.cpp point_clouds.cpp icp_refine.cpp
  fpfh_ransac_icp.cpp ppf_icp.cpp bf_icp.cpp)
target_include_directories(srp_baseline SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(srp_baseline PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(srp_baseline PRIVATE srp_internal ${PCL_LIBRARIES} opencv_core opencv_surface_matching)
# -Wno-array-bounds: GCC 12 false positives inside Eigen's AVX packets as PCL instantiates them.
target_compile_options(srp_baseline PRIVATE ${SRP_WARNINGS} -Wno-array-bounds)
