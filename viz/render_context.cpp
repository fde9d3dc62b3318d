#include "viz/render_context.h"

#include "viz/egl_context.h"
#include "viz/osmesa_context.h"

namespace tactus::viz {

std::string RenderContext::version() const {
  const auto* v = gl().GetString(GL_VERSION);
  return v == nullptr ? "" : reinterpret_cast<const char*>(v);
}

const char* backend_name(Backend b) {
  return b == Backend::kEgl ? "egl" : "osmesa";
}

std::unique_ptr<RenderContext> make_headless_context(Backend backend, int width_px, int height_px) {
  if (backend == Backend::kEgl) return std::make_unique<EglContext>(width_px, height_px);
  return std::make_unique<OsMesaContext>(width_px, height_px);
}

}  // namespace tactus::viz
