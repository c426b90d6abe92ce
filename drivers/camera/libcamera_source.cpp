// SPDX-License-Identifier: MIT
// The libcamera back end behind bb/libcamera_capture.h.
//
// This file is C++ (the only one under drivers/) because libcamera is a C++
// API: CameraManager, Camera, Request and FrameBufferAllocator have no C
// binding. Everything it exports is extern "C", so the rest of the driver
// layer and its callers stay C.
//
// Flow: CameraManager::start -> get(id) -> acquire -> generateConfiguration
// (VideoRecording or Viewfinder) -> validate -> configure ->
// FrameBufferAllocator::allocate -> one Request per buffer -> start ->
// requestCompleted (libcamera's thread) pushes onto a queue and signals an
// eventfd -> bb_libcamera_dequeue (capture thread) pops -> release requeues.
#include <bb/libcamera_capture.h>

#include <libcamera/libcamera.h>

#include <algorithm>
#include <cerrno>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

namespace {

using namespace libcamera;

// libcamera refuses a second CameraManager in one process, so every user
// shares one, started on first use.
std::mutex g_manager_lock;
std::weak_ptr<CameraManager> g_manager;

int sharedManager(std::shared_ptr<CameraManager> *out)
{
	std::lock_guard<std::mutex> lock(g_manager_lock);
	std::shared_ptr<CameraManager> cm = g_manager.lock();
	if (!cm) {
		cm = std::shared_ptr<CameraManager>(new CameraManager(), [](CameraManager *m) {
			m->stop();
			delete m;
		});
		const int ret = cm->start();
		if (ret < 0)
			return ret;
		g_manager = cm;
	}
	*out = std::move(cm);
	return 0;
}

uint64_t clockNs(clockid_t id)
{
	struct timespec ts;
	clock_gettime(id, &ts);
	return (uint64_t)ts.tv_sec * 1000000000ull + (uint64_t)ts.tv_nsec;
}

uint64_t absDiff(uint64_t a, uint64_t b)
{
	return a > b ? a - b : b - a;
}

void copyStr(char *dst, size_t n, const std::string &s)
{
	const size_t len = std::min(n - 1, s.size());
	std::memcpy(dst, s.data(), len);
	dst[len] = '\0';
}

struct Mapping {
	void *addr = nullptr;
	size_t length = 0;
};

} // namespace

struct bb_libcamera {
	std::shared_ptr<CameraManager> cm;
	std::shared_ptr<Camera> camera;
	bool acquired = false;
	bool started = false;
	std::unique_ptr<CameraConfiguration> config;
	Stream *stream = nullptr;
	std::unique_ptr<FrameBufferAllocator> allocator;
	std::vector<std::unique_ptr<Request>> requests;
	std::vector<std::vector<Mapping>> maps;   // per buffer, per distinct fd
	std::vector<uint8_t> held;
	bb_libcamera_config cfg{};
	uint32_t width = 0, height = 0, stride = 0, fourcc = 0;
	int efd = -1;

	std::mutex lock; // guards done and disconnected (libcamera's thread writes)
	std::deque<Request *> done;
	bool disconnected = false;

	bool have_seq = false;
	unsigned int last_seq = 0;
	struct bb_libcamera_counters counters{};
	std::string err;

	void fail(const char *fmt, ...) __attribute__((format(printf, 2, 3)))
	{
		char buf[256];
		va_list ap;
		va_start(ap, fmt);
		vsnprintf(buf, sizeof(buf), fmt, ap);
		va_end(ap);
		err = buf;
	}

	void onComplete(Request *r)
	{
		if (r->status() == Request::RequestCancelled)
			return; // stop() cancels what is queued
		{
			std::lock_guard<std::mutex> l(lock);
			done.push_back(r);
		}
		const uint64_t one = 1;
		(void)!write(efd, &one, sizeof(one));
	}

	void onDisconnect()
	{
		{
			std::lock_guard<std::mutex> l(lock);
			disconnected = true;
		}
		const uint64_t one = 1;
		(void)!write(efd, &one, sizeof(one));
	}
};

