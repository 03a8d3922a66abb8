#include "hal/sim/offscreen_gl.hpp"

#include <string>

#ifdef ACE_HAVE_MUJOCO
#include <EGL/egl.h>
#include <EGL/eglext.h>
#endif

namespace ace::sim {

#ifdef ACE_HAVE_MUJOCO

struct OffscreenGl::Impl {
  const char* backend = "none";
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLSurface surface = EGL_NO_SURFACE;
  EGLContext context = EGL_NO_CONTEXT;
  int width = 0;
  int height = 0;

  ~Impl() {
    if (display != EGL_NO_DISPLAY) {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
      if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
      eglTerminate(display);
    }
  }

  std::string try_egl() {
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_display == nullptr) return "no eglGetPlatformDisplayEXT";
    display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) return "no surfaceless display";
    EGLint major = 0, minor = 0;
    if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
      display = EGL_NO_DISPLAY;
      return "eglInitialize failed";
    }
    const EGLint attributes[] = {EGL_SURFACE_TYPE,
                                 EGL_PBUFFER_BIT,
                                 EGL_RENDERABLE_TYPE,
                                 EGL_OPENGL_BIT,
                                 EGL_RED_SIZE,
                                 8,
                                 EGL_GREEN_SIZE,
                                 8,
                                 EGL_BLUE_SIZE,
                                 8,
                                 EGL_ALPHA_SIZE,
                                 8,
                                 EGL_DEPTH_SIZE,
                                 24,
                                 EGL_STENCIL_SIZE,
                                 8,
                                 EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (eglChooseConfig(display, attributes, &config, 1, &count) != EGL_TRUE || count < 1) {
      return "no RGBA8 + depth pbuffer config";
    }
    const EGLint pbuffer[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, pbuffer);
    if (surface == EGL_NO_SURFACE) return "eglCreatePbufferSurface failed";
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) return "no desktop OpenGL API";
    context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
    if (context == EGL_NO_CONTEXT) return "eglCreateContext failed";
    if (eglMakeCurrent(display, surface, surface, context) != EGL_TRUE)
      return "eglMakeCurrent failed";
    backend = "egl";
    return "";
  }
};

OffscreenGl::OffscreenGl() = default;
OffscreenGl::~OffscreenGl() = default;

Status OffscreenGl::create(int width, int height) {
  auto impl = std::make_unique<Impl>();
  impl->width = width;
  impl->height = height;
  if (const std::string why = impl->try_egl(); !why.empty()) {
    return Status::error("offscreen GL: EGL surfaceless: " + why +
                         " (needs Mesa's EGL: libegl-mesa0, libgl1-mesa-dri)");
  }
  impl_ = std::move(impl);
  return Status::ok();
}

Status OffscreenGl::make_current() noexcept {
  if (!impl_) return Status::error("offscreen GL: not created");
  const bool ok =
      eglMakeCurrent(impl_->display, impl_->surface, impl_->surface, impl_->context) == EGL_TRUE;
  return ok ? Status::ok() : Status::error("offscreen GL: cannot make the context current");
}

const char* OffscreenGl::backend() const noexcept {
  return impl_ ? impl_->backend : "none";
}

#else

struct OffscreenGl::Impl {};
OffscreenGl::OffscreenGl() = default;
OffscreenGl::~OffscreenGl() = default;
Status OffscreenGl::create(int, int) {
  return Status::error("offscreen GL: this build has no EGL (host builds only)");
}
Status OffscreenGl::make_current() noexcept {
  return Status::error("offscreen GL: not available");
}
const char* OffscreenGl::backend() const noexcept {
  return "none";
}

#endif

}  // namespace ace::sim
