// A headless OpenGL context: Mesa's OSMesa rendering into memory, loaded at run time.
//
// The framebuffer is RGBA, 8 bits per channel, with a 24-bit depth buffer; row 0 is the
// bottom row (OpenGL's convention). The library is opened with dlopen, so a build without
// OSMesa installed still starts, and rendering fails with a message that says what to install.
// Mesa removed OSMesa in 25.1: an EGL surfaceless context will offer the same interface.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "viz/gl_api.h"

namespace tactus::viz {

inline constexpr const char* kOsMesaLibrary = "libOSMesa.so.8";

class OsMesaContext {
 public:
  // Opens `library`, creates a context and makes it current on a width × height buffer.
  // Throws RunError if the library, a function in it, or the context is missing.
  OsMesaContext(int width_px, int height_px, const std::string& library = kOsMesaLibrary);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  const GlApi& gl() const { return gl_; }
  int width_px() const { return width_px_; }
  int height_px() const { return height_px_; }
  // Makes this context current on this thread (the constructor already did).
  void make_current();
  // The pixels after gl().Finish(): width × height × 4 bytes, bottom row first.
  const uint8_t* rgba() const { return pixels_.data(); }
  // "4.5 (Compatibility Profile) Mesa 22.3.6", for messages and benchmark records.
  std::string version() const;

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
