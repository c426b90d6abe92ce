// SPDX-License-Identifier: MIT
#include <bb/sim/simulator.h>

#include <bb/config/config.h>
#include <bb/core/frames.h>
#include <bb/err.h>
#include <bb/log/channels.h>
#include <bb/log/mcap_writer.h>
#include <bb/sim/frame_renderer.h>
#include <bb/sim/image_codec.h>
#include <bb/sim/imu_sim.h>
#include <bb/sim/own_ship.h>
#include <bb/sim/talkers.h>
#include <bb/sim/uart_line.h>
#include <bb/sim/world_scene.h>
#include <bb/time.h>

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <queue>

namespace bb::sim {

namespace {

using Clock = std::chrono::steady_clock; // wall time for the statistics only

enum class Ev { kImuSample, kFifoRead, kGnss, kHeading, kAisTarget, kAisStatic, kAisAid, kAisSafety, kFrame, kTruthTick, kSpeedLog, kMru, kRadar, kEcdisRoute, kEcdisRmb };

struct Event {
	uint64_t t_ns;
	Ev kind;
	uint64_t index; // sample or epoch number, or station index
	uint64_t seq;   // insertion order: ties break deterministically
	bool operator>(const Event &o) const { return t_ns != o.t_ns ? t_ns > o.t_ns : seq > o.seq; }
};

struct Pending {
	uint64_t t_write_ns;
	uint64_t seq;
	uint16_t channel;
	uint64_t log_time_ns;
	std::string data;
	bool operator>(const Pending &o) const { return t_write_ns != o.t_write_ns ? t_write_ns > o.t_write_ns : seq > o.seq; }
};

void quat(const Eigen::Matrix3d &R, double q[4])
{
	const Eigen::Quaterniond e(R);
	q[0] = e.w();
	q[1] = e.x();
	q[2] = e.y();
	q[3] = e.z();
}

AidType chartedType(IalaCategory c)
{
	switch (c) {
	case IalaCategory::kPort: return AidType::kLateralPort;
	case IalaCategory::kStarboard: return AidType::kLateralStarboard;
	case IalaCategory::kNorth: return AidType::kCardinalN;
	case IalaCategory::kEast: return AidType::kCardinalE;
	case IalaCategory::kSouth: return AidType::kCardinalS;
	case IalaCategory::kWest: return AidType::kCardinalW;
	case IalaCategory::kIsolatedDanger: return AidType::kIsolatedDanger;
	case IalaCategory::kSafeWater: return AidType::kSafeWater;
	case IalaCategory::kSpecial: break;
	}
	return AidType::kSpecial;
}

// The bridgebox.yaml of the simulated installation, recorded so that replay
// and fusion know the ports, lever arms and camera without a separate file.
std::string installationYaml(const Scenario &s, const WorldScene &scene)
{
	Config c;
	auto port = [&](const std::string &name, int baud, InputRole role, int latency_ms) {
		for (SerialPortConfig &p : c.sensors.serial)
			if (p.name == name) {
				p.role = InputRole::kMixed;
				return;
			}
		SerialPortConfig p;
		p.name = name;
		p.device = "/dev/bb-" + name;
		p.baud_bd = baud;
		p.role = role;
		p.latency_ms = latency_ms;
		c.sensors.serial.push_back(p);
	};
	if (s.gnss.enabled)
		port(s.gnss.port, s.gnss.baud_bd, InputRole::kGnss, (int)std::lround(s.gnss.latency_ms));
	if (s.heading.enabled)
		port(s.heading.port, s.heading.baud_bd, InputRole::kHeading, (int)std::lround(s.heading.latency_ms));
	if (s.speed_log.enabled)
		port(s.speed_log.port, s.speed_log.baud_bd, InputRole::kLog, (int)std::lround(s.speed_log.latency_ms));
	if (s.mru.enabled) {
		port(s.mru.port, s.mru.baud_bd, InputRole::kMru, (int)std::lround(s.mru.latency_ms));
		for (SerialPortConfig &p : c.sensors.serial)
			if (p.name == s.mru.port)
				p.attitude_sigma_deg = s.mru.filter_sigma_deg > 0
							       ? s.mru.filter_sigma_deg
							       : std::max(0.005, std::hypot(s.mru.sigma_deg, s.mru.bias_sigma_deg));
		// Its heading (PASHR) at its own sigma; the slow error's time is known here.
		for (SerialPortConfig &p : c.sensors.serial)
			if (p.name == s.mru.port && s.mru.heading)
				p.heading_sigma_deg = std::max(0.01, s.mru.heading_sigma_deg);
		c.fusion.attitude.correlation_s = s.mru.bias_tau_s;
	}
	if (s.ais.enabled)
		port(s.ais.port, s.ais.baud_bd, InputRole::kAis, 0);
	if (s.radar.enabled)
		port(s.radar.port, s.radar.baud_bd, InputRole::kRadar, (int)std::lround(s.radar.latency_ms));
	if (s.ecdis.enabled)
		port(s.ecdis.port, s.ecdis.baud_bd, InputRole::kEcdis, (int)std::lround(s.ecdis.latency_ms));
	c.sensors.imu.enabled = s.imu.enabled;
	c.sensors.imu.odr_hz = s.imu.odr_hz;
	c.sensors.imu.accel_range_g = s.imu.accel_range_g;
	c.sensors.imu.gyro_range_dps = s.imu.gyro_range_dps;
	// The filter is told the simulated sensors' true noise (a matched filter,
	// as the dissertation's set-1/set-2 runs): what it then reports as its
	// uncertainty can be checked against the truth (NEES).
	const ImuNoiseParams n = imuNoiseParams(s.imu.noise);
	auto atLeast = [](double v, double lo) { return std::max(v, lo); };
	c.fusion.imu.accel_white_m_s2_rthz = atLeast(n.accel_white_m_s2_rthz, 1e-7);
	c.fusion.imu.gyro_white_rad_s_rthz = atLeast(n.gyro_white_rad_s_rthz, 1e-8);
	c.fusion.imu.accel_bias_rw_m_s2_rts = n.accel_bias_rw_m_s2_rts;
	c.fusion.imu.gyro_bias_rw_rad_s_rts = n.gyro_bias_rw_rad_s_rts;
	// The turn-on bias is +-the parameter on each axis: 1.5 times it as sigma.
	c.fusion.imu.accel_bias_sigma_m_s2 = atLeast(1.5 * n.accel_bias_m_s2, 1e-5);
	c.fusion.imu.gyro_bias_sigma_rad_s = atLeast(1.5 * n.gyro_bias_rad_s, 1e-6);
	c.fusion.gnss.velocity_sigma_m_s = atLeast(s.gnss.velocity_sigma_m_s, 0.02);
	c.fusion.gnss.error_sigma_m = s.gnss.horizontal_sigma_m;
	c.fusion.gnss.error_vertical_sigma_m = s.gnss.vertical_sigma_m;
	c.fusion.gnss.error_correlation_s = s.gnss.correlation_time_s;
	c.fusion.heading.sigma_deg = atLeast(s.heading.sigma_deg, 0.01);
	c.fusion.heading.magnetic_variation_deg = s.heading.variation_deg;
	if (s.heading.rot)
		c.fusion.heading.rot_sigma_deg_s = atLeast(s.heading.rot_sigma_deg_s, 0.005);
	if (s.heading.deviation_deg != 0) {
		DeviationEntry d;
		d.heading_deg = 0;
		d.deviation_deg = s.heading.deviation_deg;
		c.fusion.heading.deviation_table.push_back(d);
	}
	c.installation.imu.R_s_imu = s.imu.R_s_imu;
	c.installation.imu.p_s_si_m = s.imu.p_s_si_m;
	c.installation.gnss_antenna.p_s_sa_m = s.gnss.p_s_sa_m;
	if (s.speed_log.enabled) {
		c.installation.speed_log.p_s_sl_m = s.speed_log.p_s_sl_m;
		// sigma and scale error together, as an installer's calibration
		// run would give them at the voyage's speeds (10 kn: 1 % is 0.1 kn).
		const double sig_kn = std::hypot(s.speed_log.sigma_kn, 10.0 * s.speed_log.scale_error);
		c.fusion.water.speed_sigma_m_s = std::max(0.01, sig_kn * 1852.0 / 3600.0);
		c.fusion.water.lateral_sigma_m_s = s.speed_log.filter_lateral_sigma_m_s;
	}
	c.installation.ship.length_m = s.own_ship.length_m;
	c.installation.ship.beam_m = s.own_ship.beam_m;
	c.installation.ship.draft_m = s.own_ship.draft_m;
	if (!s.cameras.empty()) {
		const CameraSpec &cam = s.cameras[0];
		c.sensors.camera.backend = CameraBackend::kReplay;
		c.sensors.camera.width_px = cam.image_size_px[0];
		c.sensors.camera.height_px = cam.image_size_px[1];
		c.sensors.camera.fps_hz = cam.fps_hz;
		c.installation.camera.image_size_px = cam.image_size_px;
		c.installation.camera.intrinsics_px = cam.intrinsics_px;
		c.installation.camera.distortion = cam.distortion;
		c.installation.camera.p_s_sc_m = cam.p_s_sc_m;
		c.installation.camera.R_s_c = cam.R_s_c;
		const auto &e = cam.config_error_deg;
		if (e[0] != 0 || e[1] != 0 || e[2] != 0) {
			Eigen::Matrix3d R;
			for (int i = 0; i < 9; i++)
				R(i / 3, i % 3) = cam.R_s_c[i];
			R = rotZ(deg2rad(e[2])) * rotY(deg2rad(e[1])) * rotX(deg2rad(e[0])) * R;
			for (int i = 0; i < 9; i++)
				c.installation.camera.R_s_c[i] = R(i / 3, i % 3);
		}
	}
	for (size_t i = 0; i < s.aids.size(); i++) {
		const AidSpec &a = s.aids[i];
		if (a.virtual_aid)
			continue;
		// Charted exactly where the simulator put it.
		const Geodetic g = scene.world().geodeticFromWorld(scene.aids()[i].p_w_m);
		ChartedAid ca;
		ca.name = a.name;
		ca.lat_deg = g.lat_deg;
		ca.lon_deg = g.lon_deg;
		ca.type = chartedType(a.category);
		ca.region = a.region == Region::kA ? IalaRegion::kA : IalaRegion::kB;
		ca.height_m = a.height_m;
		ca.light = a.light_character; // checked by the scenario loader with the same parser
		c.charted_aids.push_back(ca);
	}
	// The scenario's chart is the installation's: the box loads the same
	// cell (replay resolves it against the recorded path, the scenario's).
	if (!s.chart.path.empty()) {
		ChartSource src;
		src.path = s.chart.path;
		c.charts.push_back(src);
	}
	return configToYaml(c);
}

class Run
{
public:
	Run(const Scenario &s, const SimOptions &o, SimStats *st, std::ostream &log)
		: s_(s), o_(o), st_(*st), log_(log), world_(Geodetic{s.origin[0], s.origin[1], s.origin[2]})
	{
	}

