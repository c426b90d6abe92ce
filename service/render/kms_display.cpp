// SPDX-License-Identifier: MIT
// Full screen on a DRM/KMS connector, the kmscube way: a GBM surface in the
// connector's preferred mode, an EGL window surface on the GBM platform,
// and each finished frame put on the CRTC with drmModeSetCrtc (the first)
// or drmModePageFlip (the rest). No X and no Wayland: the box has no
// desktop, and going straight to KMS saves a compositor's copy and latency.
#include "bb/render/display.h"

#include "bb/render/overlay_renderer.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <gbm.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>
#include <vector>

namespace bb::render {

namespace {

constexpr int kFlipTimeoutMs = 100; // several frames at any refresh rate

std::string connectorName(const drmModeConnector *c)
{
	const char *type = drmModeGetConnectorTypeName(c->connector_type);
	return std::string(type ? type : "Unknown") + "-" + std::to_string(c->connector_type_id);
}

std::vector<std::string> listCards(const std::string &dri_dir)
{
	std::vector<std::string> cards;
	DIR *d = opendir(dri_dir.c_str());
	if (!d)
		return cards;
	while (const dirent *e = readdir(d))
		if (std::strncmp(e->d_name, "card", 4) == 0)
			cards.push_back(dri_dir + "/" + e->d_name);
	closedir(d);
	std::sort(cards.begin(), cards.end());
	return cards;
}

// The preferred mode, else the largest.
drmModeModeInfo pickMode(const drmModeConnector *c)
{
	const drmModeModeInfo *best = &c->modes[0];
	for (int i = 0; i < c->count_modes; i++) {
		const drmModeModeInfo &m = c->modes[i];
		if (m.type & DRM_MODE_TYPE_PREFERRED)
			return m;
		if (m.hdisplay * m.vdisplay > best->hdisplay * best->vdisplay)
			best = &m;
	}
	return *best;
}

// A CRTC that can drive the connector: its current one, else the first an
// encoder of it can reach.
uint32_t pickCrtc(int fd, const drmModeRes *res, const drmModeConnector *c)
{
	if (c->encoder_id) {
		if (drmModeEncoder *e = drmModeGetEncoder(fd, c->encoder_id)) {
			const uint32_t crtc = e->crtc_id;
			drmModeFreeEncoder(e);
			if (crtc)
				return crtc;
		}
	}
	for (int i = 0; i < c->count_encoders; i++) {
		drmModeEncoder *e = drmModeGetEncoder(fd, c->encoders[i]);
		if (!e)
			continue;
		const uint32_t possible = e->possible_crtcs;
		drmModeFreeEncoder(e);
		for (int k = 0; k < res->count_crtcs; k++)
			if (possible & (1u << k))
				return res->crtcs[k];
	}
	return 0;
}

struct Output {
	int fd = -1;
	std::string card, connector;
	uint32_t connector_id = 0, crtc_id = 0;
	drmModeModeInfo mode{};
};

// Walks the cards (on a Pi 4/5 card0 may be the render-only v3d, the
// display is vc4 on another) for a connected connector with a mode.
int openOutput(const std::string &want, const std::string &dri_dir, Output *out, std::string *why)
{
	const std::vector<std::string> cards = listCards(dri_dir);
	if (cards.empty()) {
		*why = "no " + dri_dir + "/card*";
		return -ENODEV;
	}
	std::string seen;
	int err = -ENODEV;
	for (const std::string &card : cards) {
		const int fd = open(card.c_str(), O_RDWR | O_CLOEXEC);
		if (fd < 0) {
			err = -errno;
			seen += (seen.empty() ? "" : "; ") + card + ": " + std::strerror(-err);
			continue;
		}
		drmModeRes *res = drmModeGetResources(fd);
		if (!res) { // a render-only GPU
			seen += (seen.empty() ? "" : "; ") + card + ": no KMS";
			close(fd);
			continue;
		}
		for (int i = 0; i < res->count_connectors && out->fd < 0; i++) {
			drmModeConnector *c = drmModeGetConnector(fd, res->connectors[i]);
			if (!c)
				continue;
			const std::string name = connectorName(c);
			const bool connected = c->connection == DRM_MODE_CONNECTED && c->count_modes > 0;
			if ((want.empty() || want == name) && connected) {
				out->crtc_id = pickCrtc(fd, res, c);
				if (out->crtc_id) {
					out->fd = fd;
					out->card = card;
					out->connector = name;
					out->connector_id = c->connector_id;
					out->mode = pickMode(c);
				} else {
					seen += (seen.empty() ? "" : "; ") + name + ": no free CRTC";
				}
			} else if (want.empty() || want == name) {
				seen += (seen.empty() ? "" : "; ") + name + ": disconnected";
			}
			drmModeFreeConnector(c);
		}
		drmModeFreeResources(res);
		if (out->fd >= 0)
			return 0;
		close(fd);
	}
	*why = (want.empty() ? std::string("no connected connector") : "connector " + want + " not usable") +
	       (seen.empty() ? "" : " (" + seen + ")");
	return err == -EACCES ? -EACCES : -ENODEV;
}

struct Fb {
	int fd;
	uint32_t id;
};

void destroyFb(gbm_bo *, void *data)
{
	Fb *fb = static_cast<Fb *>(data);
	if (fb->id)
		drmModeRmFB(fb->fd, fb->id);
	delete fb;
}

void flipDone(int, unsigned, unsigned, unsigned, void *data) { *static_cast<bool *>(data) = false; }

bool hasExtension(const char *list, const char *name)
{
	if (!list)
		return false;
	const size_t n = std::strlen(name);
	for (const char *p = list; (p = std::strstr(p, name)); p += n)
		if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0'))
			return true;
	return false;
}

} // namespace

int probeKms(const std::string &connector, KmsProbe *out, std::string *why, const std::string &dri_dir)
{
	Output o;
	std::string reason;
	const int ret = openOutput(connector, dri_dir, &o, &reason);
	if (why)
		*why = reason;
	if (ret < 0)
		return ret;
	if (out) {
		out->card = o.card;
		out->connector = o.connector;
		out->width_px = o.mode.hdisplay;
		out->height_px = o.mode.vdisplay;
		out->refresh_hz = int(o.mode.vrefresh);
	}
	close(o.fd);
	return 0;
}

struct KmsDisplay::Impl {
	Output out;
	drmModeCrtc *saved = nullptr;
	gbm_device *gbm = nullptr;
	gbm_surface *surface = nullptr;
	EGLDisplay dpy = EGL_NO_DISPLAY;
	EGLContext ctx = EGL_NO_CONTEXT;
	EGLSurface egl_surface = EGL_NO_SURFACE;
	gbm_bo *on_screen = nullptr;
	bool mode_set = false;

