// SPDX-License-Identifier: MIT
// A UDP input (IEC 61162-450 style NMEA datagrams): every datagram that is
// queued is one reading. A socket that cannot be bound is retried like a
// device that is missing: the address may come up later (DHCP, a VLAN).
#include <bb/live/backends.h>

#include <bb/err.h>
#include <bb/udp.h>

#include <cerrno>
#include <vector>

namespace bb::live {

namespace {

class UdpBackend : public Backend
{
public:
	UdpBackend(const UdpInputConfig &c, uint16_t port) : c_(c), port_(port), buf_(65536) {}
	~UdpBackend() override { close(); }

	std::string describe() const override { return c_.bind_address + ":" + std::to_string(c_.port); }

	int open(uint64_t, std::string *why) override
	{
		const int ret = bb_udp_open(&u_, c_.bind_address.c_str(), (uint16_t)c_.port);
		if (ret < 0) {
			u_ = nullptr;
			*why = std::string("cannot bind: ") + bb_strerror(ret);
		}
		return ret;
	}

	int fd() const override { return u_ ? bb_udp_fd(u_) : -1; }
	uint64_t due(uint64_t) const override { return UINT64_MAX; }

	int read(uint64_t, const Sink &sink, std::string *) override
	{
		int count = 0, n;
		Reading r;
		r.kind = ingest::InputKind::kUdp;
		r.port = port_;
		while ((n = bb_udp_read(u_, buf_.data(), buf_.size(), &r.t_ns)) >= 0) {
			r.data = buf_.data();
			r.len = (size_t)n;
			const int ret = sink(r);
			if (ret < 0)
				return ret;
			count++;
		}
		return count;
	}

	void close() override
	{
		if (u_)
			bb_udp_close(u_);
		u_ = nullptr;
	}

private:
	UdpInputConfig c_;
	uint16_t port_;
	bb_udp *u_ = nullptr;
	std::vector<uint8_t> buf_;
};

} // namespace

std::unique_ptr<Backend> makeUdpBackend(const UdpInputConfig &c, uint16_t port)
{
	return std::make_unique<UdpBackend>(c, port);
}

} // namespace bb::live
