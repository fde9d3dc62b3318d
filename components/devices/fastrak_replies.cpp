#include "components/devices/fastrak_replies.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "components/devices/fastrak_fields.h"
#include "components/devices/fastrak_record.h"

namespace tactus::devices::fastrak {

using detail::printable;

namespace {

std::string pad(std::string_view s, size_t width) {
  std::string r(s.substr(0, width));
  r.resize(width, ' ');
  return r;
}

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

// Parses an optionally blank-prefixed integer at the start of `s`; advances `s` past it.
std::optional<int> take_int(std::string_view& s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  int v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc()) return std::nullopt;
  s.remove_prefix(static_cast<size_t>(r.ptr - s.data()));
  return v;
}

// Strips `prefix` (after optional blanks) from `s`.
bool take(std::string_view& s, std::string_view prefix) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  if (!s.starts_with(prefix)) return false;
  s.remove_prefix(prefix.size());
  return true;
}

}  // namespace

std::string encode_status(const Status& s) {
  const int flags = 0x3F0 | (s.binary ? 1 : 0) | (s.centimetres ? 2 : 0) |
                    (s.compensation ? 4 : 0) | (s.continuous ? 8 : 0);
  char head[8];
  std::snprintf(head, sizeof head, "2%cS%03X", static_cast<char>('0' + s.station), flags);
  char map[2];
  std::snprintf(map, sizeof map, "%X", s.station_map & 0xF);
  return std::string(head) + pad(s.bit_error, 3) + " " + pad(s.id_tag, 2) + map + "  " +
         pad(s.firmware, 6) + pad(s.system_id, 32) + "\r\n";
}

std::optional<Status> decode_status(std::string_view t) {
  if (t.size() != kStatusBytes || t[0] != '2' || t[1] < '1' || t[1] > '4' || t[2] != 'S' ||
      t[53] != '\r' || t[54] != '\n')
    return std::nullopt;
  int flags = 0;
  for (int i = 3; i < 6; ++i) {
    const int h = hex_value(t[i]);
    if (h < 0) return std::nullopt;
    flags = flags * 16 + h;
  }
  const int map = hex_value(t[12]);
  if (map < 0) return std::nullopt;
  Status s;
  s.station = t[1] - '0';
  s.binary = flags & 1;
  s.centimetres = flags & 2;
  s.compensation = flags & 4;
  s.continuous = flags & 8;
  s.bit_error = std::string(t.substr(6, 3));
  s.id_tag = std::string(t.substr(10, 2));
  s.station_map = map;
  s.firmware = std::string(t.substr(15, 6));
  s.system_id = std::string(t.substr(21, 32));
  return s;
}

std::string encode_command_error(const CommandError& e) {
  std::string cmd = e.command.substr(0, 100);
  for (char& c : cmd)
    if (!printable(static_cast<uint8_t>(c))) c = '?';
  return "2 E*ERROR*" + cmd + "*ERROR* EC" + std::to_string(e.code) + " *PS" +
         std::to_string(e.position) + " *FL" + std::to_string(e.field) + " *ST" +
         std::to_string(e.station) + "\r\n";
}

std::optional<CommandError> decode_command_error(std::string_view t) {
  constexpr std::string_view kHead = "2 E*ERROR*", kMid = "*ERROR* EC";
  if (!t.starts_with(kHead) || !t.ends_with("\r\n")) return std::nullopt;
  t.remove_suffix(2);
  const size_t mid = t.rfind(kMid);
  if (mid == std::string_view::npos || mid < kHead.size()) return std::nullopt;
  CommandError e;
  e.command = std::string(t.substr(kHead.size(), mid - kHead.size()));
  t.remove_prefix(mid + kMid.size());
  const auto code = take_int(t);
  if (!code) return std::nullopt;
  e.code = *code;
  std::optional<int> v;
  if (!take(t, "*PS") || !(v = take_int(t))) return std::nullopt;
  e.position = *v;
  if (!take(t, "*FL") || !(v = take_int(t))) return std::nullopt;
  e.field = *v;
  if (!take(t, "*ST") || !(v = take_int(t))) return std::nullopt;
  e.station = *v;
  if (!t.empty()) return std::nullopt;
  return e;
}

std::string encode_station_states(int station, const std::array<bool, 4>& on) {
  std::string s = "2";
  s += static_cast<char>('0' + station);
  s += 'l';
  for (bool b : on) s += b ? '1' : '0';
  return s + "\r\n";
}

std::optional<std::array<bool, 4>> decode_station_states(std::string_view t) {
  if (t.size() != 9 || t[0] != '2' || t[1] < '1' || t[1] > '4' || t[2] != 'l' || t[7] != '\r' ||
      t[8] != '\n')
    return std::nullopt;
  std::array<bool, 4> on{};
  for (int i = 0; i < 4; ++i) {
    if (t[3 + i] != '0' && t[3 + i] != '1') return std::nullopt;
    on[i] = t[3 + i] == '1';
  }
  return on;
}

std::string encode_output_list(int station, std::span<const int> items, OutputListForm form) {
  const char* field = form == OutputListForm::kThreeChar ? "%3d"
                      : form == OutputListForm::kTwoChar ? "%2d"
                                                         : " %d";
  std::string s = "2";
  s += static_cast<char>('0' + station);
  s += 'O';
  for (int item : items) {
    char buf[16];
    std::snprintf(buf, sizeof buf, field, item);
    s += buf;
  }
  return s + "\r\n";
}

std::vector<std::vector<int>> decode_output_list(std::string_view t) {
  std::vector<std::vector<int>> readings;
  if (t.size() < 5 || t[0] != '2' || t[1] < '1' || t[1] > '4' || t[2] != 'O' ||
      !t.ends_with("\r\n"))
    return readings;
  const std::string_view body = t.substr(3, t.size() - 5);
  // One field: blanks, then digits only, then nothing; a known item.
  const auto item = [](std::string_view f) -> std::optional<int> {
    while (!f.empty() && f.front() == ' ') f.remove_prefix(1);
    int v = 0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size() || !is_item(v))
      return std::nullopt;
    return v;
  };
  const auto keep = [&](std::optional<std::vector<int>> items) {
    if (items && std::find(readings.begin(), readings.end(), *items) == readings.end())
      readings.push_back(std::move(*items));
  };
  keep([&]() -> std::optional<std::vector<int>> {  // tokens
    std::string s(body);
    std::replace(s.begin(), s.end(), ',', ' ');
    std::vector<int> items;
    for (size_t i = s.find_first_not_of(' '); i != std::string::npos;
         i = s.find_first_not_of(' ', i)) {
      const size_t end = std::min(s.find(' ', i), s.size());
      const auto v = item(std::string_view(s).substr(i, end - i));
      if (!v) return std::nullopt;
      items.push_back(*v);
      i = end;
    }
    return items;
  }());
  for (size_t width : {size_t{2}, size_t{3}}) {
    keep([&]() -> std::optional<std::vector<int>> {  // fixed fields
      if (body.size() % width != 0) return std::nullopt;
      std::vector<int> items;
      for (size_t i = 0; i < body.size(); i += width) {
        const auto v = item(body.substr(i, width));
        if (!v) return std::nullopt;
        items.push_back(*v);
      }
      return items;
    }());
  }
  return readings;
}

}  // namespace tactus::devices::fastrak