	int run()
	{
		int ret = setup();
		if (ret < 0)
			return ret;
		const double duration = o_.duration_s >= 0 ? o_.duration_s : s_.duration_s;
		end_ns_ = o_.t0_mono_ns + (uint64_t)std::llround(duration * 1e9);
		schedule();
		while (!events_.empty()) {
			const Event e = events_.top();
			events_.pop();
			if (e.t_ns > end_ns_)
				break;
			flushSerial(e.t_ns);
			writeDue(e.t_ns);
			ret = handle(e);
			if (ret < 0)
				return ret;
		}
		flushSerial(end_ns_);
		if (!fifo_.empty()) {
			// The driver's last read as it stops: no sample is left behind.
			emit(end_ns_, imu_ch_, end_ns_, std::string(fifo_.begin(), fifo_.end()));
			fifo_.clear();
			st_.imu_reads++;
		}
		writeDue(UINT64_MAX);
		st_.imu_clipped = imu_ ? imu_->clipped() : 0;
		ret = writer_.close();
		if (ret < 0)
			log_ << "sim: closing " << o_.out_path << ": " << bb_strerror(ret) << "\n";
		return ret;
	}

private:
	double simTime(uint64_t t_ns) const { return (double)(t_ns - o_.t0_mono_ns) / 1e9; }
	uint64_t monoTime(double t_s) const { return o_.t0_mono_ns + (uint64_t)std::llround(t_s * 1e9); }
	static uint64_t latency(double ms) { return (uint64_t)std::llround(ms * 1e6); }

