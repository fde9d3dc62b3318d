#include "components/devices/fastrak_commands.h"

#include <charconv>

namespace tactus::devices::fastrak {
namespace {

std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace

std::string output_list(int station, std::span<const int> items) {
  std::string s = "O" + std::to_string(station);
  for (int item : items) s += "," + std::to_string(item);
  return s + "\r";
}
std::string output_list_query(int station) {
  return "O" + std::to_string(station) + "\r";
}
std::string station_state(int station, bool on) {
  return "l" + std::to_string(station) + (on ? ",1\r" : ",0\r");
}
std::string station_query(int station) {
  return "l" + std::to_string(station) + "\r";
}
std::string hemisphere(int station, double x, double y, double z) {
  return "H" + std::to_string(station) + "," + number(x) + "," + number(y) + "," + number(z) + "\r";
}
std::string filter(char which, const std::array<double, 4>& p) {
  return command(which, p);
}
std::string command(char letter, std::span<const double> params) {
  std::string s(1, letter);
  for (size_t i = 0; i < params.size(); ++i) s += (i ? "," : "") + number(params[i]);
  return s + "\r";
}

}  // namespace tactus::devices::fastrak
