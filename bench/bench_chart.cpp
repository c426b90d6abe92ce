// SPDX-License-Identifier: MIT
// bench_chart CELL.000 [GRID_CELL_DEG]: the chart index's range-and-sector query on 10^5
// synthetic features against the brute-force scan of the same items (the
// peer, in the same run), the pipeline's per-frame chart path (query, the
// overlay's input, the composer drawing it) with the grid and with the
// scan on that set and on the real cell, and the load time of the cell.
// Prints "key value" lines for tools/bench.sh.
#include <bb/chart/chart_index.h>
#include <bb/chart/chart_loader.h>
#include <bb/core/frames.h>
#include <bb/core/geodesy.h>
#include <bb/overlay/composer.h>
#include <bb/pipeline/chart_view.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sys/stat.h>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using namespace bb::chart;

double secondsSince(Clock::time_point t0)
{
	return std::chrono::duration<double>(Clock::now() - t0).count();
}

double median(std::vector<double> v)
{
	std::sort(v.begin(), v.end());
	return v[v.size() / 2];
}

// 10^5 features over 1 x 1 deg about 47 N (110 x 76 km, a harbour
// approach's density and more): 70 % points (aids and wrecks, half each),
// 30 % lines of four segments about 400 m long (shoreline, piers).
ChartSet syntheticSet(int n, std::mt19937 &rng)
{
	std::uniform_real_distribution<double> lat(47.0, 48.0), lon(-123.0, -122.0), step(-0.003, 0.003);
	ChartSet set;
	set.cells.resize(1);
	Cell &c = set.cells[0];
	for (int i = 0; i < n; i++) {
		if (i % 10 < 7 && i % 2 == 1) {
			Danger d;
			d.id.object_class = "WRECKS";
			d.geometry.parts.push_back({{{lat(rng), lon(rng)}}, false});
			d.valsou_m = 1.0 + double(i % 30); // a third shallower than a 7 m safety depth
			c.dangers.push_back(std::move(d));
			continue;
		}
		if (i % 10 < 7) {
			Aid a;
			a.id.object_class = "BOYLAT";
			a.position = {lat(rng), lon(rng)};
			c.aids.push_back(std::move(a));
			continue;
		}
		Shape s;
		s.id.object_class = "COALNE";
		s.geometry.kind = GeometryKind::kLine;
		GeometryPart p;
		LatLon ll{lat(rng), lon(rng)};
		for (int k = 0; k < 5; k++) {
			p.points.push_back(ll);
			ll.lat_deg = std::clamp(ll.lat_deg + step(rng), 47.0, 48.0);
			ll.lon_deg = std::clamp(ll.lon_deg + step(rng), -123.0, -122.0);
		}
		s.geometry.parts.push_back(std::move(p));
		c.shapes.push_back(std::move(s));
	}
	return set;
}


// The per-frame path of the pipeline (docs/CHART.md, "Per frame"): a
// camera 30 m up at a random place and heading, the chart query within
// 3 km and the lens's field (bb::pipeline::chartView), and the composer
// drawing what it found (every other symbol off: only the chart's cost).
// Median microseconds per frame over FRAMES frames, with the brute-force
// query as the peer.
struct FrameCost {
	double view_us = 0, compose_us = 0, dangers = 0, lines = 0, lines_points = 0;
};

bb::pose::PoseEstimate cameraPose(const LatLon &at, double heading_deg)
{
	using namespace bb;
	pose::PoseEstimate p;
	p.valid = true;
	p.has_tilt = true;
	p.mode = pose::FusionMode::kAligned;
	p.heading_deg = heading_deg;
	const double h = deg2rad(heading_deg);
	const Eigen::Matrix3d R_n_s =
		(Eigen::Matrix3d() << std::cos(h), -std::sin(h), 0, std::sin(h), std::cos(h), 0, 0, 0, 1).finished();
	const Eigen::Matrix3d R_s_c = (Eigen::Matrix3d() << 0, 0, 1, -1, 0, 0, 0, -1, 0).finished();
	p.R_e_s = rotationEcefFromNed(at.lat_deg, at.lon_deg) * R_n_s * rotationShipFromBody().transpose();
	p.R_e_c = p.R_e_s * R_s_c;
	p.p_e_ec_m = geodeticToEcef({at.lat_deg, at.lon_deg, 30.0});
	p.p_e_es_m = p.p_e_ec_m;
	p.sigma_att_ned_deg = Eigen::Vector3d::Constant(0.05);
	return p;
}

