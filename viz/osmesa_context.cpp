#include "viz/osmesa_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include "components/kernel/error.h"

namespace tactus::viz {

namespace {

using CreateFn = decltype(&::OSMesaCreateContextExt);
using MakeCurrentFn = decltype(&::OSMesaMakeCurrent);
using DestroyFn = decltype(&::OSMesaDestroyContext);

template <class F>
F symbol(void* library, const char* name) {
  auto* f = reinterpret_cast<F>(dlsym(library, name));
  if (f == nullptr)
    throw RunError(std::string("OSMesa: ") + name + " not found in " + kOsMesaLibrary);
  return f;
}

}  // namespace

OsMesaContext::OsMesaContext(int width_px, int height_px, const std::string& library)
    : width_px_(width_px), height_px_(height_px) {
  if (width_px < 1 || height_px < 1 || width_px > 16384 || height_px > 16384)
    throw RunError("OSMesa: frame size " + std::to_string(width_px) + "x" +
                   std::to_string(height_px) + " is outside 1..16384");
  library_ = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library_ == nullptr)
    throw RunError("cannot load OSMesa (" + library + "): " + dlerror() +
                   "; headless frames need Debian's libosmesa6 (apt-get install libosmesa6)");
  try {
    auto create = symbol<CreateFn>(library_, "OSMesaCreateContextExt");
    make_current_ = reinterpret_cast<void*>(symbol<MakeCurrentFn>(library_, "OSMesaMakeCurrent"));
    context_ = create(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (context_ == nullptr) throw RunError("OSMesa: cannot create an RGBA context");
    pixels_.assign(static_cast<size_t>(width_px) * static_cast<size_t>(height_px) * 4, 0);
    make_current();
    gl_ = load_gl([this](const char* name) { return dlsym(library_, name); });
  } catch (...) {
    release();
    throw;
  }
}

OsMesaContext::~OsMesaContext() {
  release();
}

// The library stays loaded: Mesa's drivers do not support being unloaded and loaded again.
void OsMesaContext::release() {
  if (context_ != nullptr)
    symbol<DestroyFn>(library_, "OSMesaDestroyContext")(static_cast<OSMesaContext>(context_));
  context_ = nullptr;
}

void OsMesaContext::make_current() {
  auto* f = reinterpret_cast<MakeCurrentFn>(make_current_);
  if (!f(static_cast<OSMesaContext>(context_), pixels_.data(), GL_UNSIGNED_BYTE, width_px_,
         height_px_))
    throw RunError("OSMesa: cannot make the context current");
}

const uint8_t* OsMesaContext::read_rgba() {
  gl_.Finish();
  return pixels_.data();
}

}  // namespace tactus::viz
