// SPDX-License-Identifier: MIT
// VideoWriter: write synthetic frames, decode them back with FFmpeg's own
// demuxer and decoder, and compare (docs/NAV.md, "Video writer").
#include <bb/output/video_writer.h>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libswscale/swscale.h>
}

#include <gtest/gtest.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>
#include <unistd.h>
#include <vector>

namespace bb::output {
namespace {

constexpr int kFrames = 30;
constexpr double kFps = 30.0;

// A smooth horizontal wave moving right, a vertical ramp, and a bright
// square sliding diagonally: motion for the encoder, detail for the error.
std::vector<uint8_t> pattern(int w, int h, int i)
{
	std::vector<uint8_t> px((size_t)w * h * 3);
	const int sx = 10 + 6 * i, sy = 10 + 3 * i;
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w; x++) {
			uint8_t *p = &px[((size_t)y * w + x) * 3];
			const bool square = x >= sx && x < sx + 40 && y >= sy && y < sy + 40;
			p[0] = (uint8_t)(128 + 100 * std::sin(2 * M_PI * ((double)x / w + i / 30.0)));
			p[1] = (uint8_t)(y * 255 / (h - 1));
			p[2] = square ? 240 : 60;
		}
	return px;
}

struct Decoded {
	int width = 0, height = 0;
	std::string codec;
	std::vector<std::vector<uint8_t>> frames; // RGB24, tightly packed
	std::vector<double> t_s;                  // presentation time of each frame
};

// Independent of the writer: FFmpeg's demuxer and decoder, to RGB24.
int decode(const std::string &path, Decoded *out)
{
	AVFormatContext *fmt = nullptr;
	if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0)
		return -1;
	avformat_find_stream_info(fmt, nullptr);
	const AVCodec *dec = nullptr;
	const int si = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, &dec, 0);
	if (si < 0) {
		avformat_close_input(&fmt);
		return -1;
	}
	AVStream *st = fmt->streams[si];
	AVCodecContext *ctx = avcodec_alloc_context3(dec);
	avcodec_parameters_to_context(ctx, st->codecpar);
	avcodec_open2(ctx, dec, nullptr);
	out->codec = dec->name;
	AVPacket *pkt = av_packet_alloc();
	AVFrame *fr = av_frame_alloc();
	SwsContext *sws = nullptr;

	const auto take = [&]() {
		while (avcodec_receive_frame(ctx, fr) == 0) {
			out->width = fr->width;
			out->height = fr->height;
			sws = sws_getCachedContext(sws, fr->width, fr->height, (AVPixelFormat)fr->format, fr->width,
						   fr->height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
			std::vector<uint8_t> rgb((size_t)fr->width * fr->height * 3);
			uint8_t *dst[1] = {rgb.data()};
			const int dst_stride[1] = {fr->width * 3};
			sws_scale(sws, fr->data, fr->linesize, 0, fr->height, dst, dst_stride);
			out->frames.push_back(std::move(rgb));
			out->t_s.push_back(fr->best_effort_timestamp * av_q2d(st->time_base));
		}
	};
	while (av_read_frame(fmt, pkt) >= 0) {
		if (pkt->stream_index == si && avcodec_send_packet(ctx, pkt) >= 0)
			take();
		av_packet_unref(pkt);
	}
	avcodec_send_packet(ctx, nullptr);
	take();
	sws_freeContext(sws);
	av_frame_free(&fr);
	av_packet_free(&pkt);
	avcodec_free_context(&ctx);
	avformat_close_input(&fmt);
	return 0;
}

// Mean absolute difference per channel over the source's w x h.
double meanError(const std::vector<uint8_t> &src, int w, int h, const std::vector<uint8_t> &dec, int dec_w)
{
	double sum = 0;
	for (int y = 0; y < h; y++)
		for (int x = 0; x < w * 3; x++)
			sum += std::abs((int)src[(size_t)y * w * 3 + x] - (int)dec[(size_t)y * dec_w * 3 + x]);
	return sum / ((double)w * h * 3);
}

