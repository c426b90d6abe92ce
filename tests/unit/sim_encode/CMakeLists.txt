# SPDX-License-Identifier: MIT
bb_add_gtest(sim_nmea_encode SOURCES test_nmea_encode.cpp LIBS bb_sim_encode)
bb_add_gtest(sim_ais_encode SOURCES test_ais_encode.cpp LIBS bb_sim_encode)
# Round trip through independent decoders: gpsd's gpsdecode (host tool,
# skipped when absent) and nmea_reference_decode.py (python3 stdlib only).
bb_add_gtest(sim_encode_decoders SOURCES test_decoders.cpp LIBS bb_sim_encode)
target_compile_definitions(sim_encode_decoders PRIVATE BB_PYTHON3="${BB_PYTHON3}")
# The SAR aircraft and radar target encoders read back by the box's decoders.
bb_add_gtest(sim_targets_encode SOURCES test_targets_encode.cpp LIBS bb_sim_encode bb_ais bb_nmea)
# The simulated ECDIS (WPL, RTE, RMB) read back by the box's decoders.
bb_add_gtest(sim_route_encode SOURCES test_route_encode.cpp LIBS bb_sim bb_nmea)
