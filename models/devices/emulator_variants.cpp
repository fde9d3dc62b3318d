#include "models/devices/emulator_variants.h"

#include <array>
#include <stdexcept>
#include <string>
#include <utility>

namespace tactus::devices {
namespace {

// The index of `value` among `names`; throws naming them all.
template <size_t N>
size_t choose(std::string_view value, const std::array<std::string_view, N>& names) {
  for (size_t i = 0; i < N; ++i)
    if (names[i] == value) return i;
  std::string allowed;
  for (size_t i = 0; i < N; ++i)
    allowed += std::string(i == 0 ? "" : i + 1 == N ? " or " : ", ") + std::string(names[i]);
  throw std::invalid_argument("expected " + allowed);
}

}  // namespace

bool apply_variant(std::string_view key, std::string_view value, EmulatorVariants& v) {
  using AsciiAck = CyberGloveEmulator::Variant::AsciiAck;
  using fastrak::OutputListForm;
  if (key == "reply") {
    constexpr std::array<AsciiAck, 3> kForms{AsciiAck::kLetter, AsciiAck::kEcho, AsciiAck::kNone};
    v.glove.ascii_ack = kForms[choose<3>(value, {"letter", "echo", "none"})];
  } else if (key == "unplugged") {
    v.glove.unplugged_record = choose<2>(value, {"error", "record"}) == 1;
  } else if (key == "extra") {
    v.glove.extra_bytes = int(choose<3>(value, {"0", "1", "2"}));
  } else if (key == "t_order") {
    v.glove.period_lsb_first = choose<2>(value, {"msb", "lsb"}) == 1;
  } else if (key == "olist") {
    constexpr std::array<OutputListForm, 3> kForms{
        OutputListForm::kThreeChar, OutputListForm::kTwoChar, OutputListForm::kBlanks};
    v.olist = kForms[choose<3>(value, {"3char", "2char", "blanks"})];
  } else {
    return false;
  }
  return true;
}

}  // namespace tactus::devices