std::string tempPath(const char *name)
{
	return ::testing::TempDir() + "bb-video-" + std::to_string(getpid()) + "-" + name;
}

int writeClip(const std::string &path, int w, int h, const VideoOptions &opts, VideoWriter *vw)
{
	int ret = vw->open(path, w, h, kFps, opts);
	if (ret < 0)
		return ret;
	for (int i = 0; i < kFrames; i++) {
		const std::vector<uint8_t> px = pattern(w, h, i);
		if ((ret = vw->write(px.data(), w * 3)) < 0)
			return ret;
	}
	return vw->close();
}

void expectClip(const std::string &path, int w, int h, int dec_w, int dec_h, double max_error)
{
	Decoded d;
	ASSERT_EQ(decode(path, &d), 0) << path;
	ASSERT_EQ((int)d.frames.size(), kFrames);
	EXPECT_EQ(d.width, dec_w);
	EXPECT_EQ(d.height, dec_h);
	double worst = 0;
	for (int i = 0; i < kFrames; i++) {
		const double e = meanError(pattern(w, h, i), w, h, d.frames[i], d.width);
		worst = std::max(worst, e);
		EXPECT_NEAR(d.t_s[i] - d.t_s[0], i / kFps, 0.002) << "frame " << i;
	}
	EXPECT_LT(worst, max_error);
	std::printf("%s: %s, %dx%d, worst mean error %.2f\n", path.c_str(), d.codec.c_str(), d.width, d.height, worst);
}

class VideoWriterTest : public ::testing::Test
{
protected:
	void SetUp() override { av_log_set_level(AV_LOG_ERROR); }
};

TEST_F(VideoWriterTest, WritesMp4WithTheBestEncoderAndDecodesBack)
{
	// GIVEN 30 frames of a moving pattern at 320x240
	const std::string path = tempPath("auto.mp4");
	VideoWriter vw;
	ASSERT_EQ(writeClip(path, 320, 240, {}, &vw), 0) << vw.errorMessage();
	// THEN the codec is libx264 when this FFmpeg has it, else mpeg4
	const bool has_x264 = avcodec_find_encoder_by_name("libx264") != nullptr;
	EXPECT_EQ(vw.codecName(), has_x264 ? "libx264" : "mpeg4");
	EXPECT_EQ(vw.framesWritten(), kFrames);
	// AND it decodes to 30 frames of 320x240, 1/30 s apart, close to the source
	expectClip(path, 320, 240, 320, 240, 4.0);
	std::remove(path.c_str());
}

TEST_F(VideoWriterTest, Mpeg4InMatroska)
{
	const std::string path = tempPath("mpeg4.mkv");
	VideoWriter vw;
	VideoOptions opts;
	opts.encoder = "mpeg4";
	ASSERT_EQ(writeClip(path, 320, 240, opts, &vw), 0) << vw.errorMessage();
	EXPECT_EQ(vw.codecName(), "mpeg4");
	expectClip(path, 320, 240, 320, 240, 6.0);
	std::remove(path.c_str());
}

TEST_F(VideoWriterTest, OddSizeIsPaddedToEven)
{
	const std::string path = tempPath("odd.mp4");
	VideoWriter vw;
	ASSERT_EQ(vw.open(path, 321, 241, kFps), 0) << vw.errorMessage();
	EXPECT_EQ(vw.encodedWidth(), 322);
	EXPECT_EQ(vw.encodedHeight(), 242);
	ASSERT_EQ(vw.close(), 0);
	ASSERT_EQ(writeClip(path, 321, 241, {}, &vw), 0) << vw.errorMessage();
	// The 321x241 picture is intact; the extra column and row repeat the edge.
	expectClip(path, 321, 241, 322, 242, 4.0);
	std::remove(path.c_str());
}

