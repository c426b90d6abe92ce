# SPDX-License-Identifier: MIT
bb_add_gtest(nav_merge SOURCES test_merge.cpp LIBS bb_nav)
bb_add_gtest(nav_ageing SOURCES test_ageing.cpp LIBS bb_nav)
bb_add_gtest(nav_cpa SOURCES test_cpa.cpp LIBS bb_nav)
bb_add_gtest(nav_selection SOURCES test_selection.cpp LIBS bb_nav)
bb_add_gtest(nav_aton_flags SOURCES test_aton_flags.cpp LIBS bb_nav)
bb_add_gtest(nav_safety_text SOURCES test_safety_messages.cpp LIBS bb_nav)
