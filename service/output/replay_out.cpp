// SPDX-License-Identifier: MIT
#include <bb/output/replay_out.h>

#include <bb/err.h>
#include <bb/output/gl_frame_renderer.h>

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sys/stat.h>

namespace bb::output {

int prepareReplayOut(const Config &cfg, const ReplayOutOptions &o, std::unique_ptr<pipeline::FrameRenderer> *renderer,
		     std::ostream &log)
{
	if (mkdir(o.dir.c_str(), 0755) < 0 && errno != EEXIST) {
		const int ret = -errno;
		log << "replay: " << o.dir << ": " << bb_strerror(ret) << "\n";
		return ret;
	}
	const int w = cfg.installation.camera.image_size_px[0], h = cfg.installation.camera.image_size_px[1];
	auto r = std::make_unique<GlFrameRenderer>();
	std::string why;
	const int ret = r->init(w, h, &why);
	if (ret < 0) {
		log << "replay: cannot render: " << why << "\n";
		return ret;
	}
	*renderer = std::move(r);
	return 0;
}

int writeReplayOutSummary(const std::string &path, const ReplayOutOptions &o, const Config &cfg,
			  const pipeline::Pipeline &p, const VideoStillSink &out, const ReplayTiming &t)
{
	const int w = cfg.installation.camera.image_size_px[0], h = cfg.installation.camera.image_size_px[1];
	const double fps = o.fps > 0 ? o.fps : cfg.sensors.camera.fps_hz;
	const pipeline::PipelineStats &st = p.stats();
	std::ofstream sum(o.dir + "/summary.txt");
	sum << "bridgebox replay --out: " << path << "\n"
	    << "video: overlay.mp4, " << out.frames() << " frames, " << out.codec() << ", " << w << "x" << h << " @ "
	    << fps << " fps\n"
	    << "stills:";
	for (const std::string &s : out.stills())
		sum << " " << s;
	sum << "\n"
	    << "status at the end: " << p.statusLine() << "\n"
	    << "frames: " << st.frames_in << " in, " << st.frames_rendered << " rendered, " << st.frames_undecodable
	    << " undecodable, " << st.frames_faded << " with faded symbols, " << st.frames_without_pose
	    << " without a pose\n";
	char b[256];
	std::snprintf(b, sizeof b, "pose age at the frame (frame time - filter time): mean %.0f ms, max %.0f ms; "
				   "extrapolated past the newest IMU sample: max %.1f ms\n",
		      st.pose_age_n ? st.pose_age_ms_sum / st.pose_age_n : 0.0,
		      st.pose_age_ms_max, st.extrapolated_ms_max);
	sum << b;
	std::snprintf(b, sizeof b, "processing per frame (decode, pose, compose, render, read back, encode): mean %.1f ms, "
				   "max %.1f ms; %.1f s of wall time\n",
		      t.frames ? t.frame_ms_sum / t.frames : 0.0, t.frame_ms_max, t.wall_s);
	sum << b;
	std::snprintf(b, sizeof b, "capture to present (exposure midpoint -> picture ready, the recorded arrival plus "
				   "this machine's processing): mean %.1f ms, max %.1f ms\n",
		      t.frames ? t.e2e_ms_sum / t.frames : 0.0, t.e2e_ms_max);
	sum << b << "banners (frames):\n";
	for (const auto &[text, n] : st.banners)
		sum << "  " << n << "  " << text << "\n";
	return sum ? 0 : -EIO;
}

} // namespace bb::output
