#include "viz/gl_api.h"

#include <string>

#include "components/kernel/error.h"

namespace tactus::viz {

GlApi load_gl(const GlResolver& resolve) {
  GlApi gl;
#define TACTUS_GL_LOAD(name)                                          \
  gl.name = reinterpret_cast<decltype(gl.name)>(resolve("gl" #name)); \
  if (gl.name == nullptr) throw RunError("OpenGL entry point gl" #name " not found");
  TACTUS_GL_FUNCTIONS(TACTUS_GL_LOAD)
#undef TACTUS_GL_LOAD
  return gl;
}

}  // namespace tactus::viz
