# SPDX-License-Identifier: MIT
# bb_pose: between the filter and the overlay (docs/FUSION.md, the pose
# module). The pose history with the covariance of each stored time,
# interpolation and prediction to a frame's time, the camera extrinsics, and
# PoseEstimate, the one type the overlay reads. Knows nothing of the EKF:
# the estimator (bb_fusion) pushes states into a PoseHistory and, ahead of
# its history, hands in its own prediction.
add_library(bb_pose STATIC pose_estimate.cpp pose_history.cpp extrinsics.cpp)
target_include_directories(bb_pose PUBLIC include)
target_link_libraries(bb_pose PUBLIC bb_core Eigen3::Eigen PRIVATE bb_build_flags)
set_target_properties(bb_pose PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