extern "C" {

int bb_libcamera_list(struct bb_libcamera_info *out, size_t max)
{
	if (!out && max)
		return -EINVAL;
	std::shared_ptr<CameraManager> cm;
	int ret = sharedManager(&cm);
	if (ret < 0)
		return ret;
	const std::vector<std::shared_ptr<Camera>> cams = cm->cameras();
	for (size_t i = 0; i < cams.size() && i < max; i++) {
		copyStr(out[i].id, sizeof(out[i].id), cams[i]->id());
		const auto model = cams[i]->properties().get(properties::Model);
		copyStr(out[i].model, sizeof(out[i].model), model ? *model : std::string());
	}
	return (int)cams.size();
}

static int setError(char *err, size_t len, const std::string &msg)
{
	if (err && len)
		copyStr(err, len, msg);
	return 0;
}

static int mapBuffers(bb_libcamera *c)
{
	const auto &buffers = c->allocator->buffers(c->stream);
	c->maps.resize(buffers.size());
	for (size_t i = 0; i < buffers.size(); i++) {
		// Planes of one buffer often share a dmabuf at different offsets:
		// map each fd once, long enough for all its planes.
		std::map<int, size_t> lengths;
		for (const FrameBuffer::Plane &p : buffers[i]->planes())
			lengths[p.fd.get()] = std::max(lengths[p.fd.get()], (size_t)p.offset + p.length);
		for (const auto &[fd, length] : lengths) {
			void *addr = mmap(nullptr, length, PROT_READ, MAP_SHARED, fd, 0);
			if (addr == MAP_FAILED) {
				const int ret = -errno;
				c->fail("mmap buffer %zu: %s", i, strerror(-ret));
				return ret;
			}
			c->maps[i].push_back({addr, length});
		}
	}
	return 0;
}

static void freeAll(bb_libcamera *c)
{
	if (c->started)
		c->camera->stop();
	c->started = false;
	if (c->camera)
		c->camera->requestCompleted.disconnect(c);
	if (c->camera)
		c->camera->disconnected.disconnect(c);
	for (auto &per : c->maps)
		for (const Mapping &m : per)
			munmap(m.addr, m.length);
	c->maps.clear();
	c->requests.clear();
	if (c->allocator && c->stream)
		c->allocator->free(c->stream);
	c->allocator.reset();
	c->config.reset();
	if (c->acquired)
		c->camera->release();
	c->acquired = false;
	c->camera.reset();
	if (c->efd >= 0)
		close(c->efd);
	c->efd = -1;
}

static int configure(bb_libcamera *c)
{
	const StreamRole role = c->cfg.viewfinder ? StreamRole::Viewfinder : StreamRole::VideoRecording;
	c->config = c->camera->generateConfiguration({role});
	if (!c->config || c->config->size() != 1) {
		c->fail("camera %s cannot produce a %s stream", c->camera->id().c_str(),
			c->cfg.viewfinder ? "viewfinder" : "video recording");
		return -EINVAL;
	}
	StreamConfiguration &sc = c->config->at(0);
	const PixelFormat want = c->cfg.fourcc == BB_CAMERA_FOURCC_NV12 ? formats::NV12 : formats::YUYV;
	sc.pixelFormat = want;
	sc.size = Size(c->cfg.width_px, c->cfg.height_px);
	sc.bufferCount = c->cfg.buffer_count ? c->cfg.buffer_count : 4;
	if (c->config->validate() == CameraConfiguration::Invalid) {
		c->fail("configuration %ux%u %s is invalid", c->cfg.width_px, c->cfg.height_px,
			want.toString().c_str());
		return -EINVAL;
	}
	if (sc.pixelFormat != want) {
		c->fail("pixel format %s is not offered (pipeline proposes %s)", want.toString().c_str(),
			sc.pixelFormat.toString().c_str());
		return -ENOMSG;
	}
	int ret = c->camera->configure(c->config.get());
	if (ret < 0) {
		c->fail("configure: %s", strerror(-ret));
		return ret;
	}
	c->stream = sc.stream();
	c->width = sc.size.width;
	c->height = sc.size.height;
	c->stride = sc.stride;
	c->fourcc = c->cfg.fourcc;
	return 0;
}

static int makeRequests(bb_libcamera *c)
{
	c->allocator = std::make_unique<FrameBufferAllocator>(c->camera);
	int ret = c->allocator->allocate(c->stream);
	if (ret < 0) {
		c->fail("allocating buffers: %s", strerror(-ret));
		return ret;
	}
	const auto &buffers = c->allocator->buffers(c->stream);
	for (size_t i = 0; i < buffers.size(); i++) {
		std::unique_ptr<Request> r = c->camera->createRequest(i);
		if (!r) {
			c->fail("createRequest failed");
			return -ENOMEM;
		}
		ret = r->addBuffer(c->stream, buffers[i].get());
		if (ret < 0) {
			c->fail("addBuffer: %s", strerror(-ret));
			return ret;
		}
		c->requests.push_back(std::move(r));
	}
	c->held.assign(buffers.size(), 0);
	return mapBuffers(c);
}

int bb_libcamera_open(struct bb_libcamera **out, const char *id, const struct bb_libcamera_config *cfg,
		      char *err, size_t err_len)
{
	if (err && err_len)
		err[0] = '\0';
	if (!out || !cfg || !cfg->width_px || !cfg->height_px ||
	    (cfg->fourcc != BB_CAMERA_FOURCC_YUYV && cfg->fourcc != BB_CAMERA_FOURCC_NV12)) {
		setError(err, err_len, "libcamera: bad arguments (size 0, or format not YUYV/NV12)");
		return -EINVAL;
	}
	*out = nullptr;
	auto c = std::make_unique<bb_libcamera>();
	c->cfg = *cfg;
	int ret = sharedManager(&c->cm);
	if (ret < 0) {
		setError(err, err_len, std::string("libcamera: camera manager failed to start: ") + strerror(-ret));
		return ret;
	}
	const std::string want = id ? id : "";
	if (want.empty()) {
		const auto cams = c->cm->cameras();
		if (!cams.empty())
			c->camera = cams[0];
	} else {
		c->camera = c->cm->get(want);
	}
	if (!c->camera) {
		const size_t n = c->cm->cameras().size();
		setError(err, err_len,
			 want.empty() ? std::string("libcamera: no cameras found")
				      : "libcamera: no camera \"" + want + "\" (" + std::to_string(n) +
						" camera(s) present; `bridgebox probe` lists them)");
		return -ENODEV;
	}
	c->efd = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK | EFD_SEMAPHORE);
	if (c->efd < 0) {
		ret = -errno;
		setError(err, err_len, "libcamera: eventfd failed");
		freeAll(c.get());
		return ret;
	}
	ret = c->camera->acquire();
	if (ret < 0) {
		setError(err, err_len, "libcamera: camera " + c->camera->id() + " is in use");
		freeAll(c.get());
		return -EBUSY;
	}
	c->acquired = true;
	ret = configure(c.get());
	if (ret == 0)
		ret = makeRequests(c.get());
	if (ret < 0) {
		setError(err, err_len, "libcamera: " + c->camera->id() + ": " + c->err);
		freeAll(c.get());
		return ret;
	}
	c->camera->requestCompleted.connect(c.get(), &bb_libcamera::onComplete);
	c->camera->disconnected.connect(c.get(), &bb_libcamera::onDisconnect);
	*out = c.release();
	return 0;
}