	void push(uint64_t t_ns, Ev kind, uint64_t index = 0) { events_.push({t_ns, kind, index, seq_++}); }
	void emit(uint64_t t_write_ns, uint16_t channel, uint64_t log_time_ns, std::string data)
	{
		pending_.push({t_write_ns, seq_++, channel, log_time_ns, std::move(data)});
	}

	int setup()
	{
		std::string why;
		if (own_.init(s_, world_, &why) < 0 || scene_.init(s_, world_, &why) < 0) {
			log_ << "sim: " << why << "\n";
			return -EINVAL;
		}
		int64_t start_utc = 0;
		parseUtc(s_.start_utc, &start_utc); // checked by the loader
		mcap::WriterOptions wo;
		wo.library = "bridgebox sim";
		wo.chunk_duration_ns = 1000000000ULL;
		int ret = writer_.open(o_.out_path, wo);
		if (ret < 0) {
			log_ << "sim: cannot create " << o_.out_path << ": " << bb_strerror(ret) << "\n";
			return ret;
		}
		writer_.addMetadata(rec::kSessionMetadata, {{"bridgebox_version", "bridgebox sim"},
							    {"clock_mono_ns", std::to_string(o_.t0_mono_ns)},
							    {"clock_utc_ns", std::to_string(start_utc)},
							    {"clock_uncertainty_ns", "0"}});
		// A chart in the installation is relative to the scenario's folder.
		const std::string config_path = s_.chart.path.empty() ? "(simulated installation)" : o_.scenario_path;
		writer_.addMetadata(rec::kConfigMetadata, {{"path", config_path}, {"yaml", installationYaml(s_, scene_)}});
		writer_.addMetadata(rec::kScenarioMetadata, {{"path", o_.scenario_path}, {"yaml", o_.scenario_text}});

		// Serial ports: talkers that name the same port share its line.
		auto port = [&](const std::string &name, int baud, const char *role) -> UartLine * {
			auto it = lines_.find(name);
			if (it != lines_.end())
				return it->second.line.get();
			Line l;
			l.line = std::make_unique<UartLine>(baud);
			l.channel = (uint16_t)writer_.addChannel(rec::serialTopic(name), rec::kSerialEncoding, 0,
								 {{"input", name},
								  {"device", "/dev/bb-" + name},
								  {"baud_bd", std::to_string(baud)},
								  {"data_bits", "8"}, {"parity", "none"}, {"stop_bits", "1"},
								  {"role", role}, {"simulated", "true"}});
			UartLine *p = l.line.get();
			lines_.emplace(name, std::move(l));
			return p;
		};
		if (s_.gnss.enabled) {
			gnss_line_ = port(s_.gnss.port, s_.gnss.baud_bd, "gnss");
			gnss_ = std::make_unique<GnssTalker>(s_.gnss, s_.seed, start_utc);
		}
		if (s_.heading.enabled) {
			heading_line_ = port(s_.heading.port, s_.heading.baud_bd, "heading");
			heading_ = std::make_unique<HeadingTalker>(s_.heading, s_.seed);
		}
		if (s_.speed_log.enabled) {
			log_line_ = port(s_.speed_log.port, s_.speed_log.baud_bd, "log");
			speed_log_ = std::make_unique<SpeedLogTalker>(s_.speed_log, s_.seed);
		}
		if (s_.mru.enabled) {
			mru_line_ = port(s_.mru.port, s_.mru.baud_bd, "mru");
			mru_ = std::make_unique<MruTalker>(s_.mru, s_.seed, start_utc);
		}
		if (s_.ais.enabled) {
			ais_line_ = port(s_.ais.port, s_.ais.baud_bd, "ais");
			ais_ = std::make_unique<AisTalker>(s_, s_.seed, start_utc);
		}
		if (s_.radar.enabled) {
			radar_line_ = port(s_.radar.port, s_.radar.baud_bd, "radar");
			radar_ = std::make_unique<RadarTalker>(s_.radar, s_.seed, start_utc);
			for (const RadarTrack &tr : s_.radar.tracks)
				for (size_t i = 0; i < s_.targets.size(); i++)
					if (s_.targets[i].name == tr.target)
						radar_targets_.push_back(i);
		}
		if (s_.ecdis.enabled) {
			ecdis_line_ = port(s_.ecdis.port, s_.ecdis.baud_bd, "ecdis");
			std::vector<Geodetic> wps;
			for (const Waypoint &w : s_.own_ship.route)
				wps.push_back(w.at.geodetic ? Geodetic{w.at.lat_deg, w.at.lon_deg, 0}
							    : world_.geodeticFromWorld(Eigen::Vector3d(w.at.east_m, w.at.north_m, 0)));
			for (Geodetic &g : wps)
				g.h_m = 0;
			ecdis_ = std::make_unique<EcdisTalker>(s_.ecdis, wps);
		}
		if (s_.imu.enabled) {
			imu_ = std::make_unique<ImuSim>(s_.imu, s_.seed);
			imu_ch_ = (uint16_t)writer_.addChannel(rec::imuTopic("imu0"), rec::kImuFifoEncoding, 0,
							      {{"input", "imu"},
							       {"chip", "icm42688p"},
							       {"odr_hz", std::to_string(s_.imu.odr_hz)},
							       {"accel_range_g", std::to_string(s_.imu.accel_range_g)},
							       {"gyro_range_dps", std::to_string(s_.imu.gyro_range_dps)},
							       {"packet", "3"}, {"simulated", "true"},
							       {"simulated_chip_clock_ppm", std::to_string(s_.imu.chip_clock_ppm)}});
		}
		auto schema = [&](const char *name) {
			return (uint16_t)writer_.addSchema(std::string("bb.sim.") + name, rec::kTruthSchemaEncoding,
							  truthSchemaText(name));
		};
		const uint16_t sh_ship = schema("TruthShip"), sh_cam = schema("TruthCamera"),
			       sh_obj = schema("TruthObject"), sh_gnss = schema("TruthGnss"),
			       sh_hdg = schema("TruthHeading");
		truth_ship_ = (uint16_t)writer_.addChannel("/truth/ship", rec::kTruthEncoding, sh_ship, {});
		truth_gnss_ = (uint16_t)writer_.addChannel("/truth/gnss", rec::kTruthEncoding, sh_gnss, {});
		truth_heading_ = (uint16_t)writer_.addChannel("/truth/heading", rec::kTruthEncoding, sh_hdg, {});
		for (const CameraSpec &c : s_.cameras) {
			Cam cam;
			cam.spec = c;
			cam.frames = (uint16_t)writer_.addChannel(rec::cameraTopic(c.name), rec::kFrameEncoding, 0,
								   {{"input", c.name},
								    {"width", std::to_string(c.image_size_px[0])},
								    {"height", std::to_string(c.image_size_px[1])},
								    {"fps_hz", std::to_string(c.fps_hz)},
								    {"format", "MJPG"}, {"simulated", "true"}});
			cam.truth = (uint16_t)writer_.addChannel("/truth/camera/" + c.name, rec::kTruthEncoding, sh_cam, {});
			cam.objects = (uint16_t)writer_.addChannel("/truth/objects/" + c.name, rec::kTruthEncoding, sh_obj,
								    {{"layout", "TruthObjectsHeader then count x TruthObject"}});
			if (o_.render) {
				cam.renderer = std::make_unique<FrameRenderer>();
				// 2x multisampling: smooth object edges at 54 ms a 1280x720
				// frame on llvmpipe (4x costs 8 ms more), so the sample
				// voyage still simulates faster than real time on 2 cores.
				RenderOptions ro;
				ro.msaa_samples = 2;
				ret = cam.renderer->init(scene_.cameraModel(c), ro);
				if (ret < 0) {
					log_ << "sim: camera " << c.name << ": cannot render frames: " << bb_strerror(ret)
					     << (ret == -ENODEV ? " (no EGL display; run with --no-frames)" : "") << "\n";
					return ret;
				}
			}
			cams_.push_back(std::move(cam));
		}
		return 0;
	}

