#include "viz/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>

#include <cstdio>
#include <mutex>
#include <sstream>

#include "components/kernel/error.h"

namespace tactus::viz {

// clang-format off
#define TACTUS_EGL_FUNCTIONS(X)                                                                 \
  X(GetError) X(QueryString) X(Initialize) X(BindAPI) X(ChooseConfig)                          \
  X(CreateContext) X(DestroyContext) X(MakeCurrent) X(GetProcAddress)
// Framebuffer objects (OpenGL 3.0), resolved once the context is current.
#define TACTUS_FBO_FUNCTIONS(X)                                                                 \
  X(GenFramebuffers, PFNGLGENFRAMEBUFFERSPROC) X(BindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)    \
  X(DeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)                                           \
  X(GenRenderbuffers, PFNGLGENRENDERBUFFERSPROC) X(BindRenderbuffer, PFNGLBINDRENDERBUFFERPROC) \
  X(DeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)                                         \
  X(RenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC)                                         \
  X(FramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC)                                 \
  X(CheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)
// clang-format on

struct EglContext::Api {
#define TACTUS_EGL_MEMBER(name) decltype(&::egl##name) name = nullptr;
  TACTUS_EGL_FUNCTIONS(TACTUS_EGL_MEMBER)
#undef TACTUS_EGL_MEMBER
#define TACTUS_FBO_MEMBER(name, type) type name = nullptr;
  TACTUS_FBO_FUNCTIONS(TACTUS_FBO_MEMBER)
#undef TACTUS_FBO_MEMBER
};

namespace {

// The surfaceless display is initialised once and never terminated, like OSMesa's library:
// every context of the process shares it (eglInitialize does not count, so terminating it for
// one context would pull it from under the others), and Mesa's EGL driver then stays loaded,
// its process-lifetime allocations attributable (tests/lsan.supp).
std::mutex g_display_mutex;

template <class F>
F symbol(void* library, const std::string& library_name, const char* name) {
  auto* f = reinterpret_cast<F>(dlsym(library, name));
  if (f == nullptr) throw RunError(std::string("EGL: ") + name + " not found in " + library_name);
  return f;
}

// True if the space-separated `list` holds the word `name`.
bool has_extension(const char* list, const std::string& name) {
  if (list == nullptr) return false;
  std::istringstream words(list);
  for (std::string w; words >> w;)
    if (w == name) return true;
  return false;
}

std::string hex(unsigned code) {
  char s[16];
  std::snprintf(s, sizeof s, "0x%04X", code);
  return s;
}

}  // namespace

EglContext::EglContext(int width_px, int height_px, const std::string& library)
    : width_px_(width_px), height_px_(height_px) {
  if (width_px < 1 || height_px < 1 || width_px > 16384 || height_px > 16384)
    throw RunError("EGL: frame size " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                   " is outside 1..16384");
  library_ = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library_ == nullptr)
    throw RunError("cannot load EGL (" + library + "): " + dlerror() +
                   "; headless EGL frames need Debian's libegl1 and libegl-mesa0 (apt-get "
                   "install libegl1 libegl-mesa0)");
  try {
    api_ = std::make_unique<Api>();
    Api& a = *api_;
#define TACTUS_EGL_LOAD(name) a.name = symbol<decltype(a.name)>(library_, library, "egl" #name);
    TACTUS_EGL_FUNCTIONS(TACTUS_EGL_LOAD)
#undef TACTUS_EGL_LOAD
    const auto fail = [&a](const std::string& what) {
      return RunError("EGL: " + what + " (EGL error " + hex(a.GetError()) + ")");
    };

    // The platform: without a vendor library (Mesa's) glvnd lists no client extensions.
    if (!has_extension(a.QueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS),
                       "EGL_MESA_platform_surfaceless"))
      throw RunError("EGL: " + library +
                     " offers no surfaceless platform (EGL_MESA_platform_surfaceless); it comes "
                     "with Mesa's EGL driver (apt-get install libegl-mesa0)");
    auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        a.GetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_display == nullptr) throw RunError("EGL: eglGetPlatformDisplayEXT not found");
    EGLDisplay display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) throw fail("cannot open the surfaceless display");
    {
      const std::lock_guard lock(g_display_mutex);
      if (!a.Initialize(display, nullptr, nullptr))
        throw fail("cannot initialise the surfaceless display");
      display_ = display;
    }
    if (!has_extension(a.QueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
      throw RunError(
          "EGL: the display cannot make a context current without a surface "
          "(EGL_KHR_surfaceless_context is missing)");

    // A desktop OpenGL context; asking for no version gives the compatibility profile.
    if (!a.BindAPI(EGL_OPENGL_API)) throw fail("desktop OpenGL is not available");
    const EGLint config_attributes[] = {EGL_SURFACE_TYPE, 0,  // no surface: drawing goes to the FBO
                                        EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!a.ChooseConfig(display, config_attributes, &config, 1, &configs) || configs < 1)
      throw fail("no configuration renders desktop OpenGL");
    context_ = a.CreateContext(display, config, EGL_NO_CONTEXT, nullptr);
    if (context_ == EGL_NO_CONTEXT) {
      context_ = nullptr;
      throw fail("cannot create a desktop OpenGL context");
    }
    make_current();

    const auto resolve = [&a](const char* name) {
      return reinterpret_cast<void*>(a.GetProcAddress(name));
    };
    gl_ = load_gl(resolve);
#define TACTUS_FBO_LOAD(name, type)                     \
  a.name = reinterpret_cast<type>(resolve("gl" #name)); \
  if (a.name == nullptr) throw RunError("OpenGL entry point gl" #name " not found");
    TACTUS_FBO_FUNCTIONS(TACTUS_FBO_LOAD)
#undef TACTUS_FBO_LOAD

    // The framebuffer: colour and depth renderbuffers; it stays bound for drawing and reading.
    a.GenRenderbuffers(1, &colour_);
    a.BindRenderbuffer(GL_RENDERBUFFER, colour_);
    a.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width_px, height_px);
    a.GenRenderbuffers(1, &depth_);
    a.BindRenderbuffer(GL_RENDERBUFFER, depth_);
    a.RenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, width_px, height_px);
    a.GenFramebuffers(1, &framebuffer_);
    a.BindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    a.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
    a.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
    // A driver without framebuffer objects answers 0 through glvnd's stub.
    const GLenum status = a.CheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw RunError("EGL: the " + std::to_string(width_px) + "x" + std::to_string(height_px) +
                     " RGBA8 + depth-24 framebuffer object is incomplete (status " + hex(status) +
                     ", OpenGL " + version() + ")");
    pixels_.assign(static_cast<size_t>(width_px) * static_cast<size_t>(height_px) * 4, 0);
  } catch (...) {
    release();
    throw;
  }
}

EglContext::~EglContext() {
  release();
}

// The library stays loaded: Mesa's drivers do not support being unloaded and loaded again.
void EglContext::release() noexcept {
  if (api_ == nullptr) return;
  const Api& a = *api_;
  if (context_ != nullptr) {
    // The GL objects need the context current; without it they go with the context.
    if (a.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) {
      if (framebuffer_ != 0) a.DeleteFramebuffers(1, &framebuffer_);
      if (colour_ != 0) a.DeleteRenderbuffers(1, &colour_);
      if (depth_ != 0) a.DeleteRenderbuffers(1, &depth_);
      a.BindAPI(EGL_OPENGL_API);  // releasing acts on the thread's bound API
      a.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    a.DestroyContext(display_, context_);
  }
  context_ = nullptr;
  framebuffer_ = colour_ = depth_ = 0;
  display_ = nullptr;
}

void EglContext::make_current() {
  if (!api_->MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    throw RunError("EGL: cannot make the context current (EGL error " + hex(api_->GetError()) +
                   ")");
}

const uint8_t* EglContext::read_rgba() {
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, width_px_, height_px_, GL_RGBA, GL_UNSIGNED_BYTE, pixels_.data());
  return pixels_.data();
}

}  // namespace tactus::viz
