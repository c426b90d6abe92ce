# SPDX-License-Identifier: MIT
bb_add_gtest(route_read SOURCES test_route_read.cpp LIBS bb_route)
bb_add_gtest(route_geometry SOURCES test_route_geometry.cpp LIBS bb_route GeographicLib::GeographicLib)
bb_add_gtest(route_tracker SOURCES test_route_tracker.cpp LIBS bb_route)
bb_add_gtest(route_fuzz SOURCES test_route_fuzz.cpp LIBS bb_route)
bb_add_gtest(route_config SOURCES test_route_config.cpp LIBS bb_config)
bb_add_gtest(route_ecdis SOURCES test_ecdis_route.cpp LIBS bb_route)
