// RunSupervisor on fake processes (no process is started): what `taugait evolve` and
// `taugait experiment run` rely on for starting, watching and stopping their children.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <taugait/process/run_supervisor.hpp>

using namespace taugait::process;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

namespace {

// Every call of every fake, in order, e.g. "start worker a", "terminate svc", "kill svc".
struct Journal {
  std::vector<std::string> lines;
};

struct FakeProcess : Process {
  Journal& journal;
  std::string name;
  bool alive = true;
  bool obeys_sigterm = true;  // false: only SIGKILL stops it
  int exit_status = 0;
  FakeProcess(Journal& j, std::string n) : journal(j), name(std::move(n)) {}
  bool running() override { return alive; }
  void terminate() override {
    journal.lines.push_back("terminate " + name);
    if (obeys_sigterm) {
      alive = false;
      exit_status = 0;
    }
  }
  void kill() override {
    journal.lines.push_back("kill " + name);
    alive = false;
    exit_status = 137;
  }
  int wait(int) override { return alive ? -1 : exit_status; }
};

struct FakeLauncher : Launcher {
  Journal journal;
  std::vector<FakeProcess*> started;
  std::unique_ptr<Process> start(const std::vector<std::string>& args) override {
    journal.lines.push_back("start " + args.at(0) + " " + args.at(1));
    auto p = std::make_unique<FakeProcess>(journal, args.at(1));
    started.push_back(p.get());
    return p;
  }
};

}  // namespace

TEST(RunSupervisor, StopsTheServicesBeforeTheWorkersAndKillsWhatIgnoresSigterm) {
  FakeLauncher launcher;
  RunSupervisor s(launcher, {0, 0});
  s.start_worker({"worker", "w1"});
  s.start_worker({"worker", "w2"});
  s.start_service("run-1", {"evolution", "svc1"});
  s.start_service("run-2", {"evolution", "svc2"});
  launcher.started[3]->obeys_sigterm = false;  // run-2 hangs
  launcher.journal.lines.clear();
  const auto statuses = s.stop();
  EXPECT_THAT(launcher.journal.lines,
              ElementsAre("terminate svc1", "terminate svc2", "kill svc2", "terminate w1", "terminate w2"));
  EXPECT_EQ(statuses.at("run-1"), 0);
  EXPECT_EQ(statuses.at("run-2"), -1) << "had to be killed";
  EXPECT_EQ(s.services_running(), 0u);
  EXPECT_EQ(s.workers(), 0u);
  launcher.journal.lines.clear();
  EXPECT_TRUE(s.stop().empty());
  EXPECT_TRUE(launcher.journal.lines.empty()) << "stop() is idempotent";
}

TEST(RunSupervisor, EachServiceExitIsReportedOnceWithItsStatus) {
  FakeLauncher launcher;
  RunSupervisor s(launcher, {0, 0});
  s.start_service("b", {"evolution", "b"});
  s.start_service("a", {"evolution", "a"});
  EXPECT_TRUE(s.take_exits().empty());
  launcher.started[0]->alive = false;
  launcher.started[0]->exit_status = 3;
  launcher.started[1]->alive = false;
  const auto exits = s.take_exits();
  ASSERT_EQ(exits.size(), 2u);
  EXPECT_EQ(exits[0].name, "a");
  EXPECT_EQ(exits[0].status, 0);
  EXPECT_EQ(exits[1].name, "b");
  EXPECT_EQ(exits[1].status, 3);
  EXPECT_TRUE(s.take_exits().empty());
  EXPECT_EQ(s.services_running(), 0u);
  s.start_service("a", {"evolution", "a2"});  // a finished run's name can run again (a resumed run)
  EXPECT_EQ(s.services_running(), 1u);
}

TEST(RunSupervisor, ARunningServiceCannotBeStartedTwice) {
  FakeLauncher launcher;
  RunSupervisor s(launcher, {0, 0});
  s.start_service("run-1", {"evolution", "x"});
  EXPECT_THAT(
      [&] {
        s.start_service("run-1", {"evolution", "y"});
      },
      ThrowsMessage<std::invalid_argument>(HasSubstr("the service of run 'run-1' is still running")));
  EXPECT_EQ(launcher.started.size(), 1u);
}

TEST(RunSupervisor, ItsEndStopsEverythingInOrder) {
  FakeLauncher launcher;
  {
    RunSupervisor s(launcher, {0, 0});
    s.start_worker({"worker", "w"});
    s.start_service("r", {"evolution", "svc"});
    launcher.journal.lines.clear();
  }
  EXPECT_THAT(launcher.journal.lines, ElementsAre("terminate svc", "terminate w"));
}
