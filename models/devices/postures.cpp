#include "devices/postures.h"

#include <array>

namespace tactus::devices {
namespace {

// Columns: thumb roll, MCP, IP, abd | index MCP, PIP, DIP | middle MCP, PIP, DIP, abd |
// ring MCP, PIP, DIP, abd | little MCP, PIP, DIP, abd | palm arch, wrist pitch, wrist yaw.
constexpr std::array<Posture, 8> kPostures = {{
    {"flat", {0, 0, 0, 0, /**/ 0, 0, 0, /**/ 0, 0, 0, 0, /**/ 0, 0, 0, 0, /**/ 0, 0, 0, 0,
              /**/ 0, 0, 0}},
    {"open", {0.2, 0.1, 0.1, 0.6, /**/ 0, 0, 0, /**/ 0, 0, 0, 0.15, /**/ 0, 0, 0, 0.15,
              /**/ 0, 0, 0, 0.25, /**/ 0, 0, 0}},
    {"relaxed", {0.4, 0.2, 0.2, 0.4, /**/ 0.3, 0.4, 0.2, /**/ 0.35, 0.5, 0.25, 0.05,
                 /**/ 0.4, 0.55, 0.3, 0.05, /**/ 0.45, 0.6, 0.3, 0.1, /**/ 0.1, -0.2, 0.1}},
    {"power", {0.9, 0.4, 0.4, 0.7, /**/ 0.9, 1.0, 0.5, /**/ 0.9, 1.0, 0.5, 0,
               /**/ 0.95, 1.05, 0.55, 0, /**/ 1.0, 1.1, 0.6, 0, /**/ 0.3, -0.2, 0}},
    {"fist", {1.0, 0.6, 0.6, 0.3, /**/ 1.45, 1.65, 1.0, /**/ 1.45, 1.65, 1.0, 0,
              /**/ 1.45, 1.65, 1.0, 0, /**/ 1.45, 1.65, 1.0, 0, /**/ 0.4, 0, 0}},
    {"pinch", {1.0, 0.35, 0.5, 0.6, /**/ 0.75, 0.95, 0.6, /**/ 0.3, 0.4, 0.2, 0.05,
               /**/ 0.35, 0.45, 0.25, 0.05, /**/ 0.4, 0.5, 0.25, 0.1, /**/ 0.15, 0, 0}},
    {"tripod", {1.1, 0.35, 0.4, 0.55, /**/ 0.7, 0.9, 0.5, /**/ 0.75, 0.95, 0.55, 0,
                /**/ 0.5, 0.6, 0.3, 0.05, /**/ 0.5, 0.6, 0.3, 0.1, /**/ 0.2, 0, 0}},
    {"point", {0.9, 0.5, 0.4, 0.2, /**/ 0, 0, 0, /**/ 1.4, 1.6, 0.9, 0,
               /**/ 1.4, 1.6, 0.9, 0, /**/ 1.4, 1.6, 0.9, 0, /**/ 0.3, 0, 0}},
}};

}  // namespace

std::span<const Posture> postures() { return kPostures; }

const Posture* find_posture(std::string_view name) {
  for (const Posture& p : kPostures)
    if (p.name == name) return &p;
  return nullptr;
}

std::string posture_names() {
  std::string s;
  for (const Posture& p : kPostures) s += (s.empty() ? "" : ", ") + std::string(p.name);
  return s;
}

}  // namespace tactus::devices
