# SPDX-License-Identifier: MIT
# bb_chart: S-57 ENC cells (base + updates, or an exchange set's
# CATALOG.031) read with GDAL's OGR S57 driver into a plain model of aids,
# dangers and shoreline, and a spatial index for the projection
# (docs/CHART.md). GDAL is private: no GDAL type is in the headers.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GDAL REQUIRED IMPORTED_TARGET gdal)

add_library(bb_chart STATIC
  aid_csv.cpp
  catalog_031.cpp
  chart_index.cpp
  chart_loader.cpp
  chart_quality.cpp
  charted_aids.cpp
  feature_read.cpp
  gdal_capture.cpp
  light_attach.cpp
  light_text.cpp)
target_include_directories(bb_chart PUBLIC include)
# bb_config for ChartedAid (charted_aids.h), bb_core for the earth radii.
target_link_libraries(bb_chart PUBLIC bb_config PRIVATE bb_core PkgConfig::GDAL bb_build_flags)
set_target_properties(bb_chart PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
