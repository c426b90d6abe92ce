# SPDX-License-Identifier: MIT
# bb_fusion: the INS/GNSS/heading error-state filter (docs/FUSION.md).
# No clocks, no files, no threads, no configuration: FusionParams in,
# samples in, poses out (through bb_pose: the history with the covariance of
# each time, the extrinsics, PoseEstimate). The headers beside the sources
# (error_model.h, measurement_models.h, ...) are internal; the public API is
# include/.
add_library(bb_fusion STATIC
  mechanize.cpp error_state.cpp measurement_models.cpp deviation.cpp
  fusion.cpp delay_queue.cpp alignment.cpp gnss_update.cpp heading_update.cpp water_update.cpp attitude_update.cpp camera_update.cpp gnss_consistency.cpp imu_less.cpp pose.cpp
  status.cpp)
target_include_directories(bb_fusion PUBLIC include)
target_link_libraries(bb_fusion PUBLIC bb_pose bb_core bb_common Eigen3::Eigen PRIVATE bb_build_flags)
set_target_properties(bb_fusion PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)

# bb_fusion_config: FusionParams from bridgebox.yaml.
add_subdirectory(config)
