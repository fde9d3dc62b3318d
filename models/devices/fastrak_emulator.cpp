#include "models/devices/fastrak_emulator.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace tactus::devices {
namespace {

namespace fk = fastrak;

constexpr size_t kMaxLine = 255;
constexpr size_t kMaxHeld = 1 << 16;

// A command error found while reading a command's fields.
struct Fail {
  int code;
  size_t field;  // 0-based index of the offending field
};

// The comma-separated fields after a command letter, blanks trimmed, with their positions.
class Args {
 public:
  explicit Args(std::string_view text) {
    if (text.size() <= 1) return;
    size_t start = 1;
    while (true) {
      const size_t comma = text.find(',', start);
      const size_t end = comma == std::string_view::npos ? text.size() : comma;
      size_t b = start, e = end;
      while (b < e && text[b] == ' ') ++b;
      while (e > b && text[e - 1] == ' ') --e;
      fields_.push_back(text.substr(b, e - b));
      positions_.push_back(static_cast<int>(b) + 1);
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
  }
  size_t size() const { return fields_.size(); }
  std::string_view raw(size_t i) const { return i < size() ? fields_[i] : std::string_view{}; }
  int position(size_t i) const { return i < size() ? positions_[i] : 0; }

  double number(size_t i, double lo, double hi) const {
    const std::string_view f = raw(i);
    if (f.empty()) throw Fail{-1, i};
    double v = 0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v)) throw Fail{-2, i};
    if (v < lo || v > hi) throw Fail{-3, i};
    return v;
  }
  int integer(size_t i, int lo, int hi) const {
    const std::string_view f = raw(i);
    if (f.empty()) throw Fail{-1, i};
    int v = 0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (r.ec == std::errc::result_out_of_range) throw Fail{-3, i};
    if (r.ec != std::errc() || r.ptr != f.data() + f.size()) throw Fail{-2, i};
    if (v < lo || v > hi) throw Fail{-3, i};
    return v;
  }
  int station() const { return integer(0, 1, fk::kMaxStations); }
  template <size_t N>
  std::array<double, N> numbers(size_t first, double lo = -1e9, double hi = 1e9) const {
    std::array<double, N> v{};
    for (size_t i = 0; i < N; ++i) v[i] = number(first + i, lo, hi);
    return v;
  }
  // Every field from `first` on must be numeric (when present).
  void all_numeric(size_t first) const {
    for (size_t i = first; i < size(); ++i) number(i, -1e9, 1e9);
  }

 private:
  std::vector<std::string_view> fields_;
  std::vector<int> positions_;
};

bool is_letter(uint8_t b) {
  return (b >= 'a' && b <= 'z') || (b >= 'A' && b <= 'Z');
}

// Letters that start a CR-terminated command.
bool is_line_command(char c) {
  switch (c) {
    case 'O':
    case 'l':
    case 'H':
    case 'A':
    case 'R':
    case 'B':
    case 'b':
    case 'G':
    case 'r':
    case 'N':
    case 'e':
    case 'x':
    case 'v':
    case 'I':
    case 'Q':
    case 'V':
    case 'o':
    case 'X':
      return true;
    default:
      return false;
  }
}

}  // namespace

FastrakEmulator::FastrakEmulator(Options o, Sample sample)
    : opt_(std::move(o)), sample_(std::move(sample)) {
  if (opt_.stations < 1 || opt_.stations > fk::kMaxStations)
    throw std::invalid_argument("fastrak emulator: stations must be 1..4");
  if (opt_.update_period.ns <= 0)
    throw std::invalid_argument("fastrak emulator: update_period must be positive");
  cfg_ = saved_ = factory();
}

FastrakEmulator::Config FastrakEmulator::factory() const {
  Config c;
  for (int s = 0; s < fk::kMaxStations; ++s) c.stations[s].active = s < opt_.stations;
  return c;
}

bool FastrakEmulator::active(int station) const {
  return station >= 1 && station <= fk::kMaxStations && cfg_.stations[station - 1].active;
}

fk::Format FastrakEmulator::format(int station) const {
  return {cfg_.binary, cfg_.centimetres, cfg_.stations.at(station - 1).items};
}

std::array<double, 3> FastrakEmulator::hemisphere(int station) const {
  return cfg_.stations.at(station - 1).hemisphere;
}

bool FastrakEmulator::boresight(int station) const {
  return cfg_.stations.at(station - 1).boresight;
}

Time FastrakEmulator::next_due() const {
  if (!cfg_.continuous || suspended_) return kTimeMax;
  Time t = frame_time(next_frame_);
  if (t < busy_until_) {
    const int64_t p = opt_.update_period.ns;
    t = frame_time((busy_until_.ns + p - 1) / p);
  }
  return t;
}

