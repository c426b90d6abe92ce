// SPDX-License-Identifier: MIT
// FFmpeg error codes -> bridgebox's -errno convention (internal to bb_video).
#pragma once

#include <string>

namespace bb::output::detail {

// AVERROR(e) codes are -e already and pass through; FFmpeg's own tags map
// to the nearest errno: encoder/muxer not found -ENOSYS, invalid data
// -EPROTO, end of file -ENODATA, anything else -EIO.
int errnoFromAv(int averr);

// "WHAT: <FFmpeg's text for AVERR>".
std::string avMessage(const char *what, int averr);

} // namespace bb::output::detail
