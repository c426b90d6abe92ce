// SPDX-License-Identifier: MIT
#include <bb/output/video_writer.h>

#include "av_error.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <vector>

namespace bb::output {

using detail::avMessage;
using detail::errnoFromAv;

namespace {

constexpr int kMaxSide_px = 16384;

// The muxer for a file name, from its extension only: guessing from
// anything else would let a typo write an unexpected container.
const char *muxerForPath(const std::string &path)
{
	const size_t dot = path.find_last_of('.');
	if (dot == std::string::npos || path.find('/', dot) != std::string::npos)
		return nullptr;
	std::string ext = path.substr(dot + 1);
	std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return (char)std::tolower(c); });
	if (ext == "mp4")
		return "mp4";
	if (ext == "mkv")
		return "matroska";
	return nullptr;
}

} // namespace

struct VideoWriter::Impl {
	AVFormatContext *fmt = nullptr;
	AVCodecContext *enc = nullptr;
	AVStream *stream = nullptr;
	SwsContext *sws = nullptr;
	AVFrame *frame = nullptr;
	AVPacket *pkt = nullptr;
	std::vector<uint8_t> padded;  // RGB24 of the even-sized frame, odd sizes only
	int width_px = 0, height_px = 0;   // as given
	int enc_width_px = 0, enc_height_px = 0;
	int64_t frames = 0;
	int error = 0;                // sticky after a failure
	bool header_written = false;
	std::string codec;
	std::string message;

	int fail(int averr, const char *what)
	{
		message = avMessage(what, averr);
		error = errnoFromAv(averr);
		return error;
	}

	int failErrno(int err, std::string what)
	{
		message = std::move(what);
		error = err;
		return err;
	}

	// Hand every packet the encoder has ready to the muxer.
	int drain()
	{
		for (;;) {
			int ret = avcodec_receive_packet(enc, pkt);
			if (ret == AVERROR(EAGAIN) || ret == AVERROR_EOF)
				return 0;
			if (ret < 0)
				return fail(ret, "encoding a frame");
			av_packet_rescale_ts(pkt, enc->time_base, stream->time_base);
			pkt->stream_index = stream->index;
			ret = av_interleaved_write_frame(fmt, pkt); // takes the packet's data
			if (ret < 0)
				return fail(ret, "writing a packet");
		}
	}

	void release()
	{
		if (fmt && fmt->pb && !(fmt->oformat->flags & AVFMT_NOFILE))
			avio_closep(&fmt->pb);
		avformat_free_context(fmt);
		fmt = nullptr;
		stream = nullptr;
		avcodec_free_context(&enc);
		sws_freeContext(sws);
		sws = nullptr;
		av_frame_free(&frame);
		av_packet_free(&pkt);
		padded.clear();
		header_written = false;
	}

	int setUpEncoder(const AVCodec *c, double fps, const VideoOptions &opts);
};

int VideoWriter::Impl::setUpEncoder(const AVCodec *c, double fps, const VideoOptions &opts)
{
	enc = avcodec_alloc_context3(c);
	if (!enc)
		return failErrno(-ENOMEM, "allocating the encoder");
	enc->width = enc_width_px;
	enc->height = enc_height_px;
	enc->pix_fmt = AV_PIX_FMT_YUV420P;
	// A rational frame rate (29.97 -> 30000/1001), and one tick per frame:
	// the pts is the frame counter.
	enc->framerate = av_d2q(fps, 1001000);
	enc->time_base = av_inv_q(enc->framerate);
	enc->gop_size = std::max(1, (int)std::lround(fps * 2)); // a key frame every 2 s for seeking
	// swscale's RGB -> YUV is BT.601 limited range; say so, so players
	// convert back the same way.
	enc->colorspace = AVCOL_SPC_SMPTE170M;
	enc->color_primaries = AVCOL_PRI_SMPTE170M;
	enc->color_trc = AVCOL_TRC_SMPTE170M;
	enc->color_range = AVCOL_RANGE_MPEG;
	if (fmt->oformat->flags & AVFMT_GLOBALHEADER)
		enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;

	if (codec == "libx264") {
		av_opt_set(enc->priv_data, "preset", opts.preset.c_str(), 0);
		av_opt_set_int(enc->priv_data, "crf", opts.crf, 0);
	} else {
		const double bpp = 0.15; // MPEG-4 part 2 looks clean at ~0.1-0.2 bit per pixel
		int64_t rate_bps = opts.mpeg4_bit_rate_bps;
		if (rate_bps <= 0)
			rate_bps = std::max<int64_t>(500000, (int64_t)(bpp * enc_width_px * enc_height_px * fps));
		enc->bit_rate = rate_bps;
		enc->max_b_frames = 0; // simpler timestamps; the demo does not need the few percent
	}

	int ret = avcodec_open2(enc, c, nullptr);
	if (ret < 0)
		return fail(ret, "opening the encoder");
	return 0;
}

