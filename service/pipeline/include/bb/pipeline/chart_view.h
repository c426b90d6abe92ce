// SPDX-License-Identifier: MIT
// The chart near own ship for one frame (docs/CHART.md, "Per frame"): the
// dangers (WRECKS, OBSTRN, UWTROC) and the shoreline and structure lines
// (COALNE, SLCONS, PONTON, BRIDGE) that the chart index finds within the
// visual range and the camera's field of view, as the overlay's plain
// values. Lines are cut to the range circle: the overlay gets the few
// hundred metres of a coastline near own ship, never its 1000 vertices.
#pragma once

#include <bb/chart/chart_index.h>
#include <bb/core/camera_model.h>
#include <bb/overlay/overlay_input.h>
#include <bb/pose/pose_estimate.h>

#include <vector>

namespace bb::pipeline {

// Degrees added either side of the lens's half field of view: the roll of
// the picture's corners and the distortion at its edges.
constexpr double kChartSectorMargin_deg = 10.0;

/**
 * cameraSector() - the bearing sector the camera sees: centred on the
 * bearing of its optical axis (from the pose, so a camera mounted off the
 * bow is right), half as wide as the lens's wider half field plus
 * kChartSectorMargin_deg.
 * @pose: valid, at the frame's time
 * @cam:  the installation's intrinsics
 *
 * Return: the sector; the whole circle when the axis looks (nearly)
 * straight down or the intrinsics are absurd.
 */
chart::Sector cameraSector(const pose::PoseEstimate &pose, const CameraModel &cam);

/**
 * chartView() - the dangers and lines of @set within @range_m of @from
 * inside @sector, nearest dangers first, lines cut to the range circle
 * (and without their segments wholly outside a sector narrower than
 * 180 deg: the coast behind the camera is not sampled).
 * @set:         the charts @index was built from
 * @brute_force: ask ChartIndex::queryAll instead of the grid (the peer of
 *               bench/bench_chart.cpp; the same answer)
 * @hits:        scratch, reused from frame to frame
 * @dangers:     cleared, then filled
 * @lines:       cleared, then filled
 *
 * LNDARE and every other shape class are left out (docs/CHART.md).
 * Return: the number of index hits, or -EINVAL from the query (a position
 * or range that is not valid).
 */
int chartView(const chart::ChartSet &set, const chart::ChartIndex &index, const chart::LatLon &from, double range_m,
	      const chart::Sector &sector, bool brute_force, std::vector<chart::Hit> *hits,
	      std::vector<overlay::OverlayDanger> *dangers, std::vector<overlay::OverlayChartLine> *lines);

} // namespace bb::pipeline