	~Impl();
	int initEgl(std::string *why);
	Fb *fbFor(gbm_bo *bo);
};

KmsDisplay::Impl::~Impl()
{
	if (saved) {
		// Give the console (or whatever was there) its picture back.
		drmModeSetCrtc(out.fd, saved->crtc_id, saved->buffer_id, saved->x, saved->y, &out.connector_id, 1,
			       &saved->mode);
		drmModeFreeCrtc(saved);
	}
	if (dpy != EGL_NO_DISPLAY) {
		eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
		if (egl_surface != EGL_NO_SURFACE)
			eglDestroySurface(dpy, egl_surface);
		if (ctx != EGL_NO_CONTEXT)
			eglDestroyContext(dpy, ctx);
	}
	if (on_screen)
		gbm_surface_release_buffer(surface, on_screen);
	if (surface)
		gbm_surface_destroy(surface);
	// The GBM display is ours alone (unlike the shared surfaceless one),
	// so terminating it touches no other context.
	if (dpy != EGL_NO_DISPLAY)
		eglTerminate(dpy);
	if (gbm)
		gbm_device_destroy(gbm);
	if (out.fd >= 0)
		close(out.fd);
}

int KmsDisplay::Impl::initEgl(std::string *why)
{
	const int w = out.mode.hdisplay, h = out.mode.vdisplay;
	gbm = gbm_create_device(out.fd);
	if (!gbm) {
		*why = out.card + ": gbm_create_device failed";
		return -ENODEV;
	}
	surface = gbm_surface_create(gbm, uint32_t(w), uint32_t(h), GBM_FORMAT_XRGB8888,
				     GBM_BO_USE_SCANOUT | GBM_BO_USE_RENDERING);
	if (!surface) {
		*why = "gbm_surface_create failed";
		return -ENODEV;
	}
	const char *client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
	auto getPlatformDisplay =
		reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
	if (getPlatformDisplay &&
	    (hasExtension(client, "EGL_KHR_platform_gbm") || hasExtension(client, "EGL_MESA_platform_gbm")))
		dpy = getPlatformDisplay(EGL_PLATFORM_GBM_KHR, gbm, nullptr);
	else
		dpy = eglGetDisplay(reinterpret_cast<EGLNativeDisplayType>(gbm));
	EGLint major = 0, minor = 0;
	if (dpy == EGL_NO_DISPLAY || !eglInitialize(dpy, &major, &minor) || !eglBindAPI(EGL_OPENGL_ES_API)) {
		dpy = EGL_NO_DISPLAY;
		*why = "no EGL display on GBM";
		return -ENODEV;
	}
	// The config whose native visual is the GBM surface's format: the
	// first ES 3 window config may well be ARGB or RGB565.
	const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_WINDOW_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT,
				  EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
	EGLint n = 0;
	if (!eglChooseConfig(dpy, attribs, nullptr, 0, &n) || n < 1) {
		*why = "no ES 3 window config";
		return -ENODEV;
	}
	std::vector<EGLConfig> configs(static_cast<size_t>(n));
	eglChooseConfig(dpy, attribs, configs.data(), n, &n);
	EGLConfig config = nullptr;
	for (EGLint i = 0; i < n && !config; i++) {
		EGLint id = 0;
		if (eglGetConfigAttrib(dpy, configs[size_t(i)], EGL_NATIVE_VISUAL_ID, &id) && id == GBM_FORMAT_XRGB8888)
			config = configs[size_t(i)];
	}
	if (!config) {
		*why = "no EGL config for XRGB8888";
		return -ENODEV;
	}
	const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
	ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, ctx_attribs);
	egl_surface = eglCreateWindowSurface(dpy, config, reinterpret_cast<EGLNativeWindowType>(surface), nullptr);
	if (ctx == EGL_NO_CONTEXT || egl_surface == EGL_NO_SURFACE ||
	    !eglMakeCurrent(dpy, egl_surface, egl_surface, ctx)) {
		*why = "EGL context/window surface on GBM failed";
		return -ENODEV;
	}
	return 0;
}

