// SPDX-License-Identifier: MIT
// The bridgebox pipeline: raw inputs in (serial/UDP bytes, IMU FIFO bursts,
// camera frames), the picture with its overlay out. One object holds the
// sensor decoding (service/ingest, the IMU timestamper), the filter
// (service/fusion), the navigational picture (service/nav) and the overlay
// (service/overlay); the renderer and the outputs plug in behind small
// interfaces. Live mode (`bridgebox run`) and replay (`bridgebox replay
// --out`) differ only in who calls these functions: input threads, or a
// recording read in order. It never reads a clock: times come with the
// inputs (a wall-clock measurement for the latency figures is the caller's).
//
// Not thread-safe: live mode serialises the calls (docs/PIPELINE.md).
#pragma once

#include <bb/capture/frame_source.h>
#include <bb/config/config_types.h>
#include <bb/fusion/fusion.h>
#include <bb/ingest/input_layer.h>
#include <bb/ingest/raw_input.h>
#include <bb/overlay/composer.h>
#include <bb/pipeline/vision_input.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace bb::nav {
class TargetTable;
class SafetyMessageList;
} // namespace bb::nav
namespace bb::chart {
struct ChartSet;
class ChartQuality;
} // namespace bb::chart
namespace bb::route {
struct Route;
class RouteTracker;
class EcdisRoute;
} // namespace bb::route

namespace bb::pipeline {

// Draws the camera frame and the overlay into an RGB image of the frame's
// size (service/render's OverlayRenderer behind it; tests may stub it).
class FrameRenderer
{
public:
	virtual ~FrameRenderer() = default;
	// frame: RGB24 pixels of width x height (stride width*3), or nullptr
	// for a blank background.
	virtual int render(const uint8_t *rgb, int width_px, int height_px, const overlay::DrawList &list,
			   std::vector<uint8_t> *out_rgb) = 0;
	virtual overlay::Vec2 measure(const std::string &utf8, float size_px, bool bold) = 0;
};

// Receives every rendered picture.
class PictureSink
{
public:
	virtual ~PictureSink() = default;
	virtual int picture(const uint8_t *rgb, int width_px, int height_px, uint64_t t_frame_ns) = 0;
};

struct PipelineStats {
	uint64_t frames_in = 0, frames_rendered = 0, frames_dropped = 0, frames_undecodable = 0;
	uint64_t imu_samples = 0, gnss_fixes = 0, headings = 0, water_speeds = 0, rates_of_turn = 0, attitudes = 0, ais_reports = 0;
	uint64_t frames_faded = 0, frames_without_pose = 0;
	double pose_age_ms_max = 0, pose_age_ms_sum = 0;      // frame time - filter state time (aligned frames)
	uint64_t pose_age_n = 0;
	double extrapolated_ms_max = 0;                        // beyond the newest IMU sample
	std::map<std::string, uint64_t> banners;               // banner text -> frames
};

class Pipeline
{
public:
	Pipeline(const Config &cfg, std::unique_ptr<FrameRenderer> renderer);
	~Pipeline();

	void addSink(PictureSink *sink) { sinks_.push_back(sink); }

	// The one entry of every raw input (ingest/raw_input.h): serial, UDP
	// and IMU data through the input layer into the filter and the target
	// table; a tick advances the filter's clock; a recorded frame message
	// or a blank frame is drawn. Returns 0 or the -errno of a frame that
	// could not be drawn (an undecodable frame is counted, not an error).
	int input(const ingest::RawInput &in);
	// End of input (a replay's end): the open GNSS epochs.
	void flush();
	// A live camera frame (any fourcc FrameDecoder handles): decode, pose
	// at its time, compose, render, hand to the sinks. Returns 0 or -errno.
	int frame(const capture::Frame &f);
	// Vision on the frames (vision_input.h): from the next frame on, every
	// config's vision.every_n_frames-th decoded frame goes through @stage
	// and then visionInput().
	void setVision(std::unique_ptr<VisionStage> stage);
	// What vision found in a frame (a VisionStage's, or an oracle's in the
	// evaluation): the horizon to the filter, the detections associated
	// with the charted aids the pose predicts in view (gated in pixels,
	// colour-compatible, ambiguous pairs left), each associated one to
	// the filter and, with vision.snap_symbols, its symbol drawn where it
	// was seen in the frame of v.t_ns. Returns 0 (nothing here fails).
	int visionInput(const VisionResult &v);
	const VisionStats &visionStats() const { return vision_st_; }
	// A frame without pixels (no camera): the overlay on a blank
	// background at time t, at the installation's image size.
	int blankFrame(uint64_t t_ns);
	// Every frame's pose, one line each (t, position, attitude, sigmas, all
	// digits): the pose stream that `run` and a replay of its recording
	// must agree on bit for bit. nullptr: off.
	void setPoseLog(std::ostream *log) { pose_log_ = log; }

