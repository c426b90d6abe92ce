# SPDX-License-Identifier: MIT
# The pose module alone (it links no filter), then the filter feeding it.
bb_add_gtest(pose_history SOURCES test_pose_history.cpp LIBS bb_pose bb_core)
bb_add_gtest(pose_fusion SOURCES test_pose_fusion.cpp LIBS bb_fusion bb_pose bb_core)