// A DRM framebuffer per GBM buffer, made once and kept as the buffer's
// user data (GBM recycles a handful of buffers).
Fb *KmsDisplay::Impl::fbFor(gbm_bo *bo)
{
	if (void *data = gbm_bo_get_user_data(bo))
		return static_cast<Fb *>(data);
	Fb *fb = new Fb{out.fd, 0};
	if (drmModeAddFB(out.fd, gbm_bo_get_width(bo), gbm_bo_get_height(bo), 24, 32, gbm_bo_get_stride(bo),
			 gbm_bo_get_handle(bo).u32, &fb->id) != 0) {
		delete fb;
		return nullptr;
	}
	gbm_bo_set_user_data(bo, fb, destroyFb);
	return fb;
}

KmsDisplay::KmsDisplay() : impl_(std::make_unique<Impl>()) {}
KmsDisplay::~KmsDisplay() = default;

int KmsDisplay::init(const std::string &connector, std::string *why, const std::string &dri_dir)
{
	impl_ = std::make_unique<Impl>();
	std::string reason;
	int ret = openOutput(connector, dri_dir, &impl_->out, &reason);
	if (ret == 0)
		ret = impl_->initEgl(&reason);
	if (ret == 0)
		impl_->saved = drmModeGetCrtc(impl_->out.fd, impl_->out.crtc_id);
	if (ret < 0) {
		if (why)
			*why = reason;
		impl_ = std::make_unique<Impl>();
	}
	return ret;
}

