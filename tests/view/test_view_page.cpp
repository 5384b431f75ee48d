// `taugait view` in real headless Chromium (Debian's, driven by playwright-core): the page draws
// the URDF, follows `taugait run`'s simulated trial live, and replays a `run --csv` file.
// TAUGAIT_VIEW_SCREENSHOTS=DIR also saves the screenshots the README shows.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include <taugait/robot/robot.hpp>
#include <taugait/sim/signals_csv.hpp>

#include "json_compare.hpp"
#include "page_driver.hpp"
#include "process.hpp"
#include "waiting.hpp"

using namespace taugait::test;
using namespace std::chrono_literals;

namespace {

const std::string kGenome =
    std::string(TAUGAIT_SOURCE_DIR) + "/docs/results/paper-study/tau-hyperneat-1/champion.genome.yaml";

Process run_taugait(std::vector<std::string> args) {
  args.insert(args.begin(), taugait_bin());
  return Process(args);
}

// Starts a view on a free port; its URL, or "" with the failure recorded.
std::string url_of(Process& view) {
  if (!view.wait_for_stdout("\n", 30s)) {
    ADD_FAILURE() << "the view did not start: " << view.err();
    return "";
  }
  std::smatch m;
  const std::string out = view.out();
  if (!std::regex_search(out, m, std::regex("view: (http://127\\.0\\.0\\.1:[0-9]+/)"))) {
    ADD_FAILURE() << "no URL in " << out;
    return "";
  }
  return m[1];
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void keep_screenshot(const std::string& from, const std::string& name) {
  if (const char* dir = std::getenv("TAUGAIT_VIEW_SCREENSHOTS"); dir && *dir)
    std::filesystem::copy_file(from, std::filesystem::path(dir) / name,
                               std::filesystem::copy_options::overwrite_existing);
}

std::string size() {
  return std::getenv("TAUGAIT_VIEW_SCREENSHOTS") ? "1280x720" : "800x450";
}

}  // namespace

class ViewPage : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!PageDriver::installed())
      GTEST_FAIL()
          << "the browser tests need Debian's chromium and tests/view/js's playwright-core: run scripts/setup.sh";
  }
};

