// PNG files of rendered frames, written with libpng at fixed settings (zlib level 1, the
// "sub" filter, no time or text chunks), so the same pixels always give the same bytes.
#pragma once

#include <cstdint>
#include <string>

namespace tactus::viz {

// Writes an 8-bit RGB PNG from RGBA pixels (the alpha byte is dropped) given bottom row first,
// as OpenGL reads them; the file's first row is the image's top. Throws RunError if the file
// cannot be written.
void write_png_rgba_bottom_up(const std::string& path, const uint8_t* rgba, int width_px,
                              int height_px);

}  // namespace tactus::viz
