// SPDX-License-Identifier: MIT
#include <bb/live/run_recording.h>

#include <bb/live/config_sources.h>
#include <bb/live/recording_setup.h>

#include <bb/err.h>
#include <bb/ingest/recording_router.h>
#include <bb/time.h>

#include <cerrno>
#include <ctime>
#include <sys/stat.h>

namespace bb::live {

int RunRecording::open(const Config &cfg, const std::string &config_path, const std::string &version,
		       std::ostream &log)
{
	log_ = &log;
	const RecordingOutput &r = cfg.outputs.recording;
	if (!r.enabled)
		return 0;
	mkdir(r.directory.c_str(), 0755);
	const time_t now = time(nullptr);
	struct tm tm;
	gmtime_r(&now, &tm);
	char name[64];
	strftime(name, sizeof name, "/bridgebox-%Y%m%dT%H%M%SZ.mcap", &tm);
	path_ = r.directory + name;
	int ret = w_.open(path_, recordingWriterOptions(cfg, version));
	if (ret < 0) {
		log << "run: recording: cannot create " << path_ << ": " << bb_strerror(ret) << "\n";
		return ret;
	}
	addRecordingMetadata(w_, cfg, config_path, version);
	for (const SerialPortConfig &c : cfg.sensors.serial)
		serial_ch_.push_back(addSerialChannel(w_, c));
	for (const UdpInputConfig &c : cfg.sensors.udp)
		udp_ch_.push_back(addUdpChannel(w_, c));
	if (cfg.sensors.imu.enabled)
		imu_ch_ = addImuChannel(w_, cfg.sensors.imu);
	const CameraSensorConfig &cam = cfg.sensors.camera;
	if (liveCamera(cam) && cam.record_format != FrameRecording::kOff) {
		cam_ch_ = addCameraChannel(w_, cam);
		capture::EncoderOptions eo;
		eo.format = cam.record_format == FrameRecording::kRaw ? capture::RecordFormat::kRaw : capture::RecordFormat::kJpeg;
		eo.jpeg_quality = cam.record_jpeg_quality;
		enc_ = std::make_unique<capture::FrameEncoder>(eo);
	}
	blank_ch_ = w_.addChannel("/run/blank-frames", ingest::kBlankFrameEncoding, 0, {{"input", "frame-clock"}});
	open_ = true;
	next_flush_ns_ = bb_time_monotonic_ns() + BB_NS_PER_S;
	log << "run: recording to " << path_ << "\n";
	return 0;
}

void RunRecording::fail(int err)
{
	*log_ << "run: recording: write failed: " << bb_strerror(err) << "; recording stopped\n";
	w_.close();
	open_ = false;
}

void RunRecording::item(const InputItem &it)
{
	if (!open_)
		return;
	int ch = -1;
	if (it.kind == ingest::InputKind::kSerial && it.port < serial_ch_.size())
		ch = serial_ch_[it.port];
	else if (it.kind == ingest::InputKind::kUdp && it.port < udp_ch_.size())
		ch = udp_ch_[it.port];
	else if (it.kind == ingest::InputKind::kImu)
		ch = imu_ch_;
	if (ch <= 0)
		return;
	const int ret = w_.write((uint16_t)ch, it.t_ns, bb_time_monotonic_ns(), it.bytes.data(), it.bytes.size());
	if (ret < 0)
		fail(ret);
	else
		messages_++;
}

bool RunRecording::frame(const CameraFrameCopy &f)
{
	if (!open_ || cam_ch_ <= 0 || !enc_ || enc_->encode(f.frame, &msg_) < 0)
		return false;
	const int ret = w_.write((uint16_t)cam_ch_, f.frame.frame.hdr.t_meas_ns, f.frame.frame.hdr.t_rx_ns, msg_.data(),
				 msg_.size());
	if (ret < 0)
		fail(ret);
	else
		messages_++;
	return ret >= 0;
}

void RunRecording::blankFrame(uint64_t t_ns)
{
	if (!open_ || blank_ch_ <= 0)
		return;
	const int ret = w_.write((uint16_t)blank_ch_, t_ns, t_ns, nullptr, 0);
	if (ret < 0)
		fail(ret);
	else
		messages_++;
}

void RunRecording::tick(uint64_t now_ns)
{
	if (!open_ || now_ns < next_flush_ns_)
		return;
	const int ret = w_.flush(); // a power cut loses at most this second
	if (ret < 0)
		fail(ret);
	next_flush_ns_ = now_ns + BB_NS_PER_S;
}

int RunRecording::close()
{
	if (!open_)
		return 0;
	open_ = false;
	return w_.close();
}

} // namespace bb::live