void FastrakEmulator::advance(Time t, std::vector<uint8_t>& out) {
  if (t < now_) t = now_;
  now_ = t;
  if (!cfg_.continuous) return;
  const int64_t p = opt_.update_period.ns;
  if (suspended_) {  // frames pass unsent
    next_frame_ = std::max(next_frame_, t.ns / p + 1);
    return;
  }
  if (frame_time(next_frame_) < busy_until_) next_frame_ = (busy_until_.ns + p - 1) / p;
  for (; frame_time(next_frame_) <= t; ++next_frame_) {
    const Time ft = frame_time(next_frame_);
    if (opt_.divide_rate) {
      for (int i = 1; i <= fk::kMaxStations; ++i) {
        const int s = (last_station_ + i - 1) % fk::kMaxStations + 1;
        if (active(s)) {
          emit_record(s, ft, out);
          last_station_ = s;
          break;
        }
      }
    } else {
      for (int s = 1; s <= fk::kMaxStations; ++s)
        if (active(s)) emit_record(s, ft, out);
    }
  }
}

void FastrakEmulator::emit(std::string_view bytes, std::vector<uint8_t>& out) {
  if (suspended_) {
    if (held_.size() + bytes.size() <= kMaxHeld) held_ += bytes;
    return;
  }
  out.insert(out.end(), bytes.begin(), bytes.end());
}

void FastrakEmulator::emit_record(int station, Time t, std::vector<uint8_t>& out) {
  const TrackerReading reading = sample_(station, t);
  const fk::Format f = format(station);
  fk::Record r = fk::from_pose(reading.pose_T, reading.error, f);
  r.station = station;
  if (r.stylus) r.stylus = reading.stylus ? 1 : 0;
  const double unit = f.centimetres ? fk::kMetresPerCentimetre : fk::kMetresPerInch;
  std::array<double, 3> p{};
  for (int i = 0; i < 3; ++i) p[i] = reading.pose_T.p_m[i] / unit;
  auto& last = last_position_[station - 1];
  if (!has_last_position_[station - 1]) last = p;
  if (r.rel_position)
    for (int i = 0; i < 3; ++i) (*r.rel_position)[i] = p[i] - last[i];
  last = p;
  has_last_position_[station - 1] = true;
  std::vector<uint8_t> bytes;
  fk::encode_record(f, r, bytes);
  emit(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), out);
}

void FastrakEmulator::error(std::string_view command, int code, int position, int field,
                            int station, std::vector<uint8_t>& out) {
  ++error_records_;
  emit(fk::encode_command_error({std::string(command), code, position, field, station}), out);
}

void FastrakEmulator::receive(std::span<const uint8_t> in, Time t, std::vector<uint8_t>& out) {
  advance(t, out);
  t = now_;
  for (uint8_t b : in) {
    if (t < busy_until_) continue;  // re-initialising: input is lost
    command_byte(b, t, out);
  }
}

void FastrakEmulator::command_byte(uint8_t b, Time t, std::vector<uint8_t>& out) {
  switch (b) {
    case fk::kXon:
      suspended_ = false;
      out.insert(out.end(), held_.begin(), held_.end());
      held_.clear();
      return;
    case fk::kXoff:
      suspended_ = true;
      return;
    case fk::kSaveConfig:
      saved_ = cfg_;
      return;
    case fk::kReinit:
      cfg_ = saved_;
      suspended_ = false;
      held_.clear();
      line_.clear();
      in_line_ = discarding_ = sync_pending_ = false;
      has_last_position_ = {};
      busy_until_ = t + opt_.reinit_delay;
      return;
    default:
      break;
  }
  if (discarding_) {
    if (b == '\r') discarding_ = false;
    return;
  }
  if (in_line_) {
    if (b == '\r') {
      in_line_ = false;
      line(line_, out);
    } else if (line_.size() >= kMaxLine) {
      in_line_ = false;
      discarding_ = true;
      error(line_, -5, static_cast<int>(line_.size()) + 1, 0, 0, out);
    } else {
      line_ += static_cast<char>(b);
    }
    return;
  }
  if (sync_pending_) {
    sync_pending_ = false;
    const char text[] = {'y', static_cast<char>(b)};
    if (b >= '0' && b <= '2')
      cfg_.sync_mode = b - '0';
    else if (b >= '3' && b <= '9')
      error(std::string_view(text, 2), -3, 2, 1, 0, out);
    else if (b == '\r')
      error("y", -1, 2, 1, 0, out);
    else
      error(std::string_view(text, 2), -2, 2, 1, 0, out);
    return;
  }
  if (!is_letter(b)) return;  // blanks, CR, LF, digits, punctuation between commands
  const char c = static_cast<char>(b);
  if (is_line_command(c)) {
    in_line_ = true;
    line_.assign(1, c);
  } else if (c == 'y') {
    sync_pending_ = true;
  } else {
    single(c, t, out);
  }
}

