#include "viz/png.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

#include "components/kernel/error.h"

namespace tactus::viz {

namespace {

// libpng reports errors by longjmp to png_jmpbuf; this writes everything after the header
// setup, so no C++ object lives between setjmp and a longjmp.
bool write_rows(png_structp png, png_infop info, std::FILE* f, png_bytepp rows, int width_px,
                int height_px) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width_px), static_cast<png_uint_32>(height_px),
               8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE,
               PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);  // the input's fourth byte is skipped
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

void write_png_rgba_bottom_up(const std::string& path, const uint8_t* rgba, int width_px,
                              int height_px) {
  std::vector<png_bytep> rows(static_cast<size_t>(height_px));
  const size_t stride = static_cast<size_t>(width_px) * 4;
  for (int y = 0; y < height_px; ++y)
    rows[static_cast<size_t>(y)] =
        const_cast<png_bytep>(rgba + stride * static_cast<size_t>(height_px - 1 - y));
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) throw RunError("cannot write " + path + ": " + std::strerror(errno));
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png == nullptr ? nullptr : png_create_info_struct(png);
  const bool ok = info != nullptr && write_rows(png, info, f, rows.data(), width_px, height_px);
  png_destroy_write_struct(&png, &info);
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) throw RunError("cannot write " + path + " (libpng failed or disk full)");
}

}  // namespace tactus::viz
