// What each file of a run is for, so that no output overwrites an input or another output.
//
// Two paths name the same file if both exist and have the same device and inode (so ./x, x, a
// symbolic link to x and a hard link of x all do), or if neither exists and their absolute,
// normalised paths (symbolic links of existing folders resolved) are equal. Character devices
// (/dev/null, /dev/full, a terminal) are never a clash.
#pragma once

#include <string>
#include <vector>

namespace tactus {

struct FileRole {
  std::string path;
  std::string role;  // for messages: "the schedule", "the trace (--trace)"
};

// SpecError (before anything is written) naming the file and both roles if an output is one of
// the inputs, or two outputs are one file.
void refuse_clobbering(const std::vector<FileRole>& inputs, const std::vector<FileRole>& outputs);

}  // namespace tactus
