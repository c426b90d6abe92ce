# SPDX-License-Identifier: MIT
bb_add_gtest(vision_marks SOURCES test_marks_pure.cpp LIBS bb_vision_marks)
# On the simulator's frames: needs the renderer (host set only, label gl).
if(BB_TEST_SET STREQUAL "all")
  bb_add_gtest(vision_marks_render SOURCES test_marks_render.cpp LIBS bb_vision_marks bb_sim_render_demo_scenes LABELS gl)
endif()
