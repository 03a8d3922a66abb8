#pragma once
// An OpenGL context without a display, for offscreen rendering: EGL on Mesa's surfaceless
// platform (no X server, no environment variables; llvmpipe when there is no GPU). The context
// is made current on the calling thread by create().
// Not OSMesa: MuJoCo's GL loader takes EGL's entry points whenever libEGL is loaded, and then
// fails fatally on an OSMesa context.

#include <memory>

#include "firmware_like/status.hpp"

namespace ace::sim {

class OffscreenGl {
 public:
  OffscreenGl();
  ~OffscreenGl();
  OffscreenGl(const OffscreenGl&) = delete;
  OffscreenGl& operator=(const OffscreenGl&) = delete;

  Status create(int width, int height);
  Status make_current() noexcept;
  const char* backend() const noexcept;  // "egl" or "none"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ace::sim
