#include "models/devices/cyberglove_emulator.h"

#include <algorithm>
#include <bit>
#include <stdexcept>
#include <string_view>

namespace tactus::devices {
namespace cg = cyberglove;
namespace {

constexpr int64_t kTicksPerSecond = 115200;  // CGIU timer and baud-rate unit
constexpr size_t kMaxAsciiCommand = 32;      // bytes an ASCII command may take up to its CR

void error(char code, std::vector<uint8_t>& out) {
  out.insert(out.end(), {uint8_t('e'), uint8_t(code), 0});
}

void ack(std::string_view letters, std::vector<uint8_t>& out) {
  out.insert(out.end(), letters.begin(), letters.end());
  out.push_back(0);
}

// The 0/1 setting a flag letter ('U', 'D', ..., and ASCII 'y' for ASCII sync) addresses.
template <class S>
auto* flag_of(S& s, char letter) {
  switch (letter) {
    case 'U':
      return &s.status;
    case 'D':
      return &s.timestamp;
    case 'F':
      return &s.filter;
    case 'L':
      return &s.light;
    case 'J':
      return &s.switch_controls_light;
    case 'W':
      return &s.wrist_switch;
    case 'Q':
      return &s.quantized;
    case 'Y':
      return &s.sync_binary;
    case 'y':
      return &s.sync_ascii;
    default:
      return static_cast<decltype(&s.status)>(nullptr);
  }
}

char upper(char c) {
  return c >= 'a' && c <= 'z' ? char(c - 'a' + 'A') : c;
}

}  // namespace

CyberGloveEmulator::CyberGloveEmulator(Options o, std::function<GloveReading(Time)> sample)
    : o_(std::move(o)), sample_(std::move(sample)) {
  if (o_.sensors != 18 && o_.sensors != 22) {
    throw std::invalid_argument("CyberGloveEmulator: sensors must be 18 or 22");
  }
  power_up(Time{0});
}

uint32_t CyberGloveEmulator::hardware_mask() const {
  return o_.sensors == 22 ? cg::kMask22 : cg::kMask18;
}

uint32_t CyberGloveEmulator::period_ticks() const {
  return uint32_t(s_.w1) * s_.w2;
}

cg::RecordFormat CyberGloveEmulator::format() const {
  return {.values = std::min(s_.n, std::popcount(s_.mask & hardware_mask())),
          .status = s_.status,
          .timestamp = s_.timestamp};
}

cg::ParamFlags CyberGloveEmulator::flags() const {
  cg::ParamFlags f;
  f.glove_in = plugged_;
  f.switch_on = s_.wrist_switch;
  f.light_on = light();
  f.ext_sync_binary = s_.sync_binary;
  f.ext_sync_ascii = s_.sync_ascii;
  f.status_byte = s_.status;
  f.switch_controls_light = s_.switch_controls_light;
  f.filter = s_.filter;
  f.timestamp = s_.timestamp;
  f.right_handed = o_.right_handed;
  f.glove_valid = plugged_;
  f.quantized = s_.quantized;
  f.cybertouch = o_.cybertouch;
  return f;
}

void CyberGloveEmulator::power_up(Time t) {
  s_ = Settings{};
  s_.mask = hardware_mask();
  s_.n = o_.sensors;
  s_.offsets.assign(size_t(o_.sensors), 0);
  s_.gains.assign(size_t(o_.sensors), 128);
  boot_ = t;
  streaming_ = false;
  reboot_done_.reset();
  last_sampled_switch_.reset();
}

void CyberGloveEmulator::reboot(Time t, bool two_char) {
  streaming_ = false;
  reboot_done_ = t + o_.reboot_time;
  reboot_two_char_ = two_char;
}

Time CyberGloveEmulator::next_due() const {
  Time due = reboot_done_.value_or(kTimeMax);
  if (streaming_) due = std::min(due, stream_rate_.activation(stream_k_));
  return due;
}

void CyberGloveEmulator::advance(Time t, std::vector<uint8_t>& out) {
  for (Time due = next_due(); due <= t; due = next_due()) {
    if (reboot_done_ == due) {
      if (reboot_two_char_) {
        out.insert(out.end(), {uint8_t('^'), uint8_t('R'), cg::kCR, cg::kLF, 0});
      } else {
        out.insert(out.end(), {cg::kReboot, cg::kCR, cg::kLF, 0});
      }
      power_up(due);
      continue;
    }
    record(stream_ascii_ ? 's' : 'S', due, out);
    ++stream_k_;
  }
}

void CyberGloveEmulator::receive(std::span<const uint8_t> in, Time t, std::vector<uint8_t>& out) {
  advance(t, out);
  if (rebooting()) return;  // the CGIU is not listening
  in_.insert(in_.end(), in.begin(), in.end());
  size_t pos = 0;
  while (pos < in_.size()) {
    const size_t n = command(std::span<const uint8_t>(in_).subspan(pos), t, out);
    if (n == 0) break;
    pos = rebooting() ? in_.size() : pos + n;
  }
  in_.erase(in_.begin(), in_.begin() + std::ptrdiff_t(pos));
}

size_t CyberGloveEmulator::command(std::span<const uint8_t> in, Time t, std::vector<uint8_t>& out) {
  const uint8_t c = in[0];
  if (c == cg::kAbort || c == cg::kReinit) {
    streaming_ = false;
    return 1;
  }
  if (c == cg::kReboot) {
    reboot(t, false);
    return 1;
  }
  if (c == '^') {
    if (in.size() < 2) return 0;
    const char k = upper(char(in[1]));
    if (k == 'C' || k == 'I') {
      streaming_ = false;
    } else if (k == 'R') {
      reboot(t, true);
    } else if (!streaming_) {
      error('?', out);
    }
    return 2;
  }
  if (c == 'A') return actuator_command(in, out);
  if (streaming_ || c == cg::kCR || c == cg::kLF || c == ' ') return 1;
  if (c >= 'a' && c <= 'z') return ascii_command(in, t, out);
  switch (c) {
    case 'G':
      record('G', t, out);
      return 1;
    case 'S':
      start_stream(false, t, out);
      return 1;
    case '?':
      if (in.size() < 2) return 0;
      query_command(char(in[1]), out);
      return 2;
    case 'C':
      return calibration_command(in, out);
    case 'T': {
      if (in.size() < 5) return 0;
      const uint32_t args[] = {word(in[1], in[2]), word(in[3], in[4])};
      set_command('T', args, out);
      return 5;
    }
    case 'M':
    case 'P': {
      if (in.size() < 4) return 0;
      const uint32_t mask[] = {cg::decode_mask(in.subspan(1).first<3>())};
      const uint32_t bytes[] = {in[1], in[2], in[3]};
      set_command(char(c), c == 'M' ? std::span<const uint32_t>(mask) : bytes, out);
      return 4;
    }
    default:
      if (std::string_view("BDFJLNQUWY").find(char(c)) != std::string_view::npos) {
        if (in.size() < 2) return 0;
        const uint32_t arg[] = {in[1]};
        set_command(char(c), arg, out);
        return 2;
      }
      error('?', out);
      return 1;
  }
}

size_t CyberGloveEmulator::ascii_command(std::span<const uint8_t> in, Time t,
                                         std::vector<uint8_t>& out) {
  const char c = char(in[0]);
  if (c == 'g' || c == 's') {
    if (c == 'g') record('g', t, out);
    if (c == 's') start_stream(true, t, out);
    return 1;
  }
  const auto cr = std::find(in.begin(), in.end(), cg::kCR);
  if (cr == in.end()) {
    if (in.size() < kMaxAsciiCommand) return 0;
    error('n', out);
    return kMaxAsciiCommand;
  }
  const size_t len = size_t(cr - in.begin()) + 1;
  if (len > kMaxAsciiCommand) {
    error('n', out);
    return len;
  }
  if (std::string_view("bdfjlmnqtuwy").find(c) == std::string_view::npos) {
    error('?', out);
    return len;
  }
  std::vector<uint32_t> args;
  for (size_t i = 1; i + 1 < len;) {
    if (in[i] == ' ') {
      ++i;
      continue;
    }
    uint32_t v = 0;
    for (; i + 1 < len && in[i] != ' '; ++i) {
      if (in[i] < '0' || in[i] > '9' || v > 0xFFFFFF) {
        error('n', out);
        return len;
      }
      v = v * 10 + uint32_t(in[i] - '0');
    }
    args.push_back(v);
  }
  set_command(c, args, out, in.first(len));
  return len;
}

uint32_t CyberGloveEmulator::word(uint8_t first, uint8_t second) const {
  return o_.variant.period_lsb_first ? uint32_t(second) << 8 | first
                                     : uint32_t(first) << 8 | second;
}

void CyberGloveEmulator::set_command(char letter, std::span<const uint32_t> args,
                                     std::vector<uint8_t>& out, std::span<const uint8_t> ascii) {
  const char u = upper(letter);
  const uint32_t a = args.empty() ? 0 : args[0];
  bool ok = args.size() == 1 && a <= 255;
  switch (u) {
    case 'T':
      ok = args.size() == 2 && a >= 1 && a <= 0xFFFF && args[1] <= 0xFFFF;
      if (ok) {
        s_.w1 = uint16_t(a);
        s_.w2 = uint16_t(args[1]);
      }
      break;
    case 'N':
      ok = ok && a >= 1 && int(a) <= o_.sensors;
      if (ok) s_.n = int(a);
      break;
    case 'M':
      ok = args.size() == 1 && a <= 0xFFFFFF && (a & hardware_mask()) != 0;
      if (ok) s_.mask = a;
      break;
    case 'P': {
      ok = args.size() == 3 &&
           std::all_of(args.begin(), args.end(), [](uint32_t b) { return b <= 255; });
      if (!ok) break;
      const uint8_t bytes[] = {uint8_t(args[0]), uint8_t(args[1]), uint8_t(args[2])};
      const cg::ParamFlags f = cg::decode_flags(bytes);
      s_.wrist_switch = f.switch_on;
      s_.light = f.light_on;
      s_.sync_binary = f.ext_sync_binary;
      s_.sync_ascii = f.ext_sync_ascii;
      s_.status = f.status_byte;
      s_.switch_controls_light = f.switch_controls_light;
      s_.filter = f.filter;
      s_.timestamp = f.timestamp;
      s_.quantized = f.quantized;
      break;
    }
    case 'B':
      break;  // accepted; the line speed stays
    default: {
      bool* flag = flag_of(s_, letter == 'y' ? 'y' : u);
      ok = ok && flag != nullptr && a <= 1;
      if (ok) *flag = a == 1;
    }
  }
  if (!ok) return error('n', out);
  using AsciiAck = Variant::AsciiAck;
  if (ascii.empty() || o_.variant.ascii_ack == AsciiAck::kLetter) {
    ack(std::string_view(&letter, 1), out);
  } else if (o_.variant.ascii_ack == AsciiAck::kEcho) {
    ack(std::string_view(reinterpret_cast<const char*>(ascii.data()), ascii.size()), out);
  }
}

size_t CyberGloveEmulator::actuator_command(std::span<const uint8_t> in,
                                            std::vector<uint8_t>& out) {
  if (in.size() < 2) return 0;
  const uint8_t n = in[1];
  const size_t len = n == 0xFF ? 2 + kActuators : 2 + 2 * size_t(n);
  if (in.size() < len) return 0;
  if (!o_.cybertouch) {
    error('?', out);
    return len;
  }
  if (n == 0xFF) {
    std::copy(in.begin() + 2, in.begin() + std::ptrdiff_t(len), s_.actuators.begin());
    ack("A", out);
    return len;
  }
  bool ok = n <= kActuators;
  for (size_t i = 2; ok && i < len; i += 2) ok = in[i] < kActuators;
  if (!ok) {
    error('n', out);
    return len;
  }
  for (size_t i = 2; i < len; i += 2) s_.actuators[in[i]] = in[i + 1];
  ack("A", out);
  return len;
}

size_t CyberGloveEmulator::calibration_command(std::span<const uint8_t> in,
                                               std::vector<uint8_t>& out) {
  if (in.size() < 2) return 0;
  const char sub = char(in[1]);
  const size_t sensors = size_t(o_.sensors);
  if (sub == 'A') {
    const size_t len = 2 + 2 * sensors;
    if (in.size() < len) return 0;
    s_.offsets.assign(in.begin() + 2, in.begin() + std::ptrdiff_t(2 + sensors));
    s_.gains.assign(in.begin() + std::ptrdiff_t(2 + sensors), in.begin() + std::ptrdiff_t(len));
    ack("CA", out);
    return len;
  }
  if (sub != 'O' && sub != 'G') {
    error('?', out);
    return 2;
  }
  if (in.size() < 4) return 0;
  if (in[2] >= sensors) {
    error('n', out);
    return 4;
  }
  (sub == 'O' ? s_.offsets : s_.gains)[in[2]] = in[3];
  ack(sub == 'O' ? "CO" : "CG", out);
  return 4;
}

void CyberGloveEmulator::query_command(char letter, std::vector<uint8_t>& out) const {
  std::vector<uint8_t> d;
  if (const bool* flag = flag_of(s_, letter); flag != nullptr && letter != 'y') {
    d = {uint8_t(*flag ? 1 : 0)};
  } else {
    switch (letter) {
      case 'A':
        if (!o_.cybertouch) return error('?', out);
        d.assign(s_.actuators.begin(), s_.actuators.end());
        break;
      case 'B':
        d = {0};  // divisor 0: 115200 baud
        break;
      case 'C':
        d = s_.offsets;
        d.insert(d.end(), s_.gains.begin(), s_.gains.end());
        break;
      case 'G':
        d = {uint8_t(plugged_ ? 3 : 1)};
        break;
      case 'K':
      case 'M': {
        const auto m = cg::encode_mask(letter == 'K' ? hardware_mask() : s_.mask);
        d.assign(m.begin(), m.end());
        break;
      }
      case 'N':
        d = {uint8_t(s_.n)};
        break;
      case 'P': {
        const auto f = cg::encode_flags(flags());
        d.assign(f.begin(), f.end());
        break;
      }
      case 'R':
        d = {uint8_t(o_.right_handed ? 1 : 0)};
        break;
      case 'S':
        d = {uint8_t(o_.sensors)};
        break;
      case 'T':
        d = {uint8_t(s_.w1 >> 8), uint8_t(s_.w1), uint8_t(s_.w2 >> 8), uint8_t(s_.w2)};
        if (o_.variant.period_lsb_first) d = {d[1], d[0], d[3], d[2]};
        break;
      case 'V':
        d.assign(o_.version.begin(), o_.version.end());
        break;
      case 'i':
        d.assign(o_.info.begin(), o_.info.end());
        break;
      default:
        return error('?', out);
    }
  }
  out.insert(out.end(), {uint8_t('?'), uint8_t(letter)});
  out.insert(out.end(), d.begin(), d.end());
  out.push_back(0);
}

void CyberGloveEmulator::start_stream(bool ascii, Time t, std::vector<uint8_t>& out) {
  if (!plugged_ && !o_.variant.unplugged_record) return error('g', out);
  const int64_t transmission = int64_t(cg::record_size(format())) * 10;
  streaming_ = true;
  stream_ascii_ = ascii;
  stream_rate_ =
      Rate(kTicksPerSecond, std::max<int64_t>(period_ticks(), transmission), Duration{t.ns});
  stream_k_ = 1;
}

void CyberGloveEmulator::record(uint8_t header, Time t, std::vector<uint8_t>& out) {
  const bool ascii = header == 'g' || header == 's';
  if (!plugged_ && (ascii || !o_.variant.unplugged_record)) return error('g', out);
  const GloveReading g = sample_(t);
  if (last_sampled_switch_ != g.wrist_switch) {
    s_.wrist_switch = g.wrist_switch;
    last_sampled_switch_ = g.wrist_switch;
  }
  cg::Record r;
  r.header = header;
  const uint32_t hw = hardware_mask(), enabled = s_.mask & hw;
  for (int bit = 0, sensor = 0; bit < 24; ++bit) {
    if (!(hw >> bit & 1)) continue;
    if ((enabled >> bit & 1) && int(r.values.size()) < s_.n) {
      const int raw = size_t(sensor) < g.counts.size() ? std::max<int>(g.counts[sensor], 1) : 1;
      const int v = (raw - s_.offsets[sensor]) * s_.gains[sensor] / 128;
      r.values.push_back(uint8_t(std::clamp(v, 1, 255)));
    }
    ++sensor;
  }
  if (s_.timestamp) {
    const int64_t d = std::max<int64_t>((t - boot_).ns, 0);
    const int64_t ticks =
        d / 1'000'000'000 * kTicksPerSecond + d % 1'000'000'000 * kTicksPerSecond / 1'000'000'000;
    r.timestamp = uint32_t(ticks);
  }
  if (s_.status) {
    r.status = cg::encode_status(
        {.connected = plugged_, .wrist_switch = s_.wrist_switch, .light = light()});
  }
  if (ascii) return cg::encode_ascii_record(r, out);
  if (!plugged_) r.errors.push_back('g');
  cg::encode_record(r, out);
  if (s_.status && o_.variant.extra_bytes > 0)  // before the error pairs and the NUL
    out.insert(out.end() - std::ptrdiff_t(1 + 2 * r.errors.size()), size_t(o_.variant.extra_bytes),
               uint8_t{0x01});
}

}  // namespace tactus::devices
