// SPDX-License-Identifier: MIT
// The pictures the box or a replay produced, to files: a video of every
// picture (DIR/<name>.mp4) and a PNG still of the picture at the start and
// then every `still_every_s` of picture time (DIR/<name>-<t>s.png). One
// policy for `run --out` and `replay --out`.
#pragma once

#include <bb/output/video_writer.h>
#include <bb/pipeline/pipeline.h>

#include <string>
#include <vector>

namespace bb::output {

struct VideoStillOptions {
	std::string dir;
	std::string name = "overlay";  // DIR/overlay.mp4, DIR/overlay-000s.png ...
	double fps = 10;
	double still_every_s = 30;
};

class VideoStillSink : public pipeline::PictureSink
{
public:
	explicit VideoStillSink(const VideoStillOptions &o) : o_(o) {}
	// The video opens with the first picture (its size). Returns 0 or -errno.
	int picture(const uint8_t *rgb, int width_px, int height_px, uint64_t t_ns) override;
	int close() { return video_.close(); }
	const std::string &error() const { return error_; }
	std::string codec() const { return video_.codecName(); }
	int64_t frames() const { return video_.framesWritten(); }
	const std::vector<std::string> &stills() const { return stills_; } // file names, in DIR

private:
	VideoStillOptions o_;
	VideoWriter video_;
	bool open_ = false;
	uint64_t t0_ = 0;
	double next_still_s_ = 0;
	std::vector<std::string> stills_;
	std::string error_;
};

} // namespace bb::output