FrameCost frameCost(const ChartSet &set, const ChartIndex &idx, const std::vector<std::pair<LatLon, double>> &frames,
		    bool brute_force)
{
	using namespace bb;
	const CameraModel cam(1920, 1080, 1000, 1000, 960, 540, {0, 0, 0, 0, 0});
	overlay::OverlaySettings s;
	s.grid = s.range_rings = s.trajectory = s.horizon = s.heading_tape = s.state_panel = s.zoom = false;
	overlay::Composer comp(cam, s, [](const std::string &t, float px, bool) {
		return overlay::Vec2{0.55f * px * (float)t.size(), 1.25f * px};
	});
	std::vector<Hit> hits;
	overlay::FrameInput in;
	overlay::DrawList dl;
	std::vector<double> view_us, compose_us;
	FrameCost c;
	for (const auto &[at, heading] : frames) {
		in.pose = cameraPose(at, heading);
		const Clock::time_point t0 = Clock::now();
		pipeline::chartView(set, idx, at, 3000.0, pipeline::cameraSector(in.pose, cam), brute_force, &hits,
				    &in.dangers, &in.chart_lines);
		const Clock::time_point t1 = Clock::now();
		comp.compose(in, &dl);
		compose_us.push_back(secondsSince(t1) * 1e6);
		view_us.push_back(std::chrono::duration<double>(t1 - t0).count() * 1e6);
		c.dangers += double(in.dangers.size());
		c.lines += double(in.chart_lines.size());
		for (const auto &l : in.chart_lines)
			c.lines_points += double(l.points.size());
	}
	c.view_us = median(view_us);
	c.compose_us = median(compose_us);
	c.dangers /= double(frames.size());
	c.lines /= double(frames.size());
	c.lines_points /= double(frames.size());
	return c;
}

} // namespace

