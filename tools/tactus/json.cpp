#include "tools/tactus/json.h"

#include <cmath>

#include "components/kernel/value.h"

namespace tactus::cli {

Json& Json::value(double v) {
  comma();
  out_ += std::isfinite(v) ? format_number(v) : "null";  // JSON has no inf or NaN
  return *this;
}

void Json::quote(std::string_view s) {
  out_ += '"';
  for (const char c : s) {
    switch (c) {
      case '"':
        out_ += "\\\"";
        break;
      case '\\':
        out_ += "\\\\";
        break;
      case '\n':
        out_ += "\\n";
        break;
      case '\t':
        out_ += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out_ += buf;
        } else {
          out_ += c;
        }
    }
  }
  out_ += '"';
}

}  // namespace tactus::cli