VideoWriter::VideoWriter() : impl_(std::make_unique<Impl>()) {}

VideoWriter::~VideoWriter()
{
	close();
}

int VideoWriter::open(const std::string &path, int width_px, int height_px, double fps, const VideoOptions &opts)
{
	Impl &m = *impl_;
	if (m.fmt)
		return -EINVAL; // already open: keep the open file's state and message
	// FFmpeg and libx264 print statistics at their default level; the
	// program's own messages say what matters (errorMessage()).
	if (av_log_get_level() > AV_LOG_ERROR)
		av_log_set_level(AV_LOG_ERROR);
	m.error = 0;
	m.message.clear();
	m.frames = 0;
	m.codec.clear();
	if (width_px < 1 || height_px < 1 || width_px > kMaxSide_px || height_px > kMaxSide_px)
		return m.failErrno(-EINVAL, "size must be 1.." + std::to_string(kMaxSide_px) + " pixels a side");
	if (!(fps > 0.0 && fps <= 1000.0))
		return m.failErrno(-EINVAL, "fps must be in (0, 1000]");
	if (opts.crf < 0 || opts.crf > 51 || opts.mpeg4_bit_rate_bps < 0)
		return m.failErrno(-EINVAL, "bad options: crf 0..51, bit rate >= 0");
	const char *muxer = muxerForPath(path);
	if (!muxer)
		return m.failErrno(-EINVAL, "unsupported extension (use .mp4 or .mkv): " + path);

	const AVCodec *c = nullptr;
	if (opts.encoder.empty()) {
		c = avcodec_find_encoder_by_name("libx264");
		if (!c)
			c = avcodec_find_encoder(AV_CODEC_ID_MPEG4);
	} else if (opts.encoder == "libx264" || opts.encoder == "mpeg4") {
		c = avcodec_find_encoder_by_name(opts.encoder.c_str());
	} else {
		return m.failErrno(-EINVAL, "unknown encoder (use libx264 or mpeg4): " + opts.encoder);
	}
	if (!c)
		return m.failErrno(-ENOSYS, "encoder not in this FFmpeg: " +
					    (opts.encoder.empty() ? std::string("libx264, mpeg4") : opts.encoder));
	m.codec = c->name;

	m.width_px = width_px;
	m.height_px = height_px;
	m.enc_width_px = (width_px + 1) & ~1;
	m.enc_height_px = (height_px + 1) & ~1;

	int ret = avformat_alloc_output_context2(&m.fmt, nullptr, muxer, path.c_str());
	if (ret < 0 || !m.fmt) {
		m.fmt = nullptr;
		return m.fail(ret < 0 ? ret : AVERROR(ENOMEM), "allocating the muxer");
	}
	if ((ret = m.setUpEncoder(c, fps, opts)) < 0) {
		m.release();
		return ret;
	}
	m.stream = avformat_new_stream(m.fmt, nullptr);
	if (!m.stream) {
		m.release();
		return m.failErrno(-ENOMEM, "allocating the stream");
	}
	m.stream->time_base = m.enc->time_base; // a hint: the muxer may choose its own
	m.stream->avg_frame_rate = m.enc->framerate;
	if ((ret = avcodec_parameters_from_context(m.stream->codecpar, m.enc)) < 0) {
		m.release();
		return m.fail(ret, "copying the codec parameters");
	}

	if ((ret = avio_open(&m.fmt->pb, path.c_str(), AVIO_FLAG_WRITE)) < 0) {
		const int err = m.fail(ret, ("creating " + path).c_str());
		m.release();
		return err;
	}
	if ((ret = avformat_write_header(m.fmt, nullptr)) < 0) {
		const int err = m.fail(ret, "writing the container header");
		m.release();
		return err;
	}
	m.header_written = true;

	m.frame = av_frame_alloc();
	m.pkt = av_packet_alloc();
	m.sws = sws_getContext(m.enc_width_px, m.enc_height_px, AV_PIX_FMT_RGB24, m.enc_width_px, m.enc_height_px,
			       AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
	if (!m.frame || !m.pkt || !m.sws) {
		m.release();
		return m.failErrno(-ENOMEM, "allocating the frame and the converter");
	}
	m.frame->format = AV_PIX_FMT_YUV420P;
	m.frame->width = m.enc_width_px;
	m.frame->height = m.enc_height_px;
	if ((ret = av_frame_get_buffer(m.frame, 0)) < 0) {
		const int err = m.fail(ret, "allocating the frame");
		m.release();
		return err;
	}
	if (m.enc_width_px != width_px || m.enc_height_px != height_px)
		m.padded.resize((size_t)m.enc_width_px * m.enc_height_px * 3);
	return 0;
}

int VideoWriter::write(const uint8_t *rgb24, int stride)
{
	Impl &m = *impl_;
	if (!m.fmt || !rgb24 || stride < 3 * m.width_px)
		return -EINVAL;
	if (m.error)
		return m.error;

	const uint8_t *src = rgb24;
	int src_stride = stride;
	if (!m.padded.empty()) {
		// Repeat the last column and row: a neutral edge that the codec
		// spends no bits on, and a decoder that crops sees the input.
		const size_t row_bytes = (size_t)m.enc_width_px * 3;
		for (int y = 0; y < m.enc_height_px; y++) {
			const uint8_t *s = rgb24 + (size_t)std::min(y, m.height_px - 1) * stride;
			uint8_t *d = m.padded.data() + (size_t)y * row_bytes;
			std::memcpy(d, s, (size_t)m.width_px * 3);
			for (int x = m.width_px; x < m.enc_width_px; x++)
				std::memcpy(d + (size_t)x * 3, s + (size_t)(m.width_px - 1) * 3, 3);
		}
		src = m.padded.data();
		src_stride = (int)row_bytes;
	}

	// The encoder may still hold a reference to the last frame's buffers.
	int ret = av_frame_make_writable(m.frame);
	if (ret < 0)
		return m.fail(ret, "making the frame writable");
	const uint8_t *const planes[1] = {src};
	const int strides[1] = {src_stride};
	sws_scale(m.sws, planes, strides, 0, m.enc_height_px, m.frame->data, m.frame->linesize);
	m.frame->pts = m.frames;

	if ((ret = avcodec_send_frame(m.enc, m.frame)) < 0)
		return m.fail(ret, "sending a frame to the encoder");
	if ((ret = m.drain()) < 0)
		return ret;
	m.frames++;
	return 0;
}

int VideoWriter::close()
{
	Impl &m = *impl_;
	if (!m.fmt)
		return 0;
	int result = m.error;
	if (!result && m.enc) {
		int ret = avcodec_send_frame(m.enc, nullptr); // flush: the delayed frames come out
		if (ret < 0)
			result = m.fail(ret, "flushing the encoder");
		else
			result = m.drain();
	}
	if (m.header_written) {
		const int ret = av_write_trailer(m.fmt);
		if (ret < 0 && !result)
			result = m.fail(ret, "writing the container trailer");
	}
	if (m.fmt->pb) {
		const int ret = avio_closep(&m.fmt->pb);
		if (ret < 0 && !result)
			result = m.fail(ret, "closing the file");
	}
	m.release();
	m.error = 0;
	return result;
}

std::string VideoWriter::codecName() const
{
	return impl_->codec;
}

const std::string &VideoWriter::errorMessage() const
{
	return impl_->message;
}

int64_t VideoWriter::framesWritten() const
{
	return impl_->frames;
}

int VideoWriter::encodedWidth() const
{
	return impl_->enc_width_px;
}

int VideoWriter::encodedHeight() const
{
	return impl_->enc_height_px;
}

} // namespace bb::output
