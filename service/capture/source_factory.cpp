// SPDX-License-Identifier: MIT
#include <bb/capture/source_factory.h>

#include <bb/capture/replay_frame_source.h>
#include <bb/capture/v4l2_frame_source.h>
#ifdef BB_HAVE_LIBCAMERA
#include <bb/capture/libcamera_frame_source.h>
#endif

namespace bb::capture {

uint32_t fourccOf(PixelFormat f)
{
	switch (f) {
	case PixelFormat::kYuyv:
		return BB_CAMERA_FOURCC_YUYV;
	case PixelFormat::kNv12:
		return BB_CAMERA_FOURCC_NV12;
	case PixelFormat::kMjpeg:
		return BB_CAMERA_FOURCC_MJPG;
	}
	return 0;
}

std::unique_ptr<FrameSource> makeFrameSource(const CameraSensorConfig &c, uint16_t source, std::string *why)
{
	if (why)
		why->clear();
	switch (c.backend) {
	case CameraBackend::kNone:
		return nullptr;
	case CameraBackend::kReplay:
		return std::make_unique<ReplayFrameSource>(c.device, "", source);
	case CameraBackend::kV4l2: {
		bb_v4l2_config v{};
		v.width_px = (uint32_t)c.width_px;
		v.height_px = (uint32_t)c.height_px;
		v.fourcc = fourccOf(c.pixel_format);
		v.fps_hz = c.fps_hz;
		v.source = source;
		return std::make_unique<V4l2FrameSource>(c.device, v);
	}
	case CameraBackend::kLibcamera: {
#ifdef BB_HAVE_LIBCAMERA
		if (c.pixel_format == PixelFormat::kMjpeg) {
			if (why)
				*why = "sensors.camera: libcamera delivers yuyv or nv12, not mjpeg";
			return nullptr;
		}
		bb_libcamera_config l{};
		l.width_px = (uint32_t)c.width_px;
		l.height_px = (uint32_t)c.height_px;
		l.fourcc = fourccOf(c.pixel_format);
		l.fps_hz = c.fps_hz;
		l.source = source;
		return std::make_unique<LibcameraFrameSource>(c.device, l);
#else
		if (why)
			*why = "sensors.camera: this build has no libcamera back end (libcamera-dev was not found)";
		return nullptr;
#endif
	}
	}
	return nullptr;
}

} // namespace bb::capture