	void schedule()
	{
		const double dur = simTime(end_ns_);
		if (imu_) {
			push(imu_->sampleTime_ns(o_.t0_mono_ns, 0), Ev::kImuSample, 0);
			push(fifoReadTime(1), Ev::kFifoRead, 1);
		} else {
			push(o_.t0_mono_ns, Ev::kTruthTick, 0);
		}
		if (gnss_)
			push(monoTime(0), Ev::kGnss, 0);
		if (heading_)
			push(monoTime(0), Ev::kHeading, 0);
		if (speed_log_)
			push(monoTime(0), Ev::kSpeedLog, 0);
		if (mru_)
			push(monoTime(0), Ev::kMru, 0);
		if (ais_) {
			// Stations start at staggered times within their first interval, as
			// a radio channel would have them; statics within the first 10 s.
			Rng r(s_.seed, 0x5354414e /* "STAN" */);
			for (size_t i = 0; i < s_.targets.size(); i++) {
				// Two draws per target whatever it sends, so that one
				// target's kind does not move the others' times.
				const double t_pos = r.uniform() * 3.0, t_static = 2.0 + r.uniform() * 8.0;
				if (!s_.targets[i].ais)
					continue;
				push(monoTime(t_pos), Ev::kAisTarget, i);
				// A SAR aircraft sends no static data (type 9 only).
				if (s_.targets[i].kind == TargetKind::kShip)
					push(monoTime(t_static), Ev::kAisStatic, i);
				// Safety texts: once each, at their time (index: target, text).
				for (size_t k = 0; k < s_.targets[i].safety_texts.size(); k++)
					if (s_.targets[i].safety_texts[k].t_s <= dur)
						push(monoTime(s_.targets[i].safety_texts[k].t_s), Ev::kAisSafety, (uint64_t)i << 32 | k);
			}
			for (size_t i = 0; i < s_.aids.size(); i++)
				if (s_.aids[i].mmsi != 0)
					push(monoTime(r.uniform() * std::min(10.0, dur)), Ev::kAisAid, i);
		}
		if (radar_ && !radar_targets_.empty())
			push(monoTime(radar_->turnTime_s(1)), Ev::kRadar, 1);
		if (ecdis_) {
			push(monoTime(0), Ev::kEcdisRoute, 0);
			push(monoTime(s_.ecdis.rmb_interval_s), Ev::kEcdisRmb, 1);
		}
		for (size_t c = 0; c < cams_.size(); c++)
			push(frameMid(c, 0), Ev::kFrame, c << 32);
	}

