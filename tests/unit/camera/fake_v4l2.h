// SPDX-License-Identifier: MIT
// A fake V4L2 capture device at the ioctl level, behind struct bb_v4l2_io:
// enough of videodev2 for the driver's whole life cycle, with knobs to make
// each step fail or to behave like a driver that picks its own size, and a
// log of every call so a test can check the exact sequence.
//
// Frames appear only when the test calls produce(); nothing blocks and no
// clock is read (mono_ns / real_ns are the test's).
#pragma once

#include <bb/v4l2_capture.h>

#include <linux/videodev2.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <map>
#include <string>
#include <vector>

namespace bb::test {

struct FakeSize {
	uint32_t w, h;
};

class FakeV4l2 {
public:
	// --- knobs ---
	std::string path = "/dev/video0";
	std::string card = "Fake Camera";
	uint32_t device_caps = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING;
	std::vector<uint32_t> formats = {V4L2_PIX_FMT_YUYV, V4L2_PIX_FMT_MJPEG};
	std::vector<FakeSize> sizes = {{640, 480}, {1280, 720}, {1920, 1080}};
	std::vector<uint32_t> fps = {30, 15}; // discrete intervals 1/fps
	bool parm_supported = true;
	int exposure_100us = 0;               // 0: no exposure control
	uint32_t max_buffers = 8;
	int fail_reqbufs = 0;                 // -errno
	int fail_querybuf_index = -1;
	int fail_mmap_index = -1;
	bool expbuf_supported = true;
	uint32_t ts_flags = V4L2_BUF_FLAG_TIMESTAMP_MONOTONIC | V4L2_BUF_FLAG_TSTAMP_SRC_EOF;
	bool gone = false;                    // unplugged: ioctls -ENODEV, open -ENOENT
	uint64_t mono_ns = 1000000000000ull;  // the test's clocks
	uint64_t real_ns = 1700000000000000000ull;

	// --- observed ---
	std::vector<std::string> log;         // one entry per call, e.g. "S_FMT", "mmap 2"
	int open_fds = 0;                     // device fds open
	int dmabuf_fds = 0;                   // exported fds not yet closed
	int mapped = 0;                       // buffers mapped
	v4l2_pix_format fmt{};
	v4l2_fract tpf{1, 30};
	bool streaming = false;

	struct Buf {
		std::vector<uint8_t> mem;
		v4l2_buffer b{};
	};
	std::vector<Buf> bufs;
	std::vector<std::vector<uint8_t>> graveyard; // memory of freed buffers, kept for stale mappings
	std::deque<uint32_t> queued, done;

	bb_v4l2_io io()
	{
		bb_v4l2_io io{};
		io.open = [](void *c, const char *p, int f) { return self(c)->doOpen(p, f); };
		io.close = [](void *c, int fd) { return self(c)->doClose(fd); };
		io.ioctl = [](void *c, int fd, unsigned long r, void *a) { return self(c)->doIoctl(fd, r, a); };
		io.mmap = [](void *c, int fd, size_t len, off_t off, void **out) {
			return self(c)->doMmap(fd, len, off, out);
		};
		io.munmap = [](void *c, void *a, size_t len) { return self(c)->doMunmap(a, len); };
		io.poll = [](void *c, struct pollfd *fds, nfds_t n, int t) { return self(c)->doPoll(fds, n, t); };
		io.clock_ns = [](void *c, clockid_t id) {
			return id == CLOCK_REALTIME ? self(c)->real_ns : self(c)->mono_ns;
		};
		io.ctx = this;
		return io;
	}

