# SPDX-License-Identifier: MIT
# The fusion filter: pure parts, then measured against simulated voyages.
bb_add_gtest(fusion_units SOURCES test_fusion_units.cpp LIBS bb_fusion bb_ingest bb_core)
target_include_directories(fusion_units PRIVATE ${PROJECT_SOURCE_DIR}/service/fusion)
# The hand-written Jacobians against finite differences; reads the filter's
# internal headers (error_model.h, measurement_models.h).
bb_add_gtest(fusion_jacobians SOURCES test_jacobians.cpp LIBS bb_fusion bb_core)
target_include_directories(fusion_jacobians PRIVATE ${PROJECT_SOURCE_DIR}/service/fusion)
bb_add_gtest(fusion_targets SOURCES test_fusion_targets.cpp LIBS bb_eval bb_sim bb_fusion)
bb_add_gtest(fusion_faults SOURCES test_fusion_faults.cpp LIBS bb_eval bb_sim bb_fusion)
bb_add_gtest(fusion_nees SOURCES test_fusion_nees.cpp LIBS bb_eval bb_sim bb_fusion)
# Whole simulated voyages: a few seconds natively, minutes under the
# sanitizers or QEMU.
set_tests_properties(fusion_targets fusion_faults fusion_nees PROPERTIES TIMEOUT 1200 COST 800)
# Cells of the operating envelope that once broke the filter, and the
# cells file (config/scenarios/envelope/cells.yaml).
bb_add_gtest(fusion_envelope SOURCES test_fusion_envelope.cpp LIBS bb_eval bb_sim bb_fusion)
set_tests_properties(fusion_envelope PROPERTIES TIMEOUT 1200)
bb_add_gtest(fusion_camera SOURCES test_fusion_camera.cpp LIBS bb_eval bb_sim bb_fusion)
set_tests_properties(fusion_camera PROPERTIES TIMEOUT 900 COST 700)
