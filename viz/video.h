// Video through ffmpeg: frames go down a pipe as raw RGBA, ffmpeg encodes them (H.264 in an MP4
// for FILE.mp4, or whatever ffmpeg infers from the file name).
//
// ffmpeg is optional: find_ffmpeg() says whether it is on PATH, so a run that asks for a video
// on a machine without it is refused before it starts, with what to install.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace tactus::viz {

// The full path of the ffmpeg executable on PATH, or "".
std::string find_ffmpeg();
// The message for a machine without it.
std::string no_ffmpeg_message();

class VideoPipe {
 public:
  // Starts `ffmpeg` writing `file` at `fps` frames per second; throws RunError if it cannot.
  VideoPipe(const std::string& ffmpeg, const std::string& file, int width_px, int height_px,
            int fps);
  ~VideoPipe();
  VideoPipe(const VideoPipe&) = delete;
  VideoPipe& operator=(const VideoPipe&) = delete;
  // One frame, width × height × 4 bytes RGBA, bottom row first (ffmpeg flips it).
  void write_rgba_bottom_up(const uint8_t* rgba);
  // Closes the pipe and waits for ffmpeg; throws RunError with its exit status if it failed.
  void close();

 private:
  std::string file_;
  size_t frame_bytes_;
  FILE* pipe_ = nullptr;
};

}  // namespace tactus::viz
