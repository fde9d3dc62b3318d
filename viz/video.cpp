#include "viz/video.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string_view>

#include "components/kernel/error.h"

namespace tactus::viz {

namespace {

// Single quotes for the shell: ' becomes '\''.
std::string shell_quoted(std::string_view s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::string_view dirs = path == nullptr ? "" : path;
  while (!dirs.empty()) {
    const size_t colon = dirs.find(':');
    const std::string_view dir = dirs.substr(0, colon);
    dirs = colon == std::string_view::npos ? "" : dirs.substr(colon + 1);
    if (dir.empty()) continue;
    const std::string candidate = (std::filesystem::path(dir) / "ffmpeg").string();
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

std::string no_ffmpeg_message() {
  return "--video needs ffmpeg, which is not on PATH: install it (Debian: apt-get install "
         "ffmpeg), or write PNG frames with --frames DIR";
}

VideoPipe::VideoPipe(const std::string& ffmpeg, const std::string& file, int width_px,
                     int height_px, int fps)
    : file_(file),
      frame_bytes_(static_cast<size_t>(width_px) * static_cast<size_t>(height_px) * 4) {
  // yuv420p needs even sizes: the scale filter rounds down to them.
  // `exec setsid`: ffmpeg in a session of its own, so a Ctrl-C at the terminal (SIGINT to the
  // whole process group) reaches only tactus, which then closes the pipe and ffmpeg finishes
  // the video; otherwise ffmpeg would die with it and the run would end in a write error.
  const std::string cmd = "exec setsid " + shell_quoted(ffmpeg) +
                          " -hide_banner -loglevel error -y -f rawvideo -pix_fmt rgba -s " +
                          std::to_string(width_px) + "x" + std::to_string(height_px) +
                          " -framerate " + std::to_string(fps) + " -i - -vf " +
                          shell_quoted("vflip,scale=trunc(iw/2)*2:trunc(ih/2)*2") +
                          " -pix_fmt yuv420p -threads 1 " + shell_quoted(file);
  // A dead ffmpeg must be an error from fwrite, not SIGPIPE ending the process (and its trace).
  signal(SIGPIPE, SIG_IGN);
  pipe_ = popen(cmd.c_str(), "w");
  if (pipe_ == nullptr) throw RunError("--video: cannot start " + ffmpeg);
}

VideoPipe::~VideoPipe() {
  if (pipe_ != nullptr) pclose(pipe_);
}

void VideoPipe::write_rgba_bottom_up(const uint8_t* rgba) {
  if (std::fwrite(rgba, 1, frame_bytes_, pipe_) != frame_bytes_)
    throw RunError("--video " + file_ + ": ffmpeg stopped reading frames (see its message above)");
}

void VideoPipe::close() {
  if (pipe_ == nullptr) return;
  const int status = pclose(pipe_);
  pipe_ = nullptr;
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw RunError("--video " + file_ + ": ffmpeg failed (exit status " +
                   std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                   "; see its message above)");
}

}  // namespace tactus::viz
