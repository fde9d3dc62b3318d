// Strict JSON (RFC 8259) for `tactus grasp`, checked before yaml-cpp reads the same text:
// YAML takes what JSON does not (comments, trailing commas, single quotes, NaN, bare words,
// duplicate keys, which yaml-cpp keeps the last of), so every such input is refused here.
//
// Refused, with the line:column of the offending byte (1-based, columns in bytes):
// a byte-order mark; anything but one value and white space (space, tab, CR, LF); trailing
// commas; comments; single-quoted strings; bare words (NaN, Infinity, undefined, ...);
// numbers outside the JSON grammar (01, +1, .5, 1., 0x10); control characters, bad escapes,
// unpaired UTF-16 surrogates and invalid UTF-8 in strings; a key twice in one object
// (compared after unescaping); nesting deeper than kMaxJsonDepth.
#pragma once

#include <string>
#include <string_view>

namespace tactus::cli {

inline constexpr int kMaxJsonDepth = 64;

// Throws SpecError(file:line:column, "not valid JSON: <what is wrong>; <what to do>").
void check_strict_json(const std::string& file, std::string_view text);

}  // namespace tactus::cli
