// SPDX-License-Identifier: MIT
// The default struct bb_v4l2_io: the libc calls, translated to 0/-errno
// right after the call so nothing in between can overwrite errno.
#define _GNU_SOURCE
#include <bb/v4l2_capture.h>

#include <errno.h>
#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

static int io_open(void *ctx, const char *path, int flags)
{
	(void)ctx;
	int fd = open(path, flags);

	return fd < 0 ? -errno : fd;
}

static int io_close(void *ctx, int fd)
{
	(void)ctx;
	return close(fd) < 0 ? -errno : 0;
}

static int io_ioctl(void *ctx, int fd, unsigned long request, void *arg)
{
	(void)ctx;
	int ret;

	do
		ret = ioctl(fd, request, arg);
	while (ret < 0 && errno == EINTR);
	return ret < 0 ? -errno : ret;
}

static int io_mmap(void *ctx, int fd, size_t length, off_t offset, void **out)
{
	(void)ctx;
	void *p = mmap(NULL, length, PROT_READ | PROT_WRITE, MAP_SHARED, fd, offset);

	if (p == MAP_FAILED)
		return -errno;
	*out = p;
	return 0;
}

static int io_munmap(void *ctx, void *addr, size_t length)
{
	(void)ctx;
	return munmap(addr, length) < 0 ? -errno : 0;
}

static int io_poll(void *ctx, struct pollfd *fds, nfds_t nfds, int timeout_ms)
{
	(void)ctx;
	int ret = poll(fds, nfds, timeout_ms);

	/* A signal ends the wait early: report "nothing yet", the caller loops. */
	if (ret < 0 && errno == EINTR)
		return 0;
	return ret < 0 ? -errno : ret;
}

static uint64_t io_clock_ns(void *ctx, clockid_t clock)
{
	(void)ctx;
	struct timespec ts;

	clock_gettime(clock, &ts);
	return (uint64_t)ts.tv_sec * 1000000000ull + (uint64_t)ts.tv_nsec;
}

static const struct bb_v4l2_io default_io = {
	.open = io_open,
	.close = io_close,
	.ioctl = io_ioctl,
	.mmap = io_mmap,
	.munmap = io_munmap,
	.poll = io_poll,
	.clock_ns = io_clock_ns,
	.ctx = NULL,
};

const struct bb_v4l2_io *bb_v4l2_io_default(void)
{
	return &default_io;
}

const char *bb_camera_fourcc_str(uint32_t fourcc, char *buf)
{
	for (int i = 0; i < 4; i++) {
		char c = (char)((fourcc >> (8 * i)) & 0xff);

		buf[i] = c >= 0x20 && c < 0x7f ? c : '?';
	}
	buf[4] = '\0';
	return buf;
}
