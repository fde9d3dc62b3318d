#include "tests/support/viz_support.h"

#include <png.h>

#include <algorithm>
#include <filesystem>

#include <gtest/gtest.h>

#include "tests/support/run_helpers.h"
#include "tools/app/registry.h"

namespace tactus::test {

std::string fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(temp_path("_")).parent_path() / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

System frames_system(const std::string& schedule_file, const viz::FramesRequest& request) {
  Schedule s = load_schedule(schedule_file);
  viz::add_frames(s, request, app::scene_loaders());
  return elaborate(std::move(s), test_registry());
}

viz::Colour Image::at(int column, int row) const {
  const size_t i = (static_cast<size_t>(row) * static_cast<size_t>(width) + column) * 3;
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

Image read_png(const std::string& path) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  Image out;
  if (!png_image_begin_read_from_file(&img, path.c_str())) {
    ADD_FAILURE() << "cannot read " << path << ": " << img.message;
    return out;
  }
  img.format = PNG_FORMAT_RGB;
  out.width = static_cast<int>(img.width);
  out.height = static_cast<int>(img.height);
  out.rgb.resize(PNG_IMAGE_SIZE(img));
  if (!png_image_finish_read(&img, nullptr, out.rgb.data(), 0, nullptr)) {
    ADD_FAILURE() << "cannot decode " << path << ": " << img.message;
    return Image{};
  }
  return out;
}

std::vector<std::string> frame_files(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().rfind("frame_", 0) == 0)
      names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace tactus::test
