// Where the renderer draws: one OpenGL context with a framebuffer of fixed size.
//
// Every back-end implements this interface, so one drawing code (draw.h, frame.h) serves them
// all: headless OSMesa (osmesa_context.h), headless EGL surfaceless (egl_context.h) and the
// GLFW window. A context is current on one thread at a time: the thread that calls
// make_current() before drawing.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "viz/gl_api.h"

namespace tactus::viz {

class RenderContext {
 public:
  virtual ~RenderContext() = default;
  virtual const GlApi& gl() const = 0;
  virtual int width_px() const = 0;
  virtual int height_px() const = 0;
  // Makes the context current on the calling thread; throws RunError if it cannot.
  virtual void make_current() = 0;
  // Finishes drawing and returns the frame: width × height × 4 bytes RGBA, bottom row first
  // (OpenGL's order), valid until the next call.
  virtual const uint8_t* read_rgba() = 0;
  // The GL version string, e.g. "4.5 (Compatibility Profile) Mesa 22.3.6".
  std::string version() const;
};

// The headless back-ends, by the name a schedule or `--backend` gives.
enum class Backend { kOsMesa, kEgl };
const char* backend_name(Backend b);

// A headless context of the given size; throws RunError naming the missing library or
// function and what to install.
std::unique_ptr<RenderContext> make_headless_context(Backend backend, int width_px, int height_px);

}  // namespace tactus::viz