	// The device completes the oldest queued buffer with this sequence and
	// timestamp (ns, in whatever clock the test wants). Returns false if no
	// buffer is queued.
	bool produce(uint32_t sequence, uint64_t ts_ns, uint32_t extra_flags = 0)
	{
		if (queued.empty() || !streaming)
			return false;
		const uint32_t i = queued.front();
		queued.pop_front();
		Buf &b = bufs[i];
		b.b.sequence = sequence;
		b.b.timestamp.tv_sec = (time_t)(ts_ns / 1000000000ull);
		b.b.timestamp.tv_usec = (suseconds_t)(ts_ns % 1000000000ull / 1000);
		b.b.flags = ts_flags | extra_flags | V4L2_BUF_FLAG_DONE;
		b.b.bytesused = fmt.sizeimage;
		std::memset(b.mem.data(), (int)(sequence & 0xff), b.mem.size());
		done.push_back(i);
		return true;
	}

	void unplug()
	{
		gone = true;
	}
	void replug()
	{
		gone = false;
		streaming = false;
		queued.clear();
		done.clear();
	}

	// Calls in the log from index `from`, joined with ' ', without "poll"s.
	std::string calls(size_t from = 0) const
	{
		std::string s;
		for (size_t i = from; i < log.size(); i++) {
			if (log[i] == "poll")
				continue;
			s += (s.empty() ? "" : " ") + log[i];
		}
		return s;
	}

private:
	static constexpr int kDevFd = 3;
	static FakeV4l2 *self(void *c) { return static_cast<FakeV4l2 *>(c); }

	static std::string name(unsigned long r)
	{
		static const std::map<unsigned long, const char *> names = {
			{VIDIOC_QUERYCAP, "QUERYCAP"}, {VIDIOC_ENUM_FMT, "ENUM_FMT"},
			{VIDIOC_ENUM_FRAMESIZES, "ENUM_FRAMESIZES"}, {VIDIOC_ENUM_FRAMEINTERVALS, "ENUM_FRAMEINTERVALS"},
			{VIDIOC_S_FMT, "S_FMT"}, {VIDIOC_G_FMT, "G_FMT"}, {VIDIOC_S_PARM, "S_PARM"},
			{VIDIOC_G_PARM, "G_PARM"}, {VIDIOC_G_CTRL, "G_CTRL"}, {VIDIOC_REQBUFS, "REQBUFS"},
			{VIDIOC_QUERYBUF, "QUERYBUF"}, {VIDIOC_EXPBUF, "EXPBUF"}, {VIDIOC_QBUF, "QBUF"},
			{VIDIOC_DQBUF, "DQBUF"}, {VIDIOC_STREAMON, "STREAMON"}, {VIDIOC_STREAMOFF, "STREAMOFF"},
		};
		const auto it = names.find(r);
		return it == names.end() ? "ioctl?" : it->second;
	}

	int doOpen(const char *p, int)
	{
		log.push_back("open");
		if (gone || path != p)
			return -ENOENT;
		open_fds++;
		return kDevFd;
	}

	int doClose(int fd)
	{
		if (fd == kDevFd) {
			log.push_back("close");
			open_fds--;
			// Closing the owner frees the queue (vb2 does the same); memory
			// still mapped stays valid, like a kernel buffer with a mapping.
			streaming = false;
			queued.clear();
			done.clear();
			for (Buf &b : bufs)
				graveyard.push_back(std::move(b.mem));
			bufs.clear();
		} else if (fd >= 100) {
			dmabuf_fds--;
		} else {
			return -EBADF;
		}
		return 0;
	}

	uint32_t bytesPerLine(uint32_t fourcc, uint32_t w) const
	{
		return fourcc == V4L2_PIX_FMT_YUYV ? 2 * w : fourcc == V4L2_PIX_FMT_NV12 ? w : 0;
	}

	uint32_t sizeImage(uint32_t fourcc, uint32_t w, uint32_t h) const
	{
		return fourcc == V4L2_PIX_FMT_YUYV ? 2 * w * h : fourcc == V4L2_PIX_FMT_NV12 ? w * h * 3 / 2 : w * h;
	}

