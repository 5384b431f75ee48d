// RunSupervisor on fake processes (no process is started): what `taugait evolve` and
// `taugait experiment run` rely on for starting, watching and stopping their children.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <taugait/process/run_supervisor.hpp>

#include "fake_processes.hpp"

using namespace taugait::process;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

using taugait::test::FakeLauncher;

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
