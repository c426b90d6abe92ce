# SPDX-License-Identifier: MIT
bb_add_gtest(overlay_composer SOURCES test_composer.cpp LIBS bb_overlay bb_core)
bb_add_gtest(overlay_route SOURCES test_route_overlay.cpp LIBS bb_overlay bb_core)
bb_add_gtest(overlay_registration SOURCES test_registration.cpp LIBS bb_overlay bb_sim bb_log bb_config)
set_tests_properties(overlay_registration PROPERTIES TIMEOUT 1200)
bb_add_gtest(overlay_lights SOURCES test_light_overlay.cpp LIBS bb_overlay bb_core)
bb_add_gtest(overlay_aton SOURCES test_aton_overlay.cpp LIBS bb_overlay bb_core)
bb_add_gtest(overlay_safety_banner SOURCES test_safety_banner.cpp LIBS bb_overlay bb_core)