	uint64_t frameStart(size_t cam, uint64_t k) const { return monoTime((double)k / cams_[cam].spec.fps_hz); }
	uint64_t frameMid(size_t cam, uint64_t k) const
	{
		return frameStart(cam, k) + (uint64_t)std::llround(cams_[cam].spec.exposure_ms * 0.5e6);
	}

	void flushSerial(uint64_t t_ns)
	{
		for (auto &[name, l] : lines_) {
			std::vector<UartRead> reads;
			l.line->collect(t_ns, &reads);
			for (UartRead &r : reads) {
				st_.serial_reads++;
				emit(r.t_read_ns, l.channel, r.t_rx_ns, std::move(r.bytes));
			}
		}
	}

	void writeDue(uint64_t t_ns)
	{
		while (!pending_.empty() && pending_.top().t_write_ns <= t_ns) {
			const Pending &p = pending_.top();
			writer_.write(p.channel, p.log_time_ns, p.t_write_ns, p.data.data(), p.data.size());
			st_.messages++;
			pending_.pop();
		}
	}

	void truthShip(uint64_t t_ns, const ImuSampleTruth *imu)
	{
		const ShipTruth &t = own_.truth();
		TruthShip r{};
		r.t_mono_ns = t_ns;
		r.lat_deg = t.ref.lat_deg;
		r.lon_deg = t.ref.lon_deg;
		r.h_m = t.ref.h_m;
		const Eigen::Vector3d p = own_.p_w_ws();
		for (int i = 0; i < 3; i++) {
			r.p_w_ws_m[i] = p[i];
			r.v_n_m_s[i] = (float)t.v_n_m_s[i];
			r.w_b_ib_rad_s[i] = (float)t.w_b_ib_rad_s[i];
			r.f_b_m_s2[i] = (float)t.f_b_m_s2[i];
			r.imu_accel_m_s2[i] = imu ? (float)imu->accel_true_m_s2[i] : NAN;
			r.imu_gyro_rad_s[i] = imu ? (float)imu->gyro_true_rad_s[i] : NAN;
			r.imu_accel_bias_m_s2[i] = imu ? (float)imu->accel_bias_m_s2[i] : NAN;
			r.imu_gyro_bias_rad_s[i] = imu ? (float)imu->gyro_bias_rad_s[i] : NAN;
		}
		quat(own_.R_w_s(), r.q_w_s);
		r.roll_deg = rad2deg(t.roll_rad);
		r.pitch_deg = rad2deg(t.pitch_rad);
		r.heading_deg = rad2deg(t.heading_rad);
		r.course_deg = (float)rad2deg(t.course_rad);
		r.speed_m_s = (float)t.speed_m_s;
		r.rot_deg_s = (float)rad2deg(t.rot_rad_s);
		emit(t_ns, truth_ship_, t_ns, packTruth(r));
	}

