#include "viz/window.h"

#include <GLFW/glfw3.h>

#include "components/kernel/error.h"

namespace tactus::viz {

namespace {

std::string g_glfw_error;  // the last message of GLFW's error callback

void on_glfw_error(int, const char* description) {
  g_glfw_error = description == nullptr ? "unknown error" : description;
}

GLFWwindow* glfw(void* w) {
  return static_cast<GLFWwindow*>(w);
}

// Screen coordinates to framebuffer pixels (they differ on high-density screens).
void to_pixels(GLFWwindow* w, double& x, double& y) {
  int ww = 0, wh = 0, fw = 0, fh = 0;
  glfwGetWindowSize(w, &ww, &wh);
  glfwGetFramebufferSize(w, &fw, &fh);
  if (ww > 0 && wh > 0) {
    x *= static_cast<double>(fw) / ww;
    y *= static_cast<double>(fh) / wh;
  }
}

int key_of(int glfw_key) {
  if (glfw_key == GLFW_KEY_SPACE || (glfw_key >= GLFW_KEY_0 && glfw_key <= GLFW_KEY_9) ||
      (glfw_key >= GLFW_KEY_A && glfw_key <= GLFW_KEY_Z))
    return glfw_key;  // GLFW's codes for these are their ASCII codes
  if (glfw_key == GLFW_KEY_ESCAPE) return kKeyEscape;
  if (glfw_key == GLFW_KEY_RIGHT) return kKeyRight;
  if (glfw_key == GLFW_KEY_LEFT) return kKeyLeft;
  return kKeyOther;
}

}  // namespace

struct WindowCallbacks {
  static Window* window(GLFWwindow* w) { return static_cast<Window*>(glfwGetWindowUserPointer(w)); }
  static WindowEvents* events(GLFWwindow* w) { return window(w)->events_; }
  static void button(GLFWwindow* w, int button, int action, int mods) {
    if (action != GLFW_PRESS && action != GLFW_RELEASE) return;
    const MouseButton b = button == GLFW_MOUSE_BUTTON_RIGHT    ? MouseButton::kRight
                          : button == GLFW_MOUSE_BUTTON_MIDDLE ? MouseButton::kMiddle
                                                               : MouseButton::kLeft;
    const Window* self = window(w);
    events(w)->mouse_button(b, action == GLFW_PRESS, (mods & GLFW_MOD_SHIFT) != 0,
                            self->cursor_px_[0], self->cursor_px_[1]);
  }
  static void cursor(GLFWwindow* w, double x, double y) {
    to_pixels(w, x, y);
    window(w)->cursor_px_ = {x, y};
    events(w)->cursor(x, y);
  }
  static void scroll(GLFWwindow* w, double, double dy) { events(w)->scroll(dy); }
  static void key(GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_RELEASE) events(w)->key(key_of(key), action == GLFW_REPEAT);
  }
};

Window::Window(const std::string& title, int width, int height, WindowEvents* events)
    : events_(events) {
  glfwSetErrorCallback(on_glfw_error);
  g_glfw_error.clear();
  if (glfwInit() != GLFW_TRUE)
    throw RunError("tactus view needs a display (" + g_glfw_error +
                   "); without one, render the frames headless: tactus run SCHEDULE --frames DIR");
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (window_ == nullptr) {
    const std::string why = g_glfw_error;
    glfwTerminate();
    throw RunError("cannot open an OpenGL window (" + why + ")");
  }
  GLFWwindow* w = glfw(window_);
  glfwSetWindowUserPointer(w, this);
  if (events_ != nullptr) {
    glfwSetMouseButtonCallback(w, WindowCallbacks::button);
    glfwSetCursorPosCallback(w, WindowCallbacks::cursor);
    glfwSetScrollCallback(w, WindowCallbacks::scroll);
    glfwSetKeyCallback(w, WindowCallbacks::key);
  }
  glfwGetCursorPos(w, &cursor_px_[0], &cursor_px_[1]);
  to_pixels(w, cursor_px_[0], cursor_px_[1]);
  glfwMakeContextCurrent(w);
  glfwSwapInterval(1);
  try {
    gl_ =
        load_gl([](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); });
  } catch (...) {
    glfwDestroyWindow(w);
    glfwTerminate();
    throw;
  }
}

Window::~Window() {
  glfwDestroyWindow(glfw(window_));
  glfwTerminate();
}

int Window::width_px() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(glfw(window_), &w, &h);
  return w;
}

int Window::height_px() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(glfw(window_), &w, &h);
  return h;
}

void Window::make_current() {
  glfwMakeContextCurrent(glfw(window_));
}

const uint8_t* Window::read_rgba() {
  make_current();
  const int w = width_px(), h = height_px();
  pixels_.resize(static_cast<size_t>(w) * static_cast<size_t>(h) * 4);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl_.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, pixels_.data());
  return pixels_.data();
}

void Window::swap() {
  glfwSwapBuffers(glfw(window_));
}

void Window::set_title(const std::string& title) {
  glfwSetWindowTitle(glfw(window_), title.c_str());
}

bool Window::should_close() const {
  return glfwWindowShouldClose(glfw(window_)) != 0;
}

void Window::close() {
  glfwSetWindowShouldClose(glfw(window_), GLFW_TRUE);
}

void Window::poll(double timeout_s) {
  if (timeout_s > 0)
    glfwWaitEventsTimeout(timeout_s);
  else
    glfwPollEvents();
}

}  // namespace tactus::viz
