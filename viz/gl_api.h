// The fixed-function OpenGL 1.x entry points the renderer uses, as a table of function
// pointers resolved at run time.
//
// Nothing in viz/ links against a GL library: each back-end (OSMesa today; EGL and the GLFW
// window later) fills this table from its own resolver, so one drawing code serves them all
// and a machine without the library gets a clear message instead of a loader failure.
#pragma once

#include <GL/gl.h>

#include <functional>

namespace tactus::viz {

// clang-format off
#define TACTUS_GL_FUNCTIONS(X)                                                                  \
  X(BlendFunc) X(Clear) X(ClearColor) X(Color3ub) X(Color4ub) X(ColorMask) X(ColorMaterial)   \
  X(ColorPointer) X(DepthFunc) X(DepthMask) X(Disable) X(DisableClientState) X(DrawArrays)     \
  X(Enable) X(EnableClientState) X(Finish) X(GetString)                                        \
  X(Lightfv) X(LightModelfv) X(LineWidth) X(LoadIdentity) X(LoadMatrixd) X(Materialfv)         \
  X(MatrixMode) X(MultMatrixd) X(NormalPointer) X(PointSize) X(PopMatrix) X(PushMatrix)        \
  X(PixelStorei) X(ReadPixels) X(ShadeModel) X(VertexPointer) X(Viewport)
// clang-format on

struct GlApi {
#define TACTUS_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
  TACTUS_GL_FUNCTIONS(TACTUS_GL_MEMBER)
#undef TACTUS_GL_MEMBER
};

// Address of a GL function by its full name ("glClear"), or nullptr.
using GlResolver = std::function<void*(const char* name)>;

// Resolves every entry point; throws RunError naming the first one `resolve` cannot find.
GlApi load_gl(const GlResolver& resolve);

}  // namespace tactus::viz