void bb_libcamera_format(const struct bb_libcamera *c, uint32_t *width_px, uint32_t *height_px, uint32_t *stride,
			 uint32_t *fourcc)
{
	if (width_px)
		*width_px = c->width;
	if (height_px)
		*height_px = c->height;
	if (stride)
		*stride = c->stride;
	if (fourcc)
		*fourcc = c->fourcc;
}

int bb_libcamera_start(struct bb_libcamera *c)
{
	if (!c || c->started)
		return -EINVAL;
	ControlList controls(controls::controls);
	if (c->cfg.fps_hz > 0) {
		const int64_t frame_us = (int64_t)(1e6 / c->cfg.fps_hz + 0.5);
		controls.set(controls::FrameDurationLimits, {frame_us, frame_us});
	}
	int ret = c->camera->start(&controls);
	if (ret < 0) {
		c->fail("start: %s", strerror(-ret));
		return ret;
	}
	c->started = true;
	c->have_seq = false;
	for (size_t i = 0; i < c->requests.size(); i++) {
		ret = c->camera->queueRequest(c->requests[i].get());
		if (ret < 0) {
			c->fail("queueRequest: %s", strerror(-ret));
			return ret;
		}
		c->held[i] = 0;
	}
	return 0;
}

int bb_libcamera_fd(const struct bb_libcamera *c)
{
	return c ? c->efd : -1;
}

// SensorTimestamp is documented as CLOCK_BOOTTIME but pipelines pass the
// V4L2 buffer time on, which is CLOCK_MONOTONIC. The two differ only by time
// spent suspended; take whichever the value is nearer to and flag a
// conversion as estimated.
static uint64_t toMonotonic(uint64_t ts, uint16_t *flags)
{
	const uint64_t mono = clockNs(CLOCK_MONOTONIC), boot = clockNs(CLOCK_BOOTTIME);
	if (boot - mono < 1000000ull || absDiff(ts, mono) <= absDiff(ts, boot))
		return ts;
	*flags |= BB_SAMPLE_TIME_EST;
	return ts - (boot - mono);
}