int KmsDisplay::makeCurrent()
{
	if (impl_->ctx == EGL_NO_CONTEXT)
		return -ENODEV;
	return eglMakeCurrent(impl_->dpy, impl_->egl_surface, impl_->egl_surface, impl_->ctx) ? 0 : -ENODEV;
}

int KmsDisplay::width() const { return impl_->out.mode.hdisplay; }
int KmsDisplay::height() const { return impl_->out.mode.vdisplay; }

int KmsDisplay::present(GLuint framebuffer, int width_px, int height_px)
{
	Impl &m = *impl_;
	if (m.ctx == EGL_NO_CONTEXT)
		return -ENODEV;
	int ret = makeCurrent();
	if (ret == 0)
		ret = blitLetterboxed(framebuffer, width_px, height_px, 0, width(), height());
	if (ret < 0)
		return ret;
	if (!eglSwapBuffers(m.dpy, m.egl_surface))
		return -EIO;
	gbm_bo *bo = gbm_surface_lock_front_buffer(m.surface);
	if (!bo)
		return -EIO;
	Fb *fb = m.fbFor(bo);
	if (!fb) {
		gbm_surface_release_buffer(m.surface, bo);
		return -EIO;
	}
	if (!m.mode_set) {
		if (drmModeSetCrtc(m.out.fd, m.out.crtc_id, fb->id, 0, 0, &m.out.connector_id, 1, &m.out.mode) != 0) {
			ret = -errno;
			gbm_surface_release_buffer(m.surface, bo);
			return ret;
		}
		m.mode_set = true;
	} else {
		bool waiting = true;
		if (drmModePageFlip(m.out.fd, m.out.crtc_id, fb->id, DRM_MODE_PAGE_FLIP_EVENT, &waiting) != 0) {
			ret = -errno;
			gbm_surface_release_buffer(m.surface, bo);
			return ret;
		}
		drmEventContext ev{};
		ev.version = 2;
		ev.page_flip_handler = flipDone;
		while (waiting) {
			pollfd p{m.out.fd, POLLIN, 0};
			const int n = poll(&p, 1, kFlipTimeoutMs);
			if (n < 0 && errno == EINTR)
				continue;
			if (n <= 0) {
				// The flip stays queued and will happen: the new buffer
				// is (about to be) on screen, so account it as such.
				ret = n == 0 ? -ETIMEDOUT : -errno;
				if (m.on_screen)
					gbm_surface_release_buffer(m.surface, m.on_screen);
				m.on_screen = bo;
				return ret;
			}
			drmHandleEvent(m.out.fd, &ev);
		}
	}
	// The previous buffer left the screen: GBM may render into it again.
	if (m.on_screen)
		gbm_surface_release_buffer(m.surface, m.on_screen);
	m.on_screen = bo;
	return 0;
}

std::string KmsDisplay::describe() const
{
	const Output &o = impl_->out;
	if (o.fd < 0)
		return "kms (not initialised)";
	return "kms " + o.card + " " + o.connector + " " + std::to_string(o.mode.hdisplay) + "x" +
	       std::to_string(o.mode.vdisplay) + "@" + std::to_string(o.mode.vrefresh);
}

} // namespace bb::render