TEST_F(ViewPage, LiveItDrawsTheUrdfAndFollowsTheSimulatedTrial) {
  auto view = run_taugait({"view", "--port", "0"});
  const std::string url = url_of(view);
  ASSERT_FALSE(url.empty());
  PageDriver page(url, size());
  ASSERT_TRUE(page.wait("window.taugait && window.taugait.ready", 60000)) << page.log();
  EXPECT_EQ(page.eval("taugait.linkCount"), 10);
  EXPECT_EQ(page.eval("taugait.jointCount"), 9);
  EXPECT_EQ(page.eval("taugait.movableJointCount"), 9);
  EXPECT_EQ(page.eval("taugait.mode"), "live");

  // An evolution's progress and champion, as `taugait evolve` publishes them (latched).
  auto progress = run_taugait({"topic", "pub", "rt/taugait/run_progress",
                               "{run_id: view-test, method: tau-hyperneat, generation: 3, generations: 10, "
                               "best_fitness: 0.7, mean_fitness: 0.4, best_fitness_ever: 0.75, species: 4}",
                               "--count", "1", "--wait-readers", "1"});
  auto champion = run_taugait({"topic", "pub", "rt/taugait/champion",
                               "{run_id: view-test, generation: 3, fitness: 0.7, fitness_distance: 0.8, "
                               "fitness_frequency: 0.7, distance: 0.96}",
                               "--count", "1", "--wait-readers", "1"});
  ASSERT_EQ(finish(progress, 60s), 0) << progress.err();
  ASSERT_EQ(finish(champion, 60s), 0) << champion.err();
  ASSERT_TRUE(page.wait("taugait.progress && taugait.champion", 20000));
  const auto p = page.eval("taugait.progress");
  EXPECT_EQ(p["run_id"], "view-test");
  ASSERT_EQ(p["history"].size(), 1u);
  EXPECT_EQ(p["history"][0]["generation"], 3);
  EXPECT_EQ(p["history"][0]["best"], 0.7);
  EXPECT_EQ(page.eval("taugait.champion.fitness_distance"), 0.8);
  EXPECT_NE(page.eval("document.getElementById('champion').textContent").get<std::string>().find("0.960 m"),
            std::string::npos);

  // The independent witness of what was published: taugait's own topic echo.
  auto echo = run_taugait({"topic", "echo", "rt/taugait/joint_state", "--json", "--timeout", "120"});
  // A real-time sim and a controller, not `taugait run`: a replay ends its trial (and its sim)
  // when the torso touches the ground, which a starved CPU can make happen in half a second; the
  // sim publishes states whatever the robot does, until it is stopped.
  auto sim = run_taugait({"sim", "--clock", "realtime"});
  auto controller = run_taugait({"controller", "--genome", kGenome});
  ASSERT_TRUE(page.wait("taugait.statesReceived > 40 && taugait.lastState && taugait.lastState.seq > 40", 60000))
      << page.log() << sim.err() << controller.err();
  EXPECT_EQ(page.eval("document.getElementById('owner').textContent"), "sim");
  const std::string a = ::testing::TempDir() + "/view-live-a.png", b = ::testing::TempDir() + "/view-live-b.png";
  ASSERT_TRUE(page.screenshot(a, "#scene"));
  const int frames = page.eval("taugait.frames()").get<int>();
  ASSERT_TRUE(page.wait("taugait.frames() > " + std::to_string(frames + 3), 20000));
  ASSERT_TRUE(page.screenshot(b, "#scene"));
  EXPECT_NE(slurp(a), slurp(b)) << "two frames of a walking robot differ";
  ASSERT_TRUE(page.screenshot(::testing::TempDir() + "/view-live.png"));
  keep_screenshot(::testing::TempDir() + "/view-live.png", "view-live.png");

  controller.signal(SIGTERM);
  ASSERT_EQ(finish(controller, 30s), 0) << controller.err();
  sim.signal(SIGTERM);
  ASSERT_EQ(finish(sim, 30s), 0) << sim.err();
  std::this_thread::sleep_for(1s);  // the last states reach both readers
  echo.signal(SIGTERM);
  finish(echo, 30s);
  const auto published = json_lines(echo.out());
  ASSERT_GT(published.size(), 100u) << echo.err();

  const auto shown = page.eval("({state: taugait.lastState, angles: taugait.sceneJointAngles()})");
  const auto seq = shown["state"]["seq"].get<std::uint64_t>();
  // Best-effort states: the view's last one is the witness's last, or (a sample lost on one side)
  // one of the few before it. Whichever it is, the scene shows exactly that sample.
  const std::uint64_t last_seq = published.back()["seq"].as<std::uint64_t>();
  EXPECT_LE(last_seq - seq, 3u) << "the page shows seq " << seq << ", the last published was " << last_seq;
  const YAML::Node* match = nullptr;
  for (const auto& sample : published)
    if (sample["seq"].as<std::uint64_t>() == seq) match = &sample;
  ASSERT_NE(match, nullptr) << "seq " << seq << " was never published";
  for (std::size_t j = 0; j < taugait::robot::kQuadratotJoints; ++j) {
    const std::string name = taugait::robot::kQuadratotJointNames[j];
    EXPECT_NEAR(shown["angles"][name].get<double>(), (*match)["position"][j].as<double>(), 1e-6) << name;
  }
}