	void setPalette(int palette);
	// The planned route to follow and draw (the one the configuration's
	// `route:` names, read by the caller: the pipeline knows no paths).
	// @r must have loaded (route::parseRoute() returned 0). From the next
	// frame on, the route tracker is updated with each frame's fused
	// position and COG and its status goes into FrameInput::route.
	// Without one, the route an ECDIS sends on an input (RTE/WPL) is
	// followed as soon as it is complete, and replaced when it changes
	// (docs/ROUTE.md, "The route from the ECDIS"); with one, the ECDIS's
	// is only counted.
	void setRoute(const route::Route &r);
	// What the ECDIS sent (its route, the leg it steers, counters).
	const route::EcdisRoute &ecdisRoute() const { return *ecdis_; }
	bool routeFromFile() const { return route_from_file_; }
	// The charts in use (the configuration's `charts:`, loaded by the
	// caller): their metadata and M_QUAL areas are copied; from the next
	// frame on, FrameInput::chart names the cell own ship is on and the
	// zone of confidence there (docs/OVERLAY.md, "Chart panel"). The
	// charts' aids come through the configuration's charted_aids. The
	// pipeline keeps a copy of @set and its index: each frame with a
	// valid pose gets the dangers and shore lines within
	// overlays.chart_range_m inside the camera's field (docs/CHART.md,
	// "Per frame").
	void setCharts(const chart::ChartSet &set);
	// The tracker (nullptr without a route): its status of the last frame.
	const route::RouteTracker *routeTracker() const { return route_.get(); }
	const PipelineStats &stats() const { return st_; }
	const fusion::Fusion &fusion() const { return *fusion_; }
	const ingest::InputLayer &inputs() const { return inputs_; }
	// The navigational target table (its counters for the summaries).
	const nav::TargetTable &targets() const { return *nav_; }
	// The AIS safety texts in force (types 12, 14) as of the last frame.
	const nav::SafetyMessageList &safetyTexts() const { return *safety_; }
	const overlay::Composer::Stats &lastOverlay() const { return last_overlay_; }
	// A one-line status ("ALIGNED | 1234 frames, 0 dropped | ...").
	std::string statusLine() const;

private:
	int renderAndEmit(const uint8_t *rgb, int w, int h, uint64_t t_ns);
	void runVision(const uint8_t *rgb, int w, int h, uint64_t t_ns);
	void visionInputAt(const VisionResult &v, const pose::PoseEstimate &p);
	overlay::FrameInput frameInput(uint64_t t_ns);
	void routeInput(overlay::FrameInput *in);
	void ecdisSentence(const bb_nmea_message &m, uint64_t t_ns);
	void followRoute(const route::Route &r);
	void chartInput(overlay::FrameInput *in);
	void chartViewInput(overlay::FrameInput *in);
	// The AIS safety texts in force at T_NS into IN (expiring the old).
	void safetyInput(uint64_t t_ns, overlay::FrameInput *in);

	Config cfg_;
	CameraModel cam_; // the installation's (its constructor scans the distortion: made once)
	std::unique_ptr<FrameRenderer> renderer_;
	std::unique_ptr<fusion::Fusion> fusion_;
	std::unique_ptr<nav::TargetTable> nav_;
	std::unique_ptr<nav::SafetyMessageList> safety_;
	std::unique_ptr<overlay::Composer> composer_;
	ingest::InputLayer inputs_;
	ingest::InputLayer::Sinks input_sinks_;
	std::ostream *pose_log_ = nullptr;
	std::vector<PictureSink *> sinks_;
	PipelineStats st_;
	overlay::Composer::Stats last_overlay_;
	overlay::DrawList list_;
	std::vector<uint8_t> out_rgb_, decoded_;
	void *decoder_ = nullptr; // capture::FrameDecoder
	bb_gnss_fix last_fix_{};
	bool have_fix_ = false;
	double last_heading_deg_ = NAN;
	// Own ship at the last frame: places a radar's range and bearing.
	double radar_own_lat_deg_ = NAN, radar_own_lon_deg_ = NAN, radar_own_heading_deg_ = NAN;
	uint64_t last_heading_t_ns_ = 0;
	double rot_deg_s_ = 0;
	std::unique_ptr<route::RouteTracker> route_;
	bool route_from_file_ = false;
	std::unique_ptr<route::EcdisRoute> ecdis_;
	// Each leg's centre and limit lines, computed once by setRoute().
	std::vector<std::vector<overlay::OverlayGeoPoint>> leg_track_, leg_port_, leg_starboard_;
	// The charts' quality areas, and the chart line of the last lookup:
	// looked up again only when own ship has moved kChartLookup_m.
	std::unique_ptr<chart::ChartQuality> chart_quality_;
	overlay::OverlayChart chart_;
	double chart_lat_deg_ = NAN, chart_lon_deg_ = NAN;
	// The charts' copy, its index and the camera (chart_view.h).
	struct ChartView;
	std::unique_ptr<ChartView> chart_view_;
	// Vision: the stage, its counters, and the symbols it snapped in the
	// frame of snap_t_ns_ (target id -> pixel).
	std::unique_ptr<VisionStage> vision_;
	VisionStats vision_st_;
	uint64_t vision_frame_n_ = 0;
	uint64_t snap_t_ns_ = 0;
	std::map<uint32_t, std::pair<double, double>> snaps_;
};

// The composer's settings from the configuration's `overlays` and ship.
overlay::OverlaySettings overlaySettingsFromConfig(const Config &c);
// The camera model of the installation.
CameraModel cameraModelFromConfig(const Config &c);

} // namespace bb::pipeline
