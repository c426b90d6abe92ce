// SPDX-License-Identifier: MIT
// A source that opens and never reads: a stand-in where a device is
// configured but nothing is to be read from it (and the lifecycle's tests).
#include <bb/live/backends.h>

namespace bb::live {

namespace {

class NullBackend : public Backend
{
public:
	explicit NullBackend(std::string what) : what_(std::move(what)) {}
	std::string describe() const override { return what_; }
	int open(uint64_t, std::string *) override { return 0; }
	int fd() const override { return -1; }
	uint64_t due(uint64_t) const override { return UINT64_MAX; }
	int read(uint64_t, const Sink &, std::string *) override { return 0; }
	void close() override {}

private:
	std::string what_;
};

} // namespace

std::unique_ptr<Backend> makeNullBackend(const std::string &what)
{
	return std::make_unique<NullBackend>(what);
}

} // namespace bb::live
