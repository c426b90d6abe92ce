// SPDX-License-Identifier: MIT
#include "record_sources.h"
#include "imu_polling.h"
#include "recording_setup.h"

#include <bb/capture/source_factory.h>
#include <bb/config/config.h>
#include <bb/err.h>
#include <bb/log/channels.h>
#include <bb/time.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>

namespace bb::app {


ImuRecorder::~ImuRecorder()
{
	bb_imu_close(imu_);
	if (bus_open_)
		bb_i2c_bus_close(&bus_);
}

int ImuRecorder::setup(const Config &cfg, const RecordOptions &opts, mcap::Writer &w, std::ostream &log)
{
	const ImuConfig &c = cfg.sensors.imu;
	if (!c.enabled)
		return 0;
	configured_ = true;
	opts_ = opts;
	path_ = "/dev/i2c-" + std::to_string(c.i2c_bus);
	address_ = (uint8_t)c.address;
	chip_ = bb_imu_chip_find(enumName(c.chip));
	params_ = imuParamsFromConfig(c);
	samples_.resize(BB_IMU_MAX_BURST_SAMPLES);
	burst_ = std::make_unique<bb_imu_burst>();
	if (!chip_) {
		log << "record: imu: " << enumName(c.chip) << " has no driver yet; not recording the IMU\n";
		configured_ = false;
		return 0;
	}
	const int ret = addImuChannel(w, c);
	if (ret < 0)
		return ret;
	channel_ = (uint16_t)ret;
	return 0;
}

void ImuRecorder::openBus(uint64_t now_ns, std::ostream &log)
{
	const int ret = opts_.open_imu_bus ? opts_.open_imu_bus(path_, &bus_) : bb_i2c_dev_open(path_.c_str(), &bus_);
	if (ret < 0) {
		if (open_failures_++ == 0)
			log << "record: imu: cannot open " << path_ << ": " << bb_strerror(ret) << " (retrying every "
			    << opts_.reopen_interval_ns / BB_NS_PER_MS << " ms)\n";
		next_ns_ = now_ns + opts_.reopen_interval_ns;
		return;
	}
	bus_open_ = true;
	if (bb_imu_open(&imu_, &bus_, address_, chip_, &params_) < 0) {
		log << "record: imu: the configured ODR or ranges are not the chip's; not recording the IMU\n";
		configured_ = false;
	}
}

int ImuRecorder::step(uint64_t now_ns, mcap::Writer &w, RecordResult *r, std::ostream &log)
{
	if (!configured_ || now_ns < next_ns_)
		return 0;
	if (!imu_) {
		openBus(now_ns, log);
		if (!imu_)
			return 0;
	}
	const int n = bb_imu_poll(imu_, now_ns, samples_.data(), samples_.size(), burst_.get());
	if (n < 0)
		r->imu.bus_errors++;
	const int state = (int)bb_imu_get_state(imu_);
	if (state != last_state_) {
		if (last_state_ >= 0 || state != (int)BB_IMU_OK) {
			const char *why = bb_imu_get_last_error(imu_);
			log << "record: imu: " << bb_imu_state_name((bb_imu_state)state)
			    << (why && *why ? std::string(": ") + why : std::string()) << "\n";
		}
		last_state_ = state;
	}
	if (burst_->len > 0) {
		const int ret = w.write(channel_, burst_->t_read_ns, bb_time_monotonic_ns(), burst_->bytes, burst_->len);
		if (ret < 0)
			return ret;
		r->messages++;
		r->imu.bursts++;
		r->imu.bytes += burst_->len;
	}
	if (n > 0)
		r->imu.samples += (uint64_t)n;
	next_ns_ = schedule_.next(imu_, now_ns);
	return 0;
}

void ImuRecorder::finish(RecordResult *r)
{
	r->imu.configured = configured_ || imu_ != nullptr;
	if (imu_) {
		r->imu.samples_lost = bb_imu_get_counters(imu_)->samples_lost;
		r->imu.state = bb_imu_state_name(bb_imu_get_state(imu_));
	} else {
		r->imu.state = configured_ ? "NOT OPEN" : "";
	}
}

int CameraRecorder::setup(const Config &cfg, const RecordOptions &opts, mcap::Writer &w, std::ostream &log)
{
	cfg_ = cfg.sensors.camera;
	opts_ = opts;
	if (cfg_.backend != CameraBackend::kV4l2 && cfg_.backend != CameraBackend::kLibcamera)
		return 0; // none, or replay (frames that are recorded already)
	configured_ = true;
	record_ = cfg_.record_format != FrameRecording::kOff;
	capture::EncoderOptions eo;
	eo.format = cfg_.record_format == FrameRecording::kRaw ? capture::RecordFormat::kRaw : capture::RecordFormat::kJpeg;
	eo.jpeg_quality = cfg_.record_jpeg_quality;
	enc_ = std::make_unique<capture::FrameEncoder>(eo);
	if (!record_) {
		log << "record: camera: sensors.camera.record_format is off; frames are not recorded\n";
		return 0;
	}
	const int ret = addCameraChannel(w, cfg_);
	if (ret < 0)
		return ret;
	channel_ = (uint16_t)ret;
	return 0;
}

int CameraRecorder::fd() const
{
	return src_ && started_ ? src_->fd() : -1;
}

uint64_t CameraRecorder::nextDue() const
{
	if (!configured_)
		return UINT64_MAX;
	if (!started_ || !src_)
		return next_open_ns_;
	// Sources without a descriptor are polled every 5 ms.
	return src_->fd() < 0 ? next_poll_ns_ : UINT64_MAX;
}

int CameraRecorder::step(uint64_t now_ns, mcap::Writer &w, RecordResult *r, std::ostream &log)
{
	if (!configured_)
		return 0;
	if (!started_) {
		if (now_ns < next_open_ns_)
			return 0;
		std::string why;
		src_ = opts_.open_camera ? opts_.open_camera(cfg_, &why) : capture::makeFrameSource(cfg_, 0, &why);
		int ret = src_ ? src_->open() : -ENODEV;
		if (ret == 0)
			ret = src_->start();
		if (ret < 0) {
			if (open_failures_++ == 0)
				log << "record: camera: cannot open " << cfg_.device << ": "
				    << (src_ ? src_->lastError() : why) << " (retrying every "
				    << opts_.reopen_interval_ns / BB_NS_PER_MS << " ms)\n";
			src_.reset();
			next_open_ns_ = now_ns + opts_.reopen_interval_ns;
			return 0;
		}
		if (!src_->lastError().empty())
			log << "record: camera: " << src_->lastError() << "\n";
		started_ = true;
	}
	if (src_->fd() < 0) {
		if (now_ns < next_poll_ns_)
			return 0;
		next_poll_ns_ = now_ns + 5 * BB_NS_PER_MS;
	}
	if (src_->state() == capture::SourceState::kLost) {
		if (src_->recover(now_ns) == 0)
			log << "record: camera: " << cfg_.device << " is back\n";
		return 0;
	}
	for (int k = 0; k < 8; k++) { // what is ready now, a few frames at most
		capture::Frame f;
		const int ret = src_->next(&f, 0);
		if (ret == -ENODEV) {
			log << "record: camera: " << cfg_.device << " vanished; reopening\n";
			return 0;
		}
		if (ret < 0)
			return 0;
		if (record_) {
			if (enc_->encode(f, &msg_) == 0) {
				const int wr = w.write(channel_, f.frame.hdr.t_meas_ns, f.frame.hdr.t_rx_ns, msg_.data(),
						       msg_.size());
				if (wr < 0) {
					src_->release(f);
					return wr;
				}
				r->messages++;
				stats_.bytes += msg_.size();
			} else {
				stats_.encode_errors++;
			}
		}
		stats_.frames++;
		src_->release(f);
	}
	return 0;
}

void CameraRecorder::finish(RecordResult *r)
{
	stats_.configured = configured_;
	if (src_) {
		const capture::SourceCounters c = src_->counters();
		stats_.drops = c.drops;
		stats_.lost = c.lost;
		stats_.state = capture::sourceStateName(src_->state());
		src_->stop();
	} else {
		stats_.state = configured_ ? "NOT OPEN" : "";
	}
	r->camera = stats_;
}

} // namespace bb::app
