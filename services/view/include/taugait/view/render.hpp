// `taugait render`: a trial as an animation for documents. The timeline is served by an
// in-process ViewServer in replay mode; headless Chromium (web/render_frames.mjs, playwright-core)
// seeks the page to every frame's time and saves the 3D scene; Debian's ffmpeg encodes the frames.
#pragma once

#include <filesystem>
#include <string>

#include <taugait/view/replay_timeline.hpp>

namespace taugait::view {

struct RenderOptions {
  std::filesystem::path out;  // .gif or .mp4 (H.264)
  double fps = 20;
  int width = 640, height = 360;  // of the scene
  std::string urdf_text;          // the robot the page draws
};

// Writes options.out. Throws std::invalid_argument for an output type it cannot write, and
// std::runtime_error naming the step that failed (the browser, ffmpeg) with its last output.
// The frames are made in a temporary directory that is removed afterwards.
void render_animation(const ReplayTimeline& timeline, const RenderOptions& options);

}  // namespace taugait::view
