// SPDX-License-Identifier: MIT
// The IMU on I2C: the bus (i2c-dev, or a model in tests) and the chip
// driver, read on the dithered schedule of imu_polling.h. Each FIFO burst
// is one reading of the raw bytes; the driver retries and re-initialises
// the chip itself (a state change is noted), the lifecycle retries opening.
#include <bb/live/backends.h>
#include <bb/live/imu_polling.h>

#include <bb/err.h>
#include <bb/imu.h>

#include <cerrno>
#include <memory>
#include <vector>

namespace bb::live {

namespace {

class ImuBackend : public Backend
{
public:
	ImuBackend(const ImuConfig &c, const bb_imu_chip *chip, OpenImuBus open_bus)
		: path_("/dev/i2c-" + std::to_string(c.i2c_bus)), address_((uint8_t)c.address), chip_(chip),
		  params_(imuParamsFromConfig(c)), open_bus_(std::move(open_bus)), samples_(BB_IMU_MAX_BURST_SAMPLES),
		  burst_(std::make_unique<bb_imu_burst>())
	{
	}
	~ImuBackend() override { close(); }

	std::string describe() const override { return path_; }

	int open(uint64_t now_ns, std::string *why) override
	{
		bus_ = bb_i2c_bus{};
		int ret = open_bus_ ? open_bus_(path_, &bus_) : bb_i2c_dev_open(path_.c_str(), &bus_);
		if (ret < 0) {
			*why = bb_strerror(ret);
			return ret;
		}
		ret = bb_imu_open(&imu_, &bus_, address_, chip_, &params_);
		if (ret < 0) {
			// The bus is open: close it, or every retry leaks a descriptor.
			imu_ = nullptr;
			bb_i2c_bus_close(&bus_);
			*why = std::string("the configured ODR or ranges are not the chip's: ") + bb_strerror(ret);
			return ret;
		}
		bus_open_ = true;
		next_ns_ = now_ns;
		last_state_ = -1;
		return 0;
	}

	int fd() const override { return -1; }
	uint64_t due(uint64_t) const override { return imu_ ? next_ns_ : UINT64_MAX; }

	int read(uint64_t now_ns, const Sink &sink, std::string *note) override
	{
		if (now_ns < next_ns_)
			return 0;
		const int n = bb_imu_poll(imu_, now_ns, samples_.data(), samples_.size(), burst_.get());
		if (n < 0)
			errors_++;
		else
			samples_read_ += (uint64_t)n;
		const int state = (int)bb_imu_get_state(imu_);
		if (state != last_state_) {
			if (last_state_ >= 0 || state != (int)BB_IMU_OK) {
				const char *why = bb_imu_get_last_error(imu_);
				*note = std::string(bb_imu_state_name((bb_imu_state)state)) +
					(why && *why ? std::string(": ") + why : std::string());
			}
			last_state_ = state;
		}
		next_ns_ = schedule_.next(imu_, now_ns);
		if (!burst_->len)
			return 0;
		Reading r;
		r.kind = ingest::InputKind::kImu;
		r.t_ns = burst_->t_read_ns;
		r.data = burst_->bytes;
		r.len = burst_->len;
		const int ret = sink(r);
		return ret < 0 ? ret : 1;
	}

	void close() override
	{
		if (imu_) {
			samples_lost_ = bb_imu_get_counters(imu_)->samples_lost;
			state_ = bb_imu_state_name(bb_imu_get_state(imu_));
		}
		bb_imu_close(imu_);
		imu_ = nullptr;
		if (bus_open_)
			bb_i2c_bus_close(&bus_);
		bus_open_ = false;
	}

	void stats(SourceStats *s) const override
	{
		s->samples = samples_read_;
		s->errors = errors_;
		s->samples_lost = imu_ ? bb_imu_get_counters(imu_)->samples_lost : samples_lost_;
		s->state = imu_ ? bb_imu_state_name(bb_imu_get_state(imu_)) : state_;
	}

private:
	std::string path_;
	uint8_t address_;
	const bb_imu_chip *chip_;
	bb_imu_params params_;
	OpenImuBus open_bus_;
	bb_i2c_bus bus_{};
	bool bus_open_ = false;
	bb_imu *imu_ = nullptr;
	uint64_t next_ns_ = 0;
	ImuPollSchedule schedule_;
	int last_state_ = -1;
	uint64_t samples_read_ = 0, errors_ = 0, samples_lost_ = 0;
	std::string state_;
	std::vector<bb_imu_sample> samples_;
	std::unique_ptr<bb_imu_burst> burst_;
};

} // namespace

std::unique_ptr<Backend> makeImuBackend(const ImuConfig &c, OpenImuBus open_bus)
{
	const bb_imu_chip *chip = bb_imu_chip_find(enumName(c.chip));
	if (!chip)
		return nullptr;
	return std::make_unique<ImuBackend>(c, chip, std::move(open_bus));
}

} // namespace bb::live
