// A headless OpenGL context: Mesa's OSMesa rendering into memory, loaded at run time.
//
// The framebuffer is RGBA, 8 bits per channel, with a 24-bit depth buffer; row 0 is the
// bottom row (OpenGL's convention). The library is opened with dlopen, so a build without
// OSMesa installed still starts, and rendering fails with a message that says what to install.
// Mesa removed OSMesa in 25.1: the EGL surfaceless back-end (egl_context.h) replaces it there.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "viz/render_context.h"

namespace tactus::viz {

inline constexpr const char* kOsMesaLibrary = "libOSMesa.so.8";

class OsMesaContext final : public RenderContext {
 public:
  // Opens `library`, creates a context and makes it current on a width × height buffer.
  // Throws RunError if the library, a function in it, or the context is missing.
  OsMesaContext(int width_px, int height_px, const std::string& library = kOsMesaLibrary);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  const GlApi& gl() const override { return gl_; }
  int width_px() const override { return width_px_; }
  int height_px() const override { return height_px_; }
  // The constructor already made it current on the constructing thread.
  void make_current() override;
  // glFinish, then the buffer OSMesa renders into.
  const uint8_t* read_rgba() override;

 private:
  void release();
  int width_px_, height_px_;
  void* library_ = nullptr;
  void* context_ = nullptr;
  void* make_current_ = nullptr;  // OSMesaMakeCurrent
  std::vector<uint8_t> pixels_;
  GlApi gl_;
};

}  // namespace tactus::viz
