// SPDX-License-Identifier: MIT
#include "run_inputs.h"

#include "recorder.h"
#include "imu_polling.h"
#include "serial_input.h"

#include <bb/capture/source_factory.h>
#include <bb/config/config.h>
#include <bb/err.h>
#include <bb/i2c_bus.h>
#include <bb/imu.h>
#include <bb/time.h>
#include <bb/udp.h>

#include <cstring>
#include <poll.h>
#include <sstream>
#include <time.h>

namespace bb::app {

namespace {

void sleepNs(uint64_t ns)
{
	timespec ts{(time_t)(ns / BB_NS_PER_S), (long)(ns % BB_NS_PER_S)};
	nanosleep(&ts, nullptr);
}

} // namespace

RunInputs::RunInputs(const Config &cfg, const std::string &config_path, std::ostream &log)
	: cfg_(cfg), config_path_(config_path), log_(log)
{
	camera_configured_ = cfg.sensors.camera.backend == CameraBackend::kV4l2 ||
			     cfg.sensors.camera.backend == CameraBackend::kLibcamera;
}

RunInputs::~RunInputs()
{
	stop();
}

void RunInputs::start()
{
	for (size_t i = 0; i < cfg_.sensors.serial.size(); i++)
		threads_.emplace_back(&RunInputs::serialThread, this, i);
	for (size_t i = 0; i < cfg_.sensors.udp.size(); i++)
		threads_.emplace_back(&RunInputs::udpThread, this, i);
	if (cfg_.sensors.imu.enabled)
		threads_.emplace_back(&RunInputs::imuThread, this);
	if (camera_configured_)
		threads_.emplace_back(&RunInputs::cameraThread, this);
}

void RunInputs::stop()
{
	stop_ = true;
	not_full_.notify_all();
	for (std::thread &t : threads_)
		if (t.joinable())
			t.join();
	threads_.clear();
}

void RunInputs::push(InputItem &&item)
{
	std::unique_lock<std::mutex> l(m_);
	if (q_.size() >= kCapacity) {
		c_.producer_waits++;
		not_full_.wait(l, [&] { return q_.size() < kCapacity || stop_; });
	}
	q_.push_back(std::move(item));
	c_.items++;
	not_empty_.notify_one();
}

std::vector<InputItem> RunInputs::take(int timeout_ms)
{
	std::unique_lock<std::mutex> l(m_);
	not_empty_.wait_for(l, std::chrono::milliseconds(timeout_ms), [&] { return !q_.empty() || have_frame_; });
	std::vector<InputItem> out(std::make_move_iterator(q_.begin()), std::make_move_iterator(q_.end()));
	q_.clear();
	not_full_.notify_all();
	return out;
}

bool RunInputs::takeFrame(CameraFrameCopy *out)
{
	std::lock_guard<std::mutex> l(m_);
	if (!have_frame_)
		return false;
	std::swap(*out, frame_);
	out->frame.frame.cpu = out->pixels.data();
	have_frame_ = false;
	return true;
}

InputCounters RunInputs::counters()
{
	std::lock_guard<std::mutex> l(m_);
	return c_;
}

void RunInputs::serialThread(size_t port)
{
	const SerialPortConfig &c = cfg_.sensors.serial[port];
	std::ostringstream local;
	SerialInput in(c, resolveDevicePath(c.device, config_path_), BB_NS_PER_S);
	std::vector<uint8_t> buf(4096);
	while (!stop_) {
		const uint64_t now = bb_time_monotonic_ns();
		const int fd = in.prepare(now, local);
		if (fd >= 0) {
			pollfd p{fd, POLLIN, 0};
			poll(&p, 1, 100);
		} else {
			sleepNs(in.pacing() ? 5 * BB_NS_PER_MS : 100 * BB_NS_PER_MS);
		}
		uint64_t t_rx = 0;
		const int n = in.read(bb_time_monotonic_ns(), buf.data(), buf.size(), &t_rx, local);
		if (n > 0)
			push({ingest::InputKind::kSerial, (uint16_t)port, t_rx, std::vector<uint8_t>(buf.begin(), buf.begin() + n)});
		if (!local.str().empty()) {
			std::lock_guard<std::mutex> l(log_mutex_);
			log_ << local.str();
			local.str("");
		}
		if (in.finished())
			break; // a file source read to its end
	}
}

void RunInputs::udpThread(size_t port)
{
	const UdpInputConfig &c = cfg_.sensors.udp[port];
	bb_udp *u = nullptr;
	const int ret = bb_udp_open(&u, c.bind_address.c_str(), (uint16_t)c.port);
	if (ret < 0) {
		std::lock_guard<std::mutex> l(log_mutex_);
		log_ << "run: " << c.name << ": cannot bind " << c.bind_address << ":" << c.port << ": " << bb_strerror(ret)
		     << "\n";
		return;
	}
	std::vector<uint8_t> buf(65536);
	while (!stop_) {
		pollfd p{bb_udp_fd(u), POLLIN, 0};
		poll(&p, 1, 100);
		uint64_t t_rx;
		int n;
		while ((n = bb_udp_read(u, buf.data(), buf.size(), &t_rx)) >= 0)
			push({ingest::InputKind::kUdp, (uint16_t)port, t_rx, std::vector<uint8_t>(buf.begin(), buf.begin() + n)});
	}
	bb_udp_close(u);
}

void RunInputs::imuThread()
{
	const ImuConfig &c = cfg_.sensors.imu;
	const std::string path = "/dev/i2c-" + std::to_string(c.i2c_bus);
	const bb_imu_chip *chip = bb_imu_chip_find(enumName(c.chip));
	const bb_imu_params p = imuParamsFromConfig(c);
	bb_i2c_bus bus{};
	bb_imu *imu = nullptr;
	std::vector<bb_imu_sample> samples(BB_IMU_MAX_BURST_SAMPLES);
	auto burst = std::make_unique<bb_imu_burst>();
	ImuPollSchedule schedule(0x2545f4914f6cdd1dULL);
	bool warned = false;
	while (!stop_) {
		if (!imu) {
			if (!chip || bb_i2c_dev_open(path.c_str(), &bus) < 0 || bb_imu_open(&imu, &bus, (uint8_t)c.address, chip, &p) < 0) {
				if (!warned) {
					std::lock_guard<std::mutex> l(log_mutex_);
					log_ << "run: imu: cannot open " << path << " (retrying every second)\n";
					warned = true;
				}
				sleepNs(BB_NS_PER_S);
				continue;
			}
		}
		const uint64_t now = bb_time_monotonic_ns();
		bb_imu_poll(imu, now, samples.data(), samples.size(), burst.get());
		if (burst->len)
			push({ingest::InputKind::kImu, 0, burst->t_read_ns, std::vector<uint8_t>(burst->bytes, burst->bytes + burst->len)});
		const uint64_t next = schedule.next(imu, now);
		const uint64_t t = bb_time_monotonic_ns();
		if (next > t)
			sleepNs(next - t);
	}
	bb_imu_close(imu);
	if (imu || bus.ops)
		bb_i2c_bus_close(&bus);
}

void RunInputs::cameraThread()
{
	std::string why;
	std::unique_ptr<capture::FrameSource> src;
	while (!stop_) {
		if (!src) {
			src = capture::makeFrameSource(cfg_.sensors.camera, 0, &why);
			if (!src || src->open() < 0 || src->start() < 0) {
				{
					std::lock_guard<std::mutex> l(log_mutex_);
					log_ << "run: camera: cannot open " << cfg_.sensors.camera.device << ": "
					     << (src ? src->lastError() : why) << " (retrying every second)\n";
				}
				src.reset();
				sleepNs(BB_NS_PER_S);
				continue;
			}
		}
		if (src->state() == capture::SourceState::kLost) {
			src->recover(bb_time_monotonic_ns());
			sleepNs(50 * BB_NS_PER_MS);
			continue;
		}
		capture::Frame f;
		if (src->next(&f, 100) < 0)
			continue;
		CameraFrameCopy copy;
		copy.frame = f;
		const uint8_t *px = static_cast<const uint8_t *>(f.frame.cpu);
		copy.pixels.assign(px, px + f.frame.bytes);
		src->release(f);
		std::lock_guard<std::mutex> l(m_);
		c_.frames++;
		if (have_frame_)
			c_.frames_dropped++; // the pipeline is behind: shed the older frame
		frame_ = std::move(copy);
		have_frame_ = true;
		not_empty_.notify_one();
	}
	if (src)
		src->stop();
}

} // namespace bb::app