int bb_libcamera_dequeue(struct bb_libcamera *c, int timeout_ms, struct bb_camera_frame *out)
{
	if (!c || !out || !c->started)
		return -EINVAL;
	for (;;) {
		struct pollfd pfd = {c->efd, POLLIN, 0};
		const int n = poll(&pfd, 1, timeout_ms);
		if (n < 0 && errno != EINTR)
			return -errno;
		if (n <= 0)
			return -EAGAIN;
		uint64_t v;
		(void)!read(c->efd, &v, sizeof(v));
		Request *r = nullptr;
		{
			std::lock_guard<std::mutex> l(c->lock);
			if (c->disconnected) {
				c->fail("camera disconnected");
				return -ENODEV;
			}
			if (!c->done.empty()) {
				r = c->done.front();
				c->done.pop_front();
			}
		}
		if (!r)
			continue;
		const size_t index = (size_t)r->cookie();
		FrameBuffer *fb = r->buffers().begin()->second;
		const FrameMetadata &md = fb->metadata();
		if (r->status() != Request::RequestComplete || md.status != FrameMetadata::FrameSuccess) {
			c->counters.errors++;
			r->reuse(Request::ReuseBuffers);
			c->camera->queueRequest(r);
			timeout_ms = 0;
			continue;
		}
		if (c->have_seq && md.sequence > c->last_seq + 1)
			c->counters.drops += md.sequence - c->last_seq - 1;
		c->have_seq = true;
		c->last_seq = md.sequence;

		std::memset(out, 0, sizeof(*out));
		uint16_t flags = BB_SAMPLE_VALID;
		const auto sensor_ts = r->metadata().get(controls::SensorTimestamp);
		const auto exposure = r->metadata().get(controls::ExposureTime);
		uint64_t t_start = sensor_ts ? (uint64_t)*sensor_ts : md.timestamp;
		t_start = toMonotonic(t_start, &flags);
		const uint32_t exposure_us = exposure && *exposure > 0 ? (uint32_t)*exposure : 0;
		if (!sensor_ts)
			flags |= BB_SAMPLE_TIME_EST; // the buffer time: end of frame, not start of exposure
		out->frame.hdr.t_rx_ns = clockNs(CLOCK_MONOTONIC);
		out->frame.hdr.t_meas_ns = t_start + (uint64_t)exposure_us * 500ull;
		out->frame.hdr.seq = md.sequence;
		out->frame.hdr.source = c->cfg.source;
		out->frame.hdr.flags = flags;
		out->frame.width = c->width;
		out->frame.height = c->height;
		out->frame.stride = c->stride;
		out->frame.fourcc = c->fourcc;
		out->frame.sequence = md.sequence;
		out->frame.exposure_us = exposure_us;
		uint32_t bytes = 0;
		for (const FrameMetadata::Plane &p : md.planes())
			bytes += p.bytesused;
		out->frame.bytes = bytes;
		const auto &planes = fb->planes();
		out->frame.dmabuf_fd = planes[0].fd.get();
		out->frame.cpu = (const uint8_t *)c->maps[index][0].addr + planes[0].offset;
		if (c->fourcc == BB_CAMERA_FOURCC_NV12) {
			// One dmabuf with both planes (the usual case) or two.
			out->uv_stride = c->stride;
			if (planes.size() > 1 && planes[1].fd.get() == planes[0].fd.get())
				out->uv_offset = planes[1].offset - planes[0].offset;
			else
				out->uv_offset = c->stride * c->height; // contiguous per the format
		}
		out->t_exposure_start_ns = t_start;
		out->buffer_index = (uint32_t)index;
		c->held[index] = 1;
		c->counters.frames++;
		if (flags & BB_SAMPLE_TIME_EST)
			c->counters.time_estimated++;
		return (int)index;
	}
}

int bb_libcamera_release(struct bb_libcamera *c, uint32_t index)
{
	if (!c || index >= c->requests.size() || !c->held[index])
		return -EINVAL;
	c->held[index] = 0;
	if (!c->started)
		return 0;
	Request *r = c->requests[index].get();
	r->reuse(Request::ReuseBuffers);
	return c->camera->queueRequest(r);
}

void bb_libcamera_stop(struct bb_libcamera *c)
{
	if (!c || !c->started)
		return;
	c->camera->stop();
	c->started = false;
	std::lock_guard<std::mutex> l(c->lock);
	c->done.clear();
}

const struct bb_libcamera_counters *bb_libcamera_get_counters(const struct bb_libcamera *c)
{
	return &c->counters;
}

const char *bb_libcamera_error(const struct bb_libcamera *c)
{
	return c ? c->err.c_str() : "";
}

void bb_libcamera_close(struct bb_libcamera *c)
{
	if (!c)
		return;
	freeAll(c);
	delete c;
}

} // extern "C"
