// The two kinds of failure the kernel reports.
//
// SpecError: the schedule, a parameter or an input file is wrong. It is raised before anything
// runs, names the place (file:line:column) and says what was expected; `tactus` exits 2.
// RunError: something failed while running (a device fault, a journal that ends early); the
// trace and journals written so far stay on disk; `tactus` exits 3.
#pragma once

#include <stdexcept>
#include <string>

namespace tactus {

// A place in an input file. line and column are 1-based; 0 means unknown.
struct SourceLoc {
  std::string file;
  int line = 0, column = 0;
  std::string str() const {
    std::string s = file;
    if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
    return s;
  }
};

// `s` with its control bytes written as escapes (\0, \r, \x1b; newline and tab stay), so that
// a NUL or a terminal escape read from an input neither cuts a message short nor acts on the
// terminal.
inline std::string escape_controls(const std::string& s) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  out.reserve(s.size());
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u == 0)
      out += "\\0";
    else if (u == '\r')
      out += "\\r";
    else if ((u < 0x20 && u != '\n' && u != '\t') || u == 0x7f)
      out += {'\\', 'x', kHex[u >> 4], kHex[u & 15]};
    else
      out += c;
  }
  return out;
}

struct SpecError : std::runtime_error {
  SpecError(const SourceLoc& where, const std::string& what)
      : std::runtime_error(escape_controls(where.file.empty() ? what : where.str() + ": " + what)),
        where(where),
        message(escape_controls(what)) {}
  explicit SpecError(const std::string& what)
      : std::runtime_error(escape_controls(what)), message(escape_controls(what)) {}
  // The place and the message apart (what() is "file:line:column: message"), for callers that
  // show them separately (the Python module's ScheduleError).
  SourceLoc where;
  std::string message;
};

struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace tactus