TEST_F(VideoWriterTest, StrideLargerThanTheRow)
{
	const std::string path = tempPath("stride.mkv");
	VideoWriter vw;
	ASSERT_EQ(vw.open(path, 64, 48, 10.0), 0);
	std::vector<uint8_t> px(200 * 48, 128);
	for (int i = 0; i < 5; i++)
		ASSERT_EQ(vw.write(px.data(), 200), 0); // 192 bytes of pixels, 8 of padding
	ASSERT_EQ(vw.close(), 0);
	Decoded d;
	ASSERT_EQ(decode(path, &d), 0);
	EXPECT_EQ(d.frames.size(), 5u);
	std::remove(path.c_str());
}

TEST_F(VideoWriterTest, BadPathIsAnErrorNotACrash)
{
	VideoWriter vw;
	EXPECT_EQ(vw.open("/nonexistent-bb-dir/x.mp4", 320, 240, kFps), -ENOENT);
	EXPECT_FALSE(vw.errorMessage().empty());
	std::vector<uint8_t> px(320 * 240 * 3);
	EXPECT_EQ(vw.write(px.data(), 320 * 3), -EINVAL); // not open
	EXPECT_EQ(vw.close(), 0);
	// the writer is usable again afterwards
	const std::string path = tempPath("again.mp4");
	ASSERT_EQ(vw.open(path, 320, 240, kFps), 0) << vw.errorMessage();
	EXPECT_EQ(vw.write(px.data(), 320 * 3), 0);
	EXPECT_EQ(vw.close(), 0);
	std::remove(path.c_str());
}

TEST_F(VideoWriterTest, CallerErrors)
{
	VideoWriter vw;
	const std::string path = tempPath("args.mp4");
	EXPECT_EQ(vw.open(tempPath("x.avi"), 320, 240, kFps), -EINVAL);
	EXPECT_EQ(vw.open(tempPath("noext"), 320, 240, kFps), -EINVAL);
	EXPECT_EQ(vw.open(path, 0, 240, kFps), -EINVAL);
	EXPECT_EQ(vw.open(path, 320, 20000, kFps), -EINVAL);
	EXPECT_EQ(vw.open(path, 320, 240, 0.0), -EINVAL);
	EXPECT_EQ(vw.open(path, 320, 240, NAN), -EINVAL);
	VideoOptions bad;
	bad.encoder = "vp9";
	EXPECT_EQ(vw.open(path, 320, 240, kFps, bad), -EINVAL);
	EXPECT_EQ(vw.codecName(), "");

	ASSERT_EQ(vw.open(path, 320, 240, kFps), 0);
	EXPECT_EQ(vw.open(path, 320, 240, kFps), -EINVAL); // already open
	std::vector<uint8_t> px(320 * 240 * 3);
	EXPECT_EQ(vw.write(nullptr, 960), -EINVAL);
	EXPECT_EQ(vw.write(px.data(), 959), -EINVAL);
	EXPECT_EQ(vw.write(px.data(), 960), 0);
	EXPECT_EQ(vw.close(), 0);
	EXPECT_EQ(vw.close(), 0); // idempotent
	EXPECT_FALSE(vw.codecName().empty()); // kept after close
	std::remove(path.c_str());
}

TEST_F(VideoWriterTest, DestructorFinishesTheFile)
{
	const std::string path = tempPath("dtor.mp4");
	{
		VideoWriter vw;
		ASSERT_EQ(vw.open(path, 160, 120, kFps), 0);
		for (int i = 0; i < 10; i++) {
			const std::vector<uint8_t> px = pattern(160, 120, i);
			ASSERT_EQ(vw.write(px.data(), 160 * 3), 0);
		}
	}
	Decoded d;
	ASSERT_EQ(decode(path, &d), 0);
	EXPECT_EQ(d.frames.size(), 10u);
	std::remove(path.c_str());
}

} // namespace
} // namespace bb::output
