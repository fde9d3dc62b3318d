#include "tools/tactus/options.h"

#include <charconv>
#include <cmath>

#include "components/kernel/value.h"

namespace tactus::cli {

CLI::Validator integer_from(int64_t min, int64_t max) {
  const std::string range = "an integer from " + std::to_string(min) + " to " + std::to_string(max);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        int64_t v = 0;
        const char* end = text.data() + text.size();
        const auto [p, ec] = std::from_chars(text.data(), end, v);
        if (ec != std::errc() || p != end || v < min || v > max)
          return "expected " + range + ", got '" + text + "'";
        return "";
      },
      range.substr(range.find(' ') + 1));
}

CLI::Validator seconds_up_to(double max_s) {
  const std::string range = "a number of seconds, > 0 and at most " + format_number(max_s);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double v = 0;
        const char* end = text.data() + text.size();
        const auto [p, ec] = std::from_chars(text.data(), end, v);
        if (ec != std::errc() || p != end || !std::isfinite(v) || !(v > 0) || v > max_s)
          return "expected " + range + ", got '" + text + "'";
        return "";
      },
      "seconds");
}

std::string parse_failure(const CLI::App* app, const CLI::Error& e) {
  std::string command = "tactus";  // not argv[0]: the wrapper script runs tactus-bin
  for (const CLI::App* a = app; !a->get_subcommands().empty();) {
    a = a->get_subcommands().back();
    command += " " + a->get_name();
  }
  return "tactus: error: " + std::string(e.what()) + "\nRun '" + command +
         " --help' for the options.\n";
}

}  // namespace tactus::cli
