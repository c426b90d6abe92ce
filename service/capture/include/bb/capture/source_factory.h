// SPDX-License-Identifier: MIT
// The FrameSource for sensors.camera of the configuration. It only
// constructs: devices are opened by the source's open().
#pragma once

#include <bb/capture/frame_source.h>
#include <bb/config/config_types.h>

#include <memory>
#include <string>

namespace bb::capture {

// backend v4l2 -> V4l2FrameSource(device), libcamera -> LibcameraFrameSource
// (device = camera id), replay -> ReplayFrameSource(device = recording path,
// first camera channel), none -> nullptr with *why empty. nullptr with *why
// set when the backend cannot be built (libcamera missing from this build,
// MJPEG asked of libcamera). source: the index copied into frame.hdr.source.
std::unique_ptr<FrameSource> makeFrameSource(const CameraSensorConfig &cfg, uint16_t source, std::string *why);

// The V4L2/DRM fourcc of a configured pixel format.
uint32_t fourccOf(PixelFormat f);

} // namespace bb::capture
