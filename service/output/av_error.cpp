// SPDX-License-Identifier: MIT
#include "av_error.h"

extern "C" {
#include <libavutil/error.h>
}

#include <cerrno>

namespace bb::output::detail {

int errnoFromAv(int averr)
{
	if (averr >= 0)
		return 0;
	switch (averr) {
	case AVERROR_ENCODER_NOT_FOUND:
	case AVERROR_MUXER_NOT_FOUND:
	case AVERROR_PROTOCOL_NOT_FOUND:
		return -ENOSYS;
	case AVERROR_INVALIDDATA:
		return -EPROTO;
	case AVERROR_EOF:
		return -ENODATA;
	default:
		break;
	}
	// AVERROR(e) is -e on POSIX systems; FFmpeg's tags are large negative
	// numbers (FFERRTAG), far outside the errno range.
	if (averr > -4096)
		return averr;
	return -EIO;
}

std::string avMessage(const char *what, int averr)
{
	char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
	av_strerror(averr, buf, sizeof(buf));
	return std::string(what) + ": " + buf;
}

} // namespace bb::output::detail
