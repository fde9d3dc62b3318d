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

struct SpecError : std::runtime_error {
  SpecError(const SourceLoc& where, const std::string& what)
      : std::runtime_error(where.file.empty() ? what : where.str() + ": " + what) {}
  explicit SpecError(const std::string& what) : std::runtime_error(what) {}
};

struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace tactus
