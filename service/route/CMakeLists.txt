# SPDX-License-Identifier: MIT
# Planned routes: RTZ (IEC 61174) and GPX readers over libxml2, the leg
# geometry over GeographicLib (Rhumb for loxodromes, Geodesic for great
# circles), and the tracker that finds the active leg (docs/ROUTE.md).
# Pure: readRouteFile() is the only function that opens a file, and
# nothing here reads a clock.
find_package(LibXml2 REQUIRED)
add_library(bb_route STATIC
  route_error.cpp route_xml.cpp number.cpp rtz_reader.cpp gpx_reader.cpp route_file.cpp
  leg_path.cpp route_geometry.cpp route_tracker.cpp ecdis_route.cpp)
target_include_directories(bb_route PUBLIC include)
# Its headers are C++17 (string_view): so are its users, wherever they are built.
target_compile_features(bb_route PUBLIC cxx_std_17)
target_link_libraries(bb_route PUBLIC bb_core PRIVATE LibXml2::LibXml2 GeographicLib::GeographicLib bb_build_flags)