	int doIoctl(int fd, unsigned long r, void *arg)
	{
		const std::string n = name(r);
		if (r == VIDIOC_QBUF || r == VIDIOC_QUERYBUF)
			log.push_back(n + " " + std::to_string(static_cast<v4l2_buffer *>(arg)->index));
		else if (r == VIDIOC_EXPBUF)
			log.push_back(n + " " + std::to_string(static_cast<v4l2_exportbuffer *>(arg)->index));
		else
			log.push_back(n);
		if (fd != kDevFd)
			return -EBADF;
		if (gone)
			return -ENODEV;
		switch (r) {
		case VIDIOC_QUERYCAP: {
			auto *c = static_cast<v4l2_capability *>(arg);
			std::memset(c, 0, sizeof(*c));
			std::strcpy((char *)c->driver, "fake");
			std::strncpy((char *)c->card, card.c_str(), sizeof(c->card) - 1);
			std::strcpy((char *)c->bus_info, "platform:fake");
			c->capabilities = device_caps | V4L2_CAP_DEVICE_CAPS;
			c->device_caps = device_caps;
			return 0;
		}
		case VIDIOC_ENUM_FMT: {
			auto *d = static_cast<v4l2_fmtdesc *>(arg);
			if (d->type != V4L2_BUF_TYPE_VIDEO_CAPTURE || d->index >= formats.size())
				return -EINVAL;
			d->pixelformat = formats[d->index];
			d->flags = d->pixelformat == V4L2_PIX_FMT_MJPEG ? V4L2_FMT_FLAG_COMPRESSED : 0;
			std::snprintf((char *)d->description, sizeof(d->description), "fake %u", d->index);
			return 0;
		}
		case VIDIOC_ENUM_FRAMESIZES: {
			auto *s = static_cast<v4l2_frmsizeenum *>(arg);
			if (s->index >= sizes.size())
				return -EINVAL;
			s->type = V4L2_FRMSIZE_TYPE_DISCRETE;
			s->discrete.width = sizes[s->index].w;
			s->discrete.height = sizes[s->index].h;
			return 0;
		}
		case VIDIOC_ENUM_FRAMEINTERVALS: {
			auto *iv = static_cast<v4l2_frmivalenum *>(arg);
			if (iv->index >= fps.size())
				return -EINVAL;
			iv->type = V4L2_FRMIVAL_TYPE_DISCRETE;
			iv->discrete.numerator = 1;
			iv->discrete.denominator = fps[iv->index];
			return 0;
		}
		case VIDIOC_S_FMT: {
			if (!bufs.empty())
				return -EBUSY;
			auto *f = static_cast<v4l2_format *>(arg);
			v4l2_pix_format &p = f->fmt.pix;
			bool known = false;
			for (uint32_t x : formats)
				known |= x == p.pixelformat;
			if (!known)
				p.pixelformat = formats[0]; // drivers substitute, they do not fail
			// The nearest size by area, as uvcvideo does.
			FakeSize best = sizes[0];
			for (const FakeSize &s : sizes)
				if (std::labs((long)s.w * s.h - (long)p.width * p.height) <
				    std::labs((long)best.w * best.h - (long)p.width * p.height))
					best = s;
			p.width = best.w;
			p.height = best.h;
			p.field = V4L2_FIELD_NONE;
			p.bytesperline = bytesPerLine(p.pixelformat, p.width);
			p.sizeimage = sizeImage(p.pixelformat, p.width, p.height);
			fmt = p;
			return 0;
		}
		case VIDIOC_S_PARM:
		case VIDIOC_G_PARM: {
			if (!parm_supported)
				return -ENOTTY;
			auto *sp = static_cast<v4l2_streamparm *>(arg);
			if (r == VIDIOC_S_PARM) {
				// The nearest offered rate.
				const double want = (double)sp->parm.capture.timeperframe.denominator /
						    sp->parm.capture.timeperframe.numerator;
				uint32_t best = fps[0];
				for (uint32_t f : fps)
					if (std::abs(f - want) < std::abs(best - want))
						best = f;
				tpf = {1, best};
			}
			std::memset(&sp->parm, 0, sizeof(sp->parm));
			sp->parm.capture.capability = V4L2_CAP_TIMEPERFRAME;
			sp->parm.capture.timeperframe = tpf;
			return 0;
		}
		case VIDIOC_G_CTRL: {
			auto *c = static_cast<v4l2_control *>(arg);
			if (c->id != V4L2_CID_EXPOSURE_ABSOLUTE || !exposure_100us)
				return -EINVAL;
			c->value = exposure_100us;
			return 0;
		}
		case VIDIOC_REQBUFS: {
			auto *rb = static_cast<v4l2_requestbuffers *>(arg);
			if (rb->memory != V4L2_MEMORY_MMAP)
				return -EINVAL;
			if (rb->count == 0) {
				if (streaming)
					return -EBUSY;
				bufs.clear();
				return 0;
			}
			if (fail_reqbufs)
				return fail_reqbufs;
			rb->count = std::min(rb->count, max_buffers);
			bufs.assign(rb->count, Buf{});
			for (uint32_t i = 0; i < rb->count; i++) {
				bufs[i].mem.assign(fmt.sizeimage, 0);
				bufs[i].b.index = i;
				bufs[i].b.length = fmt.sizeimage;
				bufs[i].b.m.offset = i * 0x1000000u;
			}
			return 0;
		}
		case VIDIOC_QUERYBUF: {
			auto *b = static_cast<v4l2_buffer *>(arg);
			if (b->index >= bufs.size())
				return -EINVAL;
			if ((int)b->index == fail_querybuf_index)
				return -EIO;
			*b = bufs[b->index].b;
			return 0;
		}
		case VIDIOC_EXPBUF: {
			auto *e = static_cast<v4l2_exportbuffer *>(arg);
			if (!expbuf_supported)
				return -ENOTTY;
			if (e->index >= bufs.size())
				return -EINVAL;
			e->fd = 100 + (int)e->index;
			dmabuf_fds++;
			return 0;
		}
		case VIDIOC_QBUF: {
			auto *b = static_cast<v4l2_buffer *>(arg);
			if (b->index >= bufs.size())
				return -EINVAL;
			for (uint32_t q : queued)
				if (q == b->index)
					return -EINVAL;
			queued.push_back(b->index);
			return 0;
		}
		case VIDIOC_DQBUF: {
			auto *b = static_cast<v4l2_buffer *>(arg);
			if (done.empty())
				return -EAGAIN;
			const uint32_t i = done.front();
			done.pop_front();
			*b = bufs[i].b;
			return 0;
		}
		case VIDIOC_STREAMON:
			streaming = true;
			return 0;
		case VIDIOC_STREAMOFF:
			streaming = false;
			queued.clear();
			done.clear();
			return 0;
		}
		return -ENOTTY;
	}

	int doMmap(int fd, size_t len, off_t off, void **out)
	{
		const uint32_t i = (uint32_t)(off / 0x1000000);
		log.push_back("mmap " + std::to_string(i));
		if (fd != kDevFd || i >= bufs.size() || len != bufs[i].mem.size())
			return -EINVAL;
		if ((int)i == fail_mmap_index)
			return -ENOMEM;
		*out = bufs[i].mem.data();
		mapped++;
		return 0;
	}

	int doMunmap(void *, size_t)
	{
		log.push_back("munmap");
		mapped--;
		return 0;
	}

	int doPoll(struct pollfd *fds, nfds_t n, int)
	{
		log.push_back("poll");
		if (n != 1 || fds[0].fd != kDevFd)
			return -EINVAL;
		fds[0].revents = 0;
		if (gone)
			fds[0].revents = POLLERR | POLLHUP;
		else if (!done.empty())
			fds[0].revents = POLLIN;
		else if (streaming && queued.empty())
			fds[0].revents = POLLERR; // vb2: nothing queued
		return fds[0].revents ? 1 : 0;
	}
};

} // namespace bb::test
