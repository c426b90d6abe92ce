// SPDX-License-Identifier: MIT
#include <bb/output/video_still_sink.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cerrno>
#include <cstdio>

namespace bb::output {

int VideoStillSink::picture(const uint8_t *rgb, int w, int h, uint64_t t_ns)
{
	if (!open_) {
		const std::string path = o_.dir + "/" + o_.name + ".mp4";
		const int ret = video_.open(path, w, h, o_.fps);
		if (ret < 0) {
			error_ = path + ": " + video_.errorMessage();
			return ret;
		}
		open_ = true;
		t0_ = t_ns;
	}
	const double t_s = (double)(t_ns - t0_) * 1e-9;
	if (t_s + 1e-9 >= next_still_s_) {
		char name[96];
		std::snprintf(name, sizeof name, "%s-%03.0fs.png", o_.name.c_str(), next_still_s_);
		cv::Mat img(h, w, CV_8UC3, const_cast<uint8_t *>(rgb)), bgr;
		cv::cvtColor(img, bgr, cv::COLOR_RGB2BGR);
		if (!cv::imwrite(o_.dir + "/" + name, bgr)) {
			error_ = o_.dir + "/" + name + ": cannot write";
			return -EIO;
		}
		stills_.push_back(name);
		next_still_s_ += o_.still_every_s;
	}
	const int ret = video_.write(rgb, w * 3);
	if (ret < 0)
		error_ = video_.errorMessage();
	return ret;
}

} // namespace bb::output