int main(int argc, char **argv)
{
	if (argc != 2 && argc != 3) {
		std::fprintf(stderr, "usage: bench_chart CELL.000 [GRID_CELL_DEG]\n");
		return 2;
	}
	const double cell_deg = argc == 3 ? std::atof(argv[2]) : ChartIndex::kDefaultCellDeg;
	constexpr int kFeatures = 100000, kQueries = 2000;
	constexpr double kRange_m = 10000.0;          // 5.4 nmi, a lookout's horizon
	const Sector kSector{0.0, 30.0};               // a 60 deg camera, direction per query
	std::mt19937 rng(42);
	const ChartSet set = syntheticSet(kFeatures, rng);
	ChartIndex idx;
	const Clock::time_point tb = Clock::now();
	if (idx.build(set, cell_deg) < 0)
		return 1;
	const double build_s = secondsSince(tb);

	std::uniform_real_distribution<double> lat(47.05, 47.95), lon(-122.95, -122.05), dir(0, 360);
	struct Q {
		LatLon from;
		Sector s;
	};
	std::vector<Q> queries;
	for (int i = 0; i < kQueries; i++)
		queries.push_back({{lat(rng), lon(rng)}, {dir(rng), kSector.half_width_deg}});

	std::vector<Hit> hits;
	uint64_t found = 0, found_all = 0;
	// Median of 5 passes over the queries, for each method.
	std::vector<double> grid_us, all_us;
	for (int pass = 0; pass < 5; pass++) {
		Clock::time_point t0 = Clock::now();
		found = 0;
		for (const Q &q : queries)
			found += uint64_t(std::max(idx.query(q.from, kRange_m, q.s, hits), 0));
		grid_us.push_back(secondsSince(t0) * 1e6 / kQueries);
		t0 = Clock::now();
		found_all = 0;
		for (int i = 0; i < kQueries / 10; i++) // the scan is slow: a tenth of the queries
			found_all += uint64_t(std::max(idx.queryAll(queries[i].from, kRange_m, queries[i].s, hits), 0));
		all_us.push_back(secondsSince(t0) * 1e6 / (kQueries / 10));
	}
	// The same answers (the first tenth, counted by both).
	uint64_t check = 0;
	for (int i = 0; i < kQueries / 10; i++)
		check += uint64_t(std::max(idx.query(queries[i].from, kRange_m, queries[i].s, hits), 0));
	if (check != found_all) {
		std::fprintf(stderr, "bench_chart: the grid found %llu, the scan %llu\n", (unsigned long long)check,
			     (unsigned long long)found_all);
		return 1;
	}

	// The per-frame path on 500 frames at random places and headings.
	std::vector<std::pair<LatLon, double>> frames;
	for (int i = 0; i < 500; i++)
		frames.push_back({{lat(rng), lon(rng)}, dir(rng)});
	const FrameCost fc = frameCost(set, idx, frames, false);
	const FrameCost fb = frameCost(set, idx, frames, true);

	// The real cell: median of 5 loads (base + updates).
	std::vector<double> load_ms;
	Cell cell;
	for (int i = 0; i < 5; i++) {
		std::vector<ChartError> errors;
		const Clock::time_point t0 = Clock::now();
		if (loadCell(argv[1], {}, cell, errors) < 0) {
			std::fprintf(stderr, "bench_chart: %s\n", errors.empty() ? "load failed" : errors[0].format().c_str());
			return 1;
		}
		load_ms.push_back(secondsSince(t0) * 1e3);
	}
	uint64_t bytes = 0;
	for (int n = 0; n <= 999; n++) {
		char ext[8];
		std::snprintf(ext, sizeof ext, "%03d", n);
		struct stat st {};
		const std::string p = std::string(argv[1]).substr(0, std::string(argv[1]).size() - 3) + ext;
		if (stat(p.c_str(), &st) == 0)
			bytes += uint64_t(st.st_size);
	}
	uint64_t features = 0;
	for (const auto &[layer, n] : cell.feature_counts)
		features += n;

	// The per-frame path on the real cell: frames at its aids (in the
	// water near the shore: the densest view of dangers and shoreline).
	ChartSet real;
	real.cells.push_back(cell);
	ChartIndex real_idx;
	if (real_idx.build(real) < 0)
		return 1;
	std::vector<std::pair<LatLon, double>> real_frames;
	for (size_t i = 0; i < real.cells[0].aids.size() && real_frames.size() < 500; i++)
		real_frames.push_back({real.cells[0].aids[i].position, dir(rng)});
	if (real_frames.empty())
		real_frames.push_back({{47.28, -122.44}, 0.0});
	const FrameCost rc = frameCost(real, real_idx, real_frames, false);
	const FrameCost rb = frameCost(real, real_idx, real_frames, true);

	std::printf("features %d\n", kFeatures);
	std::printf("items %zu\n", idx.itemCount());
	std::printf("grid_cells %zu\n", idx.gridCells());
	std::printf("build_ms %.1f\n", build_s * 1e3);
	std::printf("hits_per_query %.1f\n", double(found) / kQueries);
	std::printf("query_us %.1f\n", median(grid_us));
	std::printf("scan_us %.1f\n", median(all_us));
	std::printf("frame_view_us %.1f\n", fc.view_us);
	std::printf("frame_compose_us %.1f\n", fc.compose_us);
	std::printf("frame_us %.1f\n", fc.view_us + fc.compose_us);
	std::printf("frame_scan_view_us %.1f\n", fb.view_us);
	std::printf("frame_scan_us %.1f\n", fb.view_us + fb.compose_us);
	std::printf("frame_ratio %.1f\n", (fb.view_us + fb.compose_us) / (fc.view_us + fc.compose_us));
	std::printf("frame_dangers %.1f\n", fc.dangers);
	std::printf("frame_lines %.1f\n", fc.lines);
	std::printf("frame_line_points %.1f\n", fc.lines_points);
	std::printf("cell_frame_view_us %.1f\n", rc.view_us);
	std::printf("cell_frame_us %.1f\n", rc.view_us + rc.compose_us);
	std::printf("cell_frame_scan_us %.1f\n", rb.view_us + rb.compose_us);
	std::printf("cell_frame_dangers %.1f\n", rc.dangers);
	std::printf("cell_frame_line_points %.1f\n", rc.lines_points);
	std::printf("load_ms %.1f\n", median(load_ms));
	std::printf("cell_bytes %llu\n", (unsigned long long)bytes);
	std::printf("cell_features %llu\n", (unsigned long long)features);
	return 0;
}
