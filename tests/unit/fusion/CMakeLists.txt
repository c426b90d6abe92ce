# SPDX-License-Identifier: MIT
# The fusion filter: pure parts, then measured against simulated voyages.
bb_add_gtest(fusion_units SOURCES test_fusion_units.cpp LIBS bb_fusion bb_ingest bb_core)
bb_add_gtest(fusion_targets SOURCES test_fusion_targets.cpp LIBS bb_app bb_sim bb_fusion)
bb_add_gtest(fusion_faults SOURCES test_fusion_faults.cpp LIBS bb_app bb_sim bb_fusion)
bb_add_gtest(fusion_nees SOURCES test_fusion_nees.cpp LIBS bb_app bb_sim bb_fusion)
# Whole simulated voyages: a few seconds natively, minutes under the
# sanitizers or QEMU.
set_tests_properties(fusion_targets fusion_faults fusion_nees PROPERTIES TIMEOUT 1200)