TEST_F(ViewPage, ReplaySeekToTwoSecondsPosesTheRobotFromThatRow) {
  const std::string csv = ::testing::TempDir() + "/view-replay.csv";
  auto run = run_taugait({"run", kGenome, "--lockstep", "--csv", csv});
  ASSERT_EQ(finish(run, 120s), 0) << run.err();

  auto view = run_taugait({"view", "--port", "0", "--replay", csv});
  const std::string url = url_of(view);
  ASSERT_FALSE(url.empty());
  PageDriver page(url, size());
  ASSERT_TRUE(page.wait("window.taugait && window.taugait.ready && taugait.rows > 0", 60000)) << page.log();
  EXPECT_EQ(page.eval("taugait.mode"), "replay");
  EXPECT_EQ(page.eval("taugait.linkCount"), 10);

  // The file's row at 2 s: the last whose time (from the first row) is at most 2 s.
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<double> row_at_2;
  double t0 = NAN;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream cells(line);
    for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
    if (std::isnan(t0)) t0 = v[0];
    if (v[0] - t0 > 2.0) break;
    row_at_2 = v;
  }
  ASSERT_EQ(row_at_2.size(), 1 + 2 * taugait::robot::kQuadratotJoints + 3 + 4u);

  page.eval("taugait.pause(), taugait.seek(2.0)");
  ASSERT_TRUE(page.wait("taugait.lastState && Math.abs(taugait.lastState.time - 2.0) < 0.01", 20000));
  const auto shown =
      page.eval("({state: taugait.lastState, angles: taugait.sceneJointAngles(), pose: taugait.scenePose()})");
  EXPECT_NEAR(shown["state"]["time"].get<double>(), row_at_2[0] - t0, 1e-9);
  for (std::size_t j = 0; j < taugait::robot::kQuadratotJoints; ++j) {
    const std::string name = taugait::robot::kQuadratotJointNames[j];
    EXPECT_NEAR(shown["angles"][name].get<double>(), row_at_2[1 + taugait::robot::kQuadratotJoints + j], 1e-6) << name;
  }
  const std::size_t base = 1 + 2 * taugait::robot::kQuadratotJoints;
  for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(shown["pose"]["position"][k].get<double>(), row_at_2[base + k], 1e-6);
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_NEAR(shown["pose"]["orientation"][k].get<double>(), row_at_2[base + 3 + k], 1e-6);
  ASSERT_TRUE(page.screenshot(::testing::TempDir() + "/view-replay.png"));
  keep_screenshot(::testing::TempDir() + "/view-replay.png", "view-replay.png");
}

// `taugait render`: a 1 s trial as a GIF and an MP4, checked by ffprobe (frames, size).
TEST_F(ViewPage, RenderMakesAnAnimationOfEveryFrame) {
  const std::string csv = ::testing::TempDir() + "/render.csv";
  {
    taugait::sim::TrialSignals s;  // 1 s at 160 Hz, a knee swinging, the torso moving on
    for (int k = 0; k <= 160; ++k) {
      taugait::robot::JointArray q(taugait::robot::kQuadratotJoints);
      q[1] = 0.5 * std::sin(6.28 * k / 160.0);
      s.time.push_back(k / 160.0);
      s.command.push_back(q);
      s.position.push_back(q);
      s.base_position.push_back({0.1 * k / 160.0, 0, 0.15});
      s.base_orientation.push_back({0, 0, 0, 1});
    }
    std::ofstream f(csv);
    taugait::sim::write_signals_csv(
        f, s, {std::begin(taugait::robot::kQuadratotJointNames), std::end(taugait::robot::kQuadratotJointNames)});
  }
  for (const std::string ext : {"gif", "mp4"}) {
    const std::string out = ::testing::TempDir() + "/render." + ext;
    std::filesystem::remove(out);
    auto render = run_taugait({"render", csv, "-o", out, "--fps", "10", "--size", "320x180"});
    ASSERT_EQ(finish(render, 180s), 0) << render.err();
    Process probe({"/usr/bin/ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                   "stream=width,height,nb_read_frames", "-of", "csv=p=0", out});
    ASSERT_EQ(finish(probe, 60s), 0) << probe.err();
    EXPECT_EQ(probe.out(), "320,180,11\n") << ext << ": 1 s at 10 frames/s is frames 0..10";
  }
  auto bad = run_taugait({"render", csv, "-o", ::testing::TempDir() + "/render.avi"});
  EXPECT_EQ(finish(bad, 60s), 1);
  EXPECT_NE(bad.err().find("must end .gif or .mp4"), std::string::npos) << bad.err();
}
