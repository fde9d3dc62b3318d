// The reply-form switches of the byte-level emulators, as `key=value` words of the `emulator`
// parameter and of `tactus emulate --emulator` (hw/emulator_host.h parses the rest). Each
// switch selects one of the forms the public sources disagree on (docs/devices.md,
// "Emulators"); the defaults are the forms the emulators always produced, so a run without
// switches sends the same bytes as before.
//
//   reply=letter|echo|none      CyberGlove: an ASCII set command's acknowledgement
//   unplugged=error|record      CyberGlove: 'e' 'g' NUL, or a whole record with 'e' 'g'
//   extra=0|1|2                 CyberGlove: unexplained bytes after the status byte
//   t_order=msb|lsb             CyberGlove: byte order of binary T and of the ?T reply
//   olist=3char|2char|blanks    FASTRAK: the fields of the O<st> readback
#pragma once

#include <string_view>

#include "models/devices/cyberglove_emulator.h"
#include "models/devices/fastrak_emulator.h"

namespace tactus::devices {

struct EmulatorVariants {
  CyberGloveEmulator::Variant glove;
  fastrak::OutputListForm olist = fastrak::OutputListForm::kThreeChar;
};

inline constexpr std::string_view kVariantWords =
    "reply=letter|echo|none unplugged=error|record extra=0|1|2 t_order=msb|lsb "
    "olist=3char|2char|blanks";

// Sets the switch `key` to `value` and returns true; false if `key` is no switch. Throws
// std::invalid_argument naming the values allowed when `value` is not one of them.
bool apply_variant(std::string_view key, std::string_view value, EmulatorVariants& v);

}  // namespace tactus::devices
