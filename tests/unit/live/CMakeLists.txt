# SPDX-License-Identifier: MIT
bb_add_gtest(live_source SOURCES test_live_source.cpp LIBS bb_live)
