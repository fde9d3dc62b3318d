// Renders frames and writes them (PNG files, a video) on a thread of its own, so that the
// simulation does not wait for drawing and encoding.
//
// push() hands a snapshot over and returns; the writer's thread draws it into its own headless
// context and writes it. Frames are written in the order pushed, so the files are the same as
// if they were written on the simulation thread: rendering stays outside the simulation's
// results. At most `queue_depth` snapshots wait; push() blocks while the queue is full (the
// simulation then runs at the writer's pace). A failure on the writer's thread (a full disk,
// ffmpeg exiting) is thrown by the next push() or by finish(), as RunError.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "viz/frame.h"
#include "viz/render_context.h"

namespace tactus::viz {

struct FrameOutput {
  Backend backend = Backend::kOsMesa;
  int width_px = 1280, height_px = 720, fps = 30;
  std::string dir;     // frame_NNNNNN.png files here (NNNNNN = the snapshot's index); "" = none
  std::string video;   // this file through ffmpeg; "" = none
  std::string ffmpeg;  // its path (find_ffmpeg) when `video` is set
  int queue_depth = 4;
};

class FrameWriter {
 public:
  // Starts the thread and creates its context there; throws RunError if that fails.
  // `drawer` must outlive the writer; `skins` (per scene hand, or none) are its own copies.
  FrameWriter(const SceneDrawer& drawer, std::vector<HandSkin> skins, Overlays overlays,
              FrameOutput output);
  ~FrameWriter();  // finishes, ignoring errors
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  void push(FrameSnapshot frame, const Camera& camera);
  // Writes what is queued, stops the thread, closes the video; throws the first failure.
  void finish();

 private:
  struct Job {
    FrameSnapshot frame;
    Camera camera;
  };
  void loop(std::unique_ptr<RenderContext> context);
  void rethrow_failure();
  const SceneDrawer& drawer_;
  std::vector<HandSkin> skins_;  // used on the writer's thread only
  Overlays overlays_;
  FrameOutput output_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool closing_ = false, done_ = false;
  std::exception_ptr failure_;
  std::thread thread_;
};

}  // namespace tactus::viz