void FastrakEmulator::single(char c, Time t, std::vector<uint8_t>& out) {
  switch (c) {
    case 'P':
      for (int s = 1; s <= fk::kMaxStations; ++s)
        if (active(s)) emit_record(s, t, out);
      return;
    case 'C':
      if (!cfg_.continuous) next_frame_ = t.ns / opt_.update_period.ns + 1;
      cfg_.continuous = true;
      return;
    case 'c':
      cfg_.continuous = false;
      return;
    case 'F':
      cfg_.binary = false;
      return;
    case 'f':
      cfg_.binary = true;
      return;
    case 'U':
      cfg_.centimetres = false;
      return;
    case 'u':
      cfg_.centimetres = true;
      return;
    case 'D':
      cfg_.compensation = true;
      return;
    case 'd':
      cfg_.compensation = false;
      return;
    case 'W':
      cfg_ = factory();
      return;
    case 'S': {
      fk::Status s;
      s.station = 1;
      s.binary = cfg_.binary;
      s.centimetres = cfg_.centimetres;
      s.compensation = cfg_.compensation;
      s.continuous = cfg_.continuous;
      s.station_map = 0;
      for (int i = 0; i < fk::kMaxStations; ++i)
        if (cfg_.stations[i].active) s.station_map |= 1 << i;
      s.firmware = opt_.firmware;
      s.system_id = opt_.system_id;
      emit(fk::encode_status(s), out);
      return;
    }
    case 'T':
      emit("21T BIT: no errors\r\n", out);
      return;
    default:
      error(std::string_view(&c, 1), -99, 1, 0, 0, out);
      return;
  }
}

void FastrakEmulator::line(std::string_view text, std::vector<uint8_t>& out) {
  const Args a(text);
  int station = 0;  // reported as *ST (station - 1) in an error
  try {
    const char c = text[0];
    switch (c) {
      case 'O': {
        station = a.station();
        auto& st = cfg_.stations[station - 1];
        if (a.size() == 1) {
          emit(fk::encode_output_list(station, st.items, opt_.olist), out);
          return;
        }
        std::vector<int> items;
        for (size_t i = 1; i < a.size(); ++i) {
          const int item = a.integer(i, 0, 99);
          if (!fk::is_item(item) || items.size() >= static_cast<size_t>(fk::kMaxItems))
            throw Fail{-3, i};
          items.push_back(item);
          // ASCII is the larger encoding: the list must fit in either mode.
          if (fk::record_size({false, false, items}) > static_cast<size_t>(fk::kMaxRecordBytes))
            throw Fail{-3, i};
        }
        st.items = std::move(items);
        return;
      }
      case 'l': {
        station = a.station();
        if (a.size() == 1) {
          std::array<bool, 4> on{};
          for (int i = 0; i < fk::kMaxStations; ++i) on[i] = cfg_.stations[i].active;
          emit(fk::encode_station_states(station, on), out);
          return;
        }
        const bool on = a.integer(1, 0, 1) == 1;
        if (station <= opt_.stations) cfg_.stations[station - 1].active = on;
        return;
      }
      case 'H': {
        station = a.station();
        if (a.size() > 1) cfg_.stations[station - 1].hemisphere = a.numbers<3>(1);
        return;
      }
      case 'A': {
        station = a.station();
        cfg_.stations[station - 1].alignment = a.numbers<9>(1);
        return;
      }
      case 'R': {
        station = a.station();
        cfg_.stations[station - 1].alignment = StationConfig{}.alignment;
        return;
      }
      case 'B':
      case 'b': {
        station = a.station();
        cfg_.stations[station - 1].boresight = c == 'B';
        return;
      }
      case 'G':
        cfg_.boresight_ref = a.numbers<3>(0, -180, 180);
        return;
      case 'r':
        cfg_.mount = a.numbers<3>(0, -180, 180);
        return;
      case 'N': {
        station = a.station();
        cfg_.stations[station - 1].tip = a.numbers<3>(1);
        return;
      }
      case 'e': {
        station = a.station();
        cfg_.stations[station - 1].button_mode = a.integer(1, 0, 3);
        return;
      }
      case 'x':
        cfg_.position_filter = a.numbers<4>(0, 0, 1);
        return;
      case 'v':
        cfg_.attitude_filter = a.numbers<4>(0, 0, 1);
        return;
      case 'I': {
        station = a.station();
        cfg_.stations[station - 1].increment = a.number(1, 0, 1e9);
        return;
      }
      case 'Q':
      case 'V':
        station = a.station();
        a.all_numeric(1);
        return;
      case 'o': {
        const int rate = a.integer(0, 0, 1152);
        constexpr int kCodes[] = {24, 48, 96, 192, 384, 576, 1152};
        if (std::find(std::begin(kCodes), std::end(kCodes), rate) == std::end(kCodes))
          throw Fail{-3, 0};
        cfg_.baud_code = rate;
        return;
      }
      case 'X':
        if (text.size() == 1)
          emit("21X" + cfg_.config_id + "\r\n", out);
        else
          cfg_.config_id = std::string(text.substr(1, 16));
        for (char& ch : cfg_.config_id)
          if (ch < 0x20 || ch > 0x7E) ch = '?';
        return;
      default:
        break;
    }
  } catch (const Fail& f) {
    const int position =
        a.position(f.field) ? a.position(f.field) : static_cast<int>(text.size()) + 1;
    error(text, f.code, position, static_cast<int>(f.field) + 1, station ? station - 1 : 0, out);
  }
}

}  // namespace tactus::devices
