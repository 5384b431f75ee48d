#include <taugait/view/render.hpp>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <stdlib.h>

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <taugait/process/child_process.hpp>
#include <taugait/view/view_json.hpp>
#include <taugait/view/view_model.hpp>
#include <taugait/view/view_server.hpp>

namespace taugait::view {

namespace {

namespace fs = std::filesystem;

// Runs argv with stdout and stderr into `log`; the exit status (128 + signal when killed).
int run(const std::vector<std::string>& argv, const fs::path& log) {
  process::SpawnOptions o;
  o.program = argv.at(0);
  o.log = log.string();
  return process::run_to_completion(argv, o);
}

std::string tail_of(const fs::path& log) {
  std::ifstream in(log);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  return s.size() > 2000 ? "..." + s.substr(s.size() - 2000) : s;
}

struct TempDir {
  fs::path path;
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "taugait-render.XXXXXX").string();
    if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot make a temporary directory for the frames");
    path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

}  // namespace

void render_animation(const ReplayTimeline& timeline, const RenderOptions& o) {
  const std::string ext = o.out.extension().string();
  if (ext != ".gif" && ext != ".mp4")
    throw std::invalid_argument("cannot render " + o.out.string() + ": the output must end .gif or .mp4");
  if (o.width % 2 || o.height % 2) throw std::invalid_argument("the frame size must be even (H.264 needs it)");
  TempDir tmp;
  const fs::path log = tmp.path / "log.txt";

  ViewModel model;
  PageData page;
  page.urdf = o.urdf_text;
  page.config_json = page_config(true, timeline.file, "", 60, timeline.joint_names);
  page.replay_json = replay_json(timeline);
  ServerOptions server_options;
  server_options.port = 0;
  ViewServer server(model, std::move(page), server_options);

  const std::string script = std::string(TAUGAIT_VIEW_WEB_DIR) + "/render_frames.mjs";
  const std::string size = fmt::format("{}x{}", o.width, o.height);
  spdlog::info("render: {} s of {} at {} frames/s in headless Chromium",
               timeline.time.empty() ? 0 : timeline.time.back(), timeline.file, o.fps);
  if (run({"node", script, server.url(), tmp.path.string(), fmt::format("{}", o.fps), size}, log) != 0)
    throw std::runtime_error("the browser could not make the frames:\n" + tail_of(log));
  server.stop();

  const std::string frames = (tmp.path / "frame_%05d.png").string();
  const std::string rate = fmt::format("{}", o.fps);
  std::vector<std::string> encode = {"ffmpeg",     "-nostdin", "-y", "-loglevel", "error",
                                     "-framerate", rate,       "-i", frames};
  if (ext == ".mp4") {
    encode.insert(encode.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "23", "-movflags", "+faststart"});
  } else {
    // One palette for the whole clip, then dithered frames: a small GIF without banding.
    encode.insert(encode.end(),
                  {"-filter_complex", "split[a][b];[a]palettegen=stats_mode=diff[p];[b][p]paletteuse=dither=bayer"});
  }
  const fs::path partial = o.out.string() + ".partial" + ext;
  encode.push_back(partial.string());
  if (run(encode, log) != 0) {
    std::error_code ec;
    fs::remove(partial, ec);
    throw std::runtime_error("ffmpeg could not encode " + o.out.string() + ":\n" + tail_of(log));
  }
  fs::rename(partial, o.out);
}

}  // namespace taugait::view
