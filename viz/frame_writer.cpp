#include "viz/frame_writer.h"

#include <cstdio>
#include <filesystem>
#include <future>
#include <utility>

#include "components/kernel/error.h"
#include "viz/png.h"
#include "viz/video.h"

namespace tactus::viz {

FrameWriter::FrameWriter(const SceneDrawer& drawer, std::vector<HandSkin> skins, Overlays overlays,
                         FrameOutput output)
    : drawer_(drawer), skins_(std::move(skins)), overlays_(overlays), output_(std::move(output)) {
  std::promise<void> started;
  std::future<void> ready = started.get_future();
  thread_ = std::thread([this, &started] {
    std::unique_ptr<RenderContext> context;
    try {
      context = make_headless_context(output_.backend, output_.width_px, output_.height_px);
    } catch (...) {
      started.set_exception(std::current_exception());
      return;
    }
    started.set_value();
    loop(std::move(context));
  });
  try {
    ready.get();
  } catch (...) {
    thread_.join();
    throw;
  }
}

FrameWriter::~FrameWriter() {
  try {
    finish();
  } catch (const std::exception&) {
    // Reported by finish() when the run ends normally; a run that failed has its own error.
  }
}

void FrameWriter::rethrow_failure() {
  if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
}

void FrameWriter::push(FrameSnapshot frame, const Camera& camera) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock,
                [&] { return done_ || static_cast<int>(queue_.size()) < output_.queue_depth; });
  rethrow_failure();
  if (done_) throw RunError("frames: the frame writer has stopped");
  queue_.push_back({std::move(frame), camera});
  changed_.notify_all();
}

void FrameWriter::finish() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
    changed_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
  std::lock_guard lock(mutex_);
  rethrow_failure();
}

void FrameWriter::loop(std::unique_ptr<RenderContext> context) {
  const int w = output_.width_px, h = output_.height_px;
  try {
    std::unique_ptr<VideoPipe> video;
    if (!output_.video.empty())
      video = std::make_unique<VideoPipe>(output_.ffmpeg, output_.video, w, h, output_.fps);
    for (;;) {
      Job job;
      {
        std::unique_lock lock(mutex_);
        changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
        if (queue_.empty()) break;
        job = std::move(queue_.front());
        queue_.pop_front();
        changed_.notify_all();
      }
      render_frame(context->gl(), drawer_, job.camera, w, h, job.frame, overlays_, skins_);
      const uint8_t* rgba = context->read_rgba();
      if (!output_.dir.empty()) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%06lld.png",
                      static_cast<long long>(job.frame.index));
        write_png_rgba_bottom_up((std::filesystem::path(output_.dir) / name).string(), rgba, w, h);
      }
      if (video) video->write_rgba_bottom_up(rgba);
    }
    if (video) video->close();
  } catch (...) {
    std::lock_guard lock(mutex_);
    failure_ = std::current_exception();
  }
  std::lock_guard lock(mutex_);
  done_ = true;
  queue_.clear();
  changed_.notify_all();
}

}  // namespace tactus::viz
