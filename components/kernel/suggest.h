// "Did you mean ...?" for messages about misspelt names.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace tactus {

// The candidate closest to `unknown` by edit distance if it is close (at most 3 edits), else
// "". Ties go to the first candidate.
std::string closest_name(std::string_view unknown, std::span<const std::string_view> candidates);

}  // namespace tactus
