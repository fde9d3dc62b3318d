// Input files (schedules, scenes, models) read without blocking and with bounded memory.
//
// Only a regular file is read: a directory, a FIFO, a socket or a device (/dev/zero) is
// refused before anything is read, and a FIFO is never opened in blocking mode, so a FIFO
// without a writer cannot hang the program. A file larger than the limit is refused from its
// size, and one that grows past it while it is read is refused too. docs/schedules.md states
// the limits.
#pragma once

#include <cstdint>
#include <string>

namespace tactus {

// Schedules and scene files: 64 MiB (a schedule of 5 000 instances is about 0.5 MiB).
inline constexpr uint64_t kMaxTextInputBytes = uint64_t{64} << 20;
// Model files (meshes), and all the files a model pulls in through Inline: 256 MiB.
inline constexpr uint64_t kMaxModelBytes = uint64_t{256} << 20;

// A read-only descriptor (opened with O_NONBLOCK) of a regular file of at most `max_bytes`,
// and its size; the caller closes it. Throws SpecError "<path>: cannot open <what>: <reason>"
// otherwise (a directory, a FIFO, a device, a missing or too large file).
struct InputFd {
  int fd;
  uint64_t size;
};
InputFd open_input_file(const std::string& path, const std::string& what, uint64_t max_bytes);
// The same checks, for readers that take a path (assimp, Coin3D); returns the size.
uint64_t check_input_file(const std::string& path, const std::string& what, uint64_t max_bytes);
// The whole file, after the same checks.
std::string read_input_file(const std::string& path, const std::string& what, uint64_t max_bytes);

}  // namespace tactus
