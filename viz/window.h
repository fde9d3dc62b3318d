// An on-screen window (GLFW) whose OpenGL context is a RenderContext, so the headless drawing
// code (frame.h) draws into it unchanged; its input events go to a WindowEvents.
//
// The context is double-buffered: draw, read_rgba() if the frame is wanted as an image (it
// reads the back buffer, before the swap), then swap(). Pixels are framebuffer pixels counted
// from the top-left corner (column right, row down), cursor positions included, so they match
// width_px() × height_px() and camera.h's project(); a button event carries the position of
// the cursor event before it (the order in which they happened). The window may be resized;
// width_px() and height_px() follow it. GLFW allows one window per process at a time.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "viz/render_context.h"

namespace tactus::viz {

enum class MouseButton { kLeft, kRight, kMiddle };

// Keys other than letters, digits and Space (which arrive as their upper-case ASCII code).
enum Key : int { kKeyEscape = 256, kKeyRight, kKeyLeft, kKeyOther };

// What the window reports while events are processed (Window::poll). Each does nothing by
// default.
class WindowEvents {
 public:
  virtual ~WindowEvents() = default;
  virtual void mouse_button(MouseButton, bool /*down*/, bool /*shift*/, double /*x_px*/,
                            double /*y_px*/) {}
  virtual void cursor(double /*x_px*/, double /*y_px*/) {}
  // Wheel steps: positive when the wheel turns away from the user.
  virtual void scroll(double /*steps*/) {}
  // A key went down ('A'..'Z', '0'..'9', ' ', or a Key); `repeat` if it is held down.
  virtual void key(int /*key*/, bool /*repeat*/) {}
};

class Window final : public RenderContext {
 public:
  // Opens a window of width × height screen pixels and makes its context current. Throws
  // RunError if there is no display (no DISPLAY, or the X server cannot be opened): the
  // message says that `tactus view` needs one and suggests `tactus run SCHEDULE --frames DIR`.
  // `events` (may be null) must outlive the window.
  Window(const std::string& title, int width, int height, WindowEvents* events);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  const GlApi& gl() const override { return gl_; }
  int width_px() const override;
  int height_px() const override;
  void make_current() override;
  // glReadPixels of the back buffer: what has been drawn since the last swap().
  const uint8_t* read_rgba() override;
  void swap();

  void set_title(const std::string& title);
  // True once the user closed the window or close() was called.
  bool should_close() const;
  void close();
  // Delivers the pending events; waits up to `timeout_s` for one if none is pending.
  void poll(double timeout_s = 0);

 private:
  void* window_ = nullptr;  // GLFWwindow
  WindowEvents* events_;
  std::array<double, 2> cursor_px_{};  // where the last cursor event put it
  GlApi gl_;
  std::vector<uint8_t> pixels_;
  friend struct WindowCallbacks;
};

}  // namespace tactus::viz
