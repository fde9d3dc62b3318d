// Rendering tests: fresh directories, the renderer added as --frames adds it, and PNG frames
// read back.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/kernel/executor.h"
#include "viz/draw.h"
#include "viz/wiring.h"

namespace tactus::test {

// An empty directory under the test's temporary directory.
std::string fresh_dir(const std::string& name);

// Loads a schedule file, adds the renderer as `tactus run --frames` does, elaborates.
System frames_system(const std::string& schedule_file, const viz::FramesRequest& request);

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;  // top row first
  viz::Colour at(int column, int row) const;
};
// Reads a PNG as 8-bit RGB; fails the test (and returns an empty image) if it cannot.
Image read_png(const std::string& path);

// The frame_*.png names in `dir`, sorted.
std::vector<std::string> frame_files(const std::string& dir);

}  // namespace tactus::test