	int handle(const Event &e)
	{
		const double t = simTime(e.t_ns);
		switch (e.kind) {
		case Ev::kImuSample: {
			own_.advanceTo(t);
			const Eigen::Vector3d p_s_si(s_.imu.p_s_si_m[0], s_.imu.p_s_si_m[1], s_.imu.p_s_si_m[2]);
			const bool gap = inAnyWindow(s_.imu.gaps, t);
			ImuSampleTruth it;
			// In a gap the chip stops (a bus fault): no packet, the truth goes on.
			std::vector<uint8_t> scratch;
			it = imu_->sample(e.t_ns, own_.specificForceAt(p_s_si), own_.truth().w_b_ib_rad_s, gap ? &scratch : &fifo_);
			st_.imu_samples += !gap;
			truthShip(e.t_ns, &it);
			push(imu_->sampleTime_ns(o_.t0_mono_ns, e.index + 1), Ev::kImuSample, e.index + 1);
			break;
		}
		case Ev::kFifoRead:
			if (!fifo_.empty()) {
				emit(e.t_ns, imu_ch_, e.t_ns, std::string(fifo_.begin(), fifo_.end()));
				fifo_.clear();
				st_.imu_reads++;
			}
			push(fifoReadTime(e.index + 1), Ev::kFifoRead, e.index + 1);
			break;
		case Ev::kTruthTick:
			own_.advanceTo(t);
			truthShip(e.t_ns, nullptr);
			push(monoTime((double)(e.index + 1) / 100.0), Ev::kTruthTick, e.index + 1);
			break;
		case Ev::kGnss: {
			own_.advanceTo(t);
			const Eigen::Vector3d p_s_sa(s_.gnss.p_s_sa_m[0], s_.gnss.p_s_sa_m[1], s_.gnss.p_s_sa_m[2]);
			const Geodetic ant = ecefToGeodetic(own_.ecefOf(p_s_sa));
			GnssReport rep;
			const std::string text = gnss_->sentences(t, ant, own_.velocityNedOf(p_s_sa), &rep);
			gnss_line_->send(e.t_ns + (uint64_t)std::llround(s_.gnss.latency_ms * 1e6), text);
			TruthGnss g{};
			g.t_mono_ns = e.t_ns;
			g.true_lat_deg = ant.lat_deg;
			g.true_lon_deg = ant.lon_deg;
			g.true_h_m = ant.h_m;
			g.reported_lat_deg = rep.reported.lat_deg;
			g.reported_lon_deg = rep.reported.lon_deg;
			g.reported_h_m = rep.reported.h_m;
			g.valid = rep.valid;
			emit(e.t_ns, truth_gnss_, e.t_ns, packTruth(g));
			st_.gnss_epochs++;
			push(monoTime(gnss_->epochTime_s(e.index + 1)), Ev::kGnss, e.index + 1);
			break;
		}
		case Ev::kHeading: {
			own_.advanceTo(t);
			TruthHeading h{};
			h.t_mono_ns = e.t_ns;
			h.true_deg = rad2deg(own_.truth().heading_rad);
			const bool dead = inAnyWindow(s_.heading.outages, t);
			if (!dead) {
				const std::string text =
					heading_->sentences(t, own_.truth().heading_rad, own_.truth().rot_rad_s, &h.reported_true_deg);
				heading_line_->send(e.t_ns + (uint64_t)std::llround(s_.heading.latency_ms * 1e6), text);
				emit(e.t_ns, truth_heading_, e.t_ns, packTruth(h));
				st_.heading_outputs++;
			}
			push(monoTime(heading_->epochTime_s(e.index + 1)), Ev::kHeading, e.index + 1);
			break;
		}
		case Ev::kSpeedLog: {
			own_.advanceTo(t);
			const bool dead = inAnyWindow(s_.speed_log.outages, t);
			if (!dead) {
				// Through the water at the transducer, along the heading's
				// horizontal direction.
				const ShipTruth &st = own_.truth();
				const Eigen::Vector3d p(s_.speed_log.p_s_sl_m[0], s_.speed_log.p_s_sl_m[1], s_.speed_log.p_s_sl_m[2]);
				const Eigen::Vector3d v = own_.velocityNedOf(p);
				const Eigen::Vector2d vw = v.head<2>() - st.current_ne_m_s;
				const double stw = vw.x() * std::cos(st.heading_rad) + vw.y() * std::sin(st.heading_rad);
				double kn;
				log_line_->send(e.t_ns + (uint64_t)std::llround(s_.speed_log.latency_ms * 1e6),
						speed_log_->sentences(stw, st.heading_rad, &kn));
				st_.speed_log_outputs++;
			}
			push(monoTime(speed_log_->epochTime_s(e.index + 1)), Ev::kSpeedLog, e.index + 1);
			break;
		}
		case Ev::kMru: {
			own_.advanceTo(t);
			const bool dead = inAnyWindow(s_.mru.outages, t);
			if (!dead) {
				const ShipTruth &st = own_.truth();
				if (!have_mru_h0_) {
					mru_h0_m_ = st.ref.h_m; // heave about where the voyage starts
					have_mru_h0_ = true;
				}
				mru_line_->send(e.t_ns + (uint64_t)std::llround(s_.mru.latency_ms * 1e6),
						mru_->sentences(t, st.roll_rad, st.pitch_rad, st.heading_rad, st.ref.h_m - mru_h0_m_));
				st_.mru_outputs++;
			}
			push(monoTime(mru_->epochTime_s(e.index + 1)), Ev::kMru, e.index + 1);
			break;
		}
		case Ev::kAisTarget: {
			const Target &tg = s_.targets[e.index];
			const PlanState ps = scene_.targetState(e.index, t);
			const Geodetic g = world_.geodeticFromWorld(scene_.onSea(scene_.targetPosition(e.index, t)));
			if (tg.kind == TargetKind::kSarAircraft) {
				// M.1371-5 table 1: a SAR aircraft reports every 10 s.
				ais_line_->send(e.t_ns, ais_->sarAircraft(tg, t, Geodetic{g.lat_deg, g.lon_deg, tg.altitude_m},
									  ps.speed_m_s, ps.course_rad));
				st_.ais_messages++;
				push(e.t_ns + 10000000000ULL, Ev::kAisTarget, e.index);
				break;
			}
			ais_line_->send(e.t_ns, ais_->targetPosition(tg, t, g, ps.speed_m_s, ps.course_rad, ps.course_rad,
								      ps.rot_rad_s));
			st_.ais_messages++;
			const double dt = AisTalker::positionInterval_s(tg.ais_class, ps.speed_m_s, ps.rot_rad_s);
			push(e.t_ns + (uint64_t)std::llround(dt * 1e9), Ev::kAisTarget, e.index);
			break;
		}
		case Ev::kRadar: {
			own_.advanceTo(t);
			const ShipTruth &st = own_.truth();
			const Geodetic own{st.ref.lat_deg, st.ref.lon_deg, 0};
			std::string text;
			for (size_t k = 0; k < radar_targets_.size(); k++) {
				const size_t i = radar_targets_[k];
				const PlanState ps = scene_.targetState(i, t);
				const Geodetic g = world_.geodeticFromWorld(scene_.onSea(scene_.targetPosition(i, t)));
				const Eigen::Vector2d v(ps.speed_m_s * std::cos(ps.course_rad), ps.speed_m_s * std::sin(ps.course_rad));
				text += radar_->sentences((int)k + 1, t, own, st.v_n_m_s.head<2>(), Geodetic{g.lat_deg, g.lon_deg, 0},
							  v, nullptr);
				st_.radar_outputs++;
			}
			radar_line_->send(e.t_ns + (uint64_t)std::llround(s_.radar.latency_ms * 1e6), text);
			push(monoTime(radar_->turnTime_s(e.index + 1)), Ev::kRadar, e.index + 1);
			break;
		}
		case Ev::kEcdisRoute:
			ecdis_line_->send(e.t_ns + latency(s_.ecdis.latency_ms), ecdis_->routeSentences());
			push(monoTime((double)(e.index + 1) * s_.ecdis.route_interval_s), Ev::kEcdisRoute, e.index + 1);
			break;
		case Ev::kEcdisRmb: {
			own_.advanceTo(t);
			const ShipTruth &st = own_.truth();
			ecdis_line_->send(e.t_ns + latency(s_.ecdis.latency_ms),
					  ecdis_->rmb(Geodetic{st.ref.lat_deg, st.ref.lon_deg, 0}, st.v_n_m_s.head<2>()));
			push(monoTime((double)(e.index + 1) * s_.ecdis.rmb_interval_s), Ev::kEcdisRmb, e.index + 1);
			break;
		}
		case Ev::kAisStatic:
			ais_line_->send(e.t_ns, ais_->targetStatic(s_.targets[e.index]));
			st_.ais_messages++;
			push(e.t_ns + 360ULL * 1000000000ULL, Ev::kAisStatic, e.index);
			break;
		case Ev::kAisSafety: {
			const Target &tg = s_.targets[e.index >> 32];
			ais_line_->send(e.t_ns, ais_->safetyBroadcast(tg, tg.safety_texts[e.index & 0xffffffffULL].text));
			st_.ais_messages++;
			break;
		}
		case Ev::kAisAid: {
			const AidSpec &a = s_.aids[e.index];
			const Geodetic g = world_.geodeticFromWorld(scene_.aids()[e.index].p_w_m);
			ais_line_->send(e.t_ns, ais_->aid(a, g, t));
			st_.ais_messages++;
			push(e.t_ns + 180ULL * 1000000000ULL, Ev::kAisAid, e.index);
			break;
		}
		case Ev::kFrame:
			return frame(e);
		}
		return 0;
	}

