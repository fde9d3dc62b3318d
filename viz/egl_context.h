// A headless OpenGL context on EGL's surfaceless platform (Mesa), loaded at run time: the
// back-end that replaces OSMesa, which Mesa removed in 25.1.
//
// It gives what OsMesaContext gives: a desktop OpenGL compatibility context (EGL_OPENGL_API,
// so draw.h's fixed-function calls work) and a width × height framebuffer, RGBA 8 bits per
// channel with a 24-bit depth buffer, row 0 the bottom row. The display is Mesa's surfaceless
// platform (EGL_MESA_platform_surfaceless); the context is made current without a surface
// (EGL_KHR_surfaceless_context) and draws into a framebuffer object of its own, which
// read_rgba() copies out with glReadPixels. On a machine without a GPU Mesa renders with
// llvmpipe, as OSMesa does.
//
// libEGL.so.1 (glvnd) is opened with dlopen and every GL entry point comes from
// eglGetProcAddress, so a build without EGL installed still starts, and rendering fails with a
// message that says what is missing and what to install. All contexts of a process share one
// EGL display, initialised once and kept for the process (never terminated).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "viz/render_context.h"

namespace tactus::viz {

inline constexpr const char* kEglLibrary = "libEGL.so.1";

class EglContext final : public RenderContext {
 public:
  // Opens `library`, creates a context and its framebuffer and makes it current on the calling
  // thread. Throws RunError if the library, a function in it, the surfaceless platform, the
  // context or the framebuffer is missing; what was made before the failure is released.
  EglContext(int width_px, int height_px, const std::string& library = kEglLibrary);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  const GlApi& gl() const override { return gl_; }
  int width_px() const override { return width_px_; }
  int height_px() const override { return height_px_; }
  // The constructor already made it current on the constructing thread.
  void make_current() override;
  // glReadPixels of the framebuffer object (which waits for the drawing to finish).
  const uint8_t* read_rgba() override;

 private:
  struct Api;  // the EGL and framebuffer-object entry points
  void release() noexcept;
  int width_px_, height_px_;
  void* library_ = nullptr;
  std::unique_ptr<Api> api_;
  void* display_ = nullptr;                            // EGLDisplay, set once initialised
  void* context_ = nullptr;                            // EGLContext
  unsigned framebuffer_ = 0, colour_ = 0, depth_ = 0;  // GL object names, 0 = none
  std::vector<uint8_t> pixels_;
  GlApi gl_;
};

}  // namespace tactus::viz
