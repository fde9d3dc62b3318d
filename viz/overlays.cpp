#include "viz/overlays.h"

#include <algorithm>
#include <cstdio>
#include <string_view>
#include <vector>

namespace tactus::viz {

namespace {

// Pixel coordinates, origin at the top-left corner, y down.
void load_pixel_matrices(const GlApi& gl, int width_px, int height_px) {
  const double m[16] = {
      2.0 / width_px, 0, 0, 0, 0, -2.0 / height_px, 0, 0, 0, 0, -1, 0, -1, 1, 0, 1};
  gl.MatrixMode(GL_PROJECTION);
  gl.LoadMatrixd(m);
  gl.MatrixMode(GL_MODELVIEW);
  gl.LoadIdentity();
  gl.Disable(GL_DEPTH_TEST);
}

void add_rect(std::vector<float>& v, float x0, float y0, float x1, float y1) {
  for (float f : {x0, y0, 0.f, x1, y0, 0.f, x1, y1, 0.f, x0, y0, 0.f, x1, y1, 0.f, x0, y1, 0.f})
    v.push_back(f);
}

void draw_arrays(const GlApi& gl, GLenum mode, const std::vector<float>& xyz) {
  if (xyz.empty()) return;
  gl.VertexPointer(3, GL_FLOAT, 0, xyz.data());
  gl.DrawArrays(mode, 0, static_cast<GLsizei>(xyz.size() / 3));
}

// 3 × 5 glyphs, one row per entry, the leftmost pixel in the highest of three bits.
struct Glyph {
  char c;
  uint8_t rows[5];
};
constexpr Glyph kFont[] = {
    {'0', {7, 5, 5, 5, 7}}, {'1', {2, 6, 2, 2, 7}}, {'2', {7, 1, 7, 4, 7}}, {'3', {7, 1, 7, 1, 7}},
    {'4', {5, 5, 7, 1, 1}}, {'5', {7, 4, 7, 1, 7}}, {'6', {7, 4, 7, 5, 7}}, {'7', {7, 1, 1, 1, 1}},
    {'8', {7, 5, 7, 5, 7}}, {'9', {7, 5, 7, 1, 7}}, {'.', {0, 0, 0, 0, 2}}, {'s', {3, 4, 2, 1, 6}},
    {'D', {6, 5, 5, 5, 6}}, {'E', {7, 4, 6, 4, 7}}, {'H', {5, 5, 7, 5, 5}}, {'L', {4, 4, 4, 4, 7}},
    {'P', {7, 5, 7, 4, 4}}, {'S', {3, 4, 2, 1, 6}}, {'-', {0, 0, 7, 0, 0}}, {'=', {0, 7, 0, 7, 0}},
};

}  // namespace

void draw_contacts(const GlApi& gl, const physics::ContactList& contacts, bool points, bool normals,
                   double normal_length_m) {
  gl.Disable(GL_DEPTH_TEST);
  std::vector<float> dots, lines;
  for (const auto& c : contacts.contacts) {
    const auto& p = c.p_m;
    const double l = normal_length_m;
    for (double x : p) dots.push_back(static_cast<float>(x));
    for (double x : {p[0], p[1], p[2], p[0] + l * c.n[0], p[1] + l * c.n[1], p[2] + l * c.n[2]})
      lines.push_back(static_cast<float>(x));
  }
  if (normals) {
    gl.LineWidth(2);
    gl.Color3ub(250, 220, 40);
    draw_arrays(gl, GL_LINES, lines);
  }
  if (points) {
    gl.PointSize(4);
    gl.Color3ub(235, 40, 30);
    draw_arrays(gl, GL_POINTS, dots);
  }
  gl.Enable(GL_DEPTH_TEST);
}

void draw_vibration_bars(const GlApi& gl, const devices::Amplitudes& amplitude, int width_px,
                         int height_px) {
  load_pixel_matrices(gl, width_px, height_px);
  constexpr float kWidth = 14, kGap = 6, kHeight = 100, kMargin = 12;
  std::vector<float> slots, fill;
  const float bottom = static_cast<float>(height_px) - kMargin;
  for (size_t i = 0; i < amplitude.size(); ++i) {
    const float x0 = kMargin + static_cast<float>(i) * (kWidth + kGap), x1 = x0 + kWidth;
    add_rect(slots, x0, bottom - kHeight, x1, bottom);
    const auto a = static_cast<float>(std::clamp(amplitude[i], 0.0, 1.0));
    if (a > 0) add_rect(fill, x0, bottom - kHeight * a, x1, bottom);
  }
  gl.Color3ub(20, 20, 24);
  draw_arrays(gl, GL_TRIANGLES, slots);
  gl.Color3ub(255, 140, 0);
  draw_arrays(gl, GL_TRIANGLES, fill);
}

void draw_text(const GlApi& gl, std::string_view text, float x_px, float y_px, float scale,
               const Colour& colour, int width_px, int height_px) {
  load_pixel_matrices(gl, width_px, height_px);
  std::vector<float> pixels;
  for (size_t i = 0; i < text.size(); ++i, x_px += 4 * scale)
    for (const Glyph& g : kFont) {
      if (g.c != text[i]) continue;
      for (int row = 0; row < 5; ++row)
        for (int col = 0; col < 3; ++col)
          if (g.rows[row] & (4 >> col))
            add_rect(pixels, x_px + col * scale, y_px + row * scale, x_px + (col + 1) * scale,
                     y_px + (row + 1) * scale);
    }
  gl.Color3ub(colour.r, colour.g, colour.b);
  draw_arrays(gl, GL_TRIANGLES, pixels);
}

void draw_time_text(const GlApi& gl, Time t, int width_px, int height_px) {
  char text[32];
  const long long ms = t.ns / 1000000;
  std::snprintf(text, sizeof text, "%lld.%03lld s", ms / 1000, ms % 1000);
  draw_text(gl, text, 12, 12, 4, {235, 235, 235}, width_px, height_px);
}

}  // namespace tactus::viz