	int frame(const Event &e)
	{
		const size_t ci = e.index >> 32;
		const uint64_t k = e.index & 0xffffffffULL;
		Cam &c = cams_[ci];
		const double t = simTime(e.t_ns);
		own_.advanceTo(t);
		const CameraPose pose = scene_.cameraPose(own_, c.spec);
		const Scene sc = scene_.scene(t, c.spec, pose);
		TruthCamera tc{};
		tc.t_mono_ns = e.t_ns;
		tc.sequence = (uint32_t)k;
		for (int i = 0; i < 3; i++)
			tc.p_w_wc_m[i] = pose.p_w_wc[i];
		quat(pose.R_w_c, tc.q_w_c);
		emit(e.t_ns, c.truth, e.t_ns, packTruth(tc));

		Image img;
		IdImage ids;
		if (c.renderer) {
			const auto t0 = Clock::now();
			const int ret = c.renderer->render(sc, &img, &ids);
			if (ret < 0) {
				log_ << "sim: rendering frame " << k << ": " << bb_strerror(ret) << "\n";
				return ret;
			}
			const auto t1 = Clock::now();
			std::vector<uint8_t> jpeg;
			jpeg_.encode(img, c.spec.jpeg_quality, &jpeg);
			st_.render_s += std::chrono::duration<double>(t1 - t0).count();
			st_.encode_s += std::chrono::duration<double>(Clock::now() - t1).count();
			rec::FrameHeader h{};
			std::memcpy(h.magic, "BBFR", 4);
			h.version = 1;
			h.header_bytes = sizeof(h);
			h.sequence = (uint32_t)k;
			h.fourcc = rec::fourcc('M', 'J', 'P', 'G');
			h.width = (uint32_t)img.width;
			h.height = (uint32_t)img.height;
			h.t_exposure_start_ns = frameStart(ci, k);
			h.exposure_us = (uint32_t)std::lround(c.spec.exposure_ms * 1000);
			h.t_meas_ns = e.t_ns;
			std::string msg(reinterpret_cast<const char *>(&h), sizeof h);
			msg.append(jpeg.begin(), jpeg.end());
			emit(h.t_exposure_start_ns + (uint64_t)std::llround(c.spec.latency_ms * 1e6), c.frames, e.t_ns,
			     std::move(msg));
			st_.frames++;
		}
		const std::vector<TruthObject> objs =
			scene_.objectTruth(sc, c.renderer ? ids.id.data() : nullptr, c.spec.image_size_px[0], c.spec.image_size_px[1]);
		TruthObjectsHeader oh{e.t_ns, (uint32_t)k, (uint32_t)objs.size()};
		std::string rec = packTruth(oh);
		for (const TruthObject &o : objs)
			rec += packTruth(o);
		emit(e.t_ns, c.objects, e.t_ns, std::move(rec));
		push(frameMid(ci, k + 1), Ev::kFrame, (ci << 32) | (k + 1));
		return 0;
	}

	struct Line {
		std::unique_ptr<UartLine> line;
		uint16_t channel = 0;
	};
	struct Cam {
		CameraSpec spec;
		uint16_t frames = 0, truth = 0, objects = 0;
		std::unique_ptr<FrameRenderer> renderer;
	};

	const Scenario &s_;
	const SimOptions &o_;
	SimStats &st_;
	std::ostream &log_;
	WorldFrame world_;
	OwnShipMotion own_;
	WorldScene scene_;
	mcap::Writer writer_;
	uint64_t end_ns_ = 0, seq_ = 0;
	std::priority_queue<Event, std::vector<Event>, std::greater<Event>> events_;
	std::priority_queue<Pending, std::vector<Pending>, std::greater<Pending>> pending_;
	std::map<std::string, Line> lines_;
	UartLine *gnss_line_ = nullptr, *heading_line_ = nullptr, *ais_line_ = nullptr, *log_line_ = nullptr;
	UartLine *mru_line_ = nullptr, *radar_line_ = nullptr;
	std::unique_ptr<RadarTalker> radar_;
	UartLine *ecdis_line_ = nullptr;
	std::unique_ptr<EcdisTalker> ecdis_;
	std::vector<size_t> radar_targets_; // radar.tracks as target indices
	std::unique_ptr<SpeedLogTalker> speed_log_;
	std::unique_ptr<MruTalker> mru_;
	double mru_h0_m_ = 0;
	bool have_mru_h0_ = false;
	std::unique_ptr<GnssTalker> gnss_;
	std::unique_ptr<HeadingTalker> heading_;
	std::unique_ptr<AisTalker> ais_;
	std::unique_ptr<ImuSim> imu_;
	std::vector<uint8_t> fifo_;
	// Read k of the IMU FIFO: on its timer tick, late by the jitter.
	uint64_t fifoReadTime(uint64_t k)
	{
		// Never later than the next tick: reads stay in order.
		const double jitter_ms = std::min(s_.imu.fifo_read_jitter_ms, 0.9 * s_.imu.fifo_read_interval_ms);
		const double late_s = jitter_ms / 1000.0 * fifo_rng_.uniform();
		return monoTime(s_.imu.fifo_read_interval_ms / 1000.0 * (double)k + late_s);
	}

	Rng fifo_rng_{(uint64_t)s_.seed, 0x4649464f /* "FIFO" */};
	uint16_t imu_ch_ = 0, truth_ship_ = 0, truth_gnss_ = 0, truth_heading_ = 0;
	std::vector<Cam> cams_;
	JpegEncoder jpeg_;
};

} // namespace

int runSimulation(const Scenario &s, const SimOptions &opts, SimStats *stats, std::ostream &log)
{
	Run r(s, opts, stats, log);
	return r.run();
}

} // namespace bb::sim
