// Child processes: exit status, a program that is not there, the log, a cleared signal mask, and
// a child stopped when its owner goes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <signal.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <taugait/process/child_process.hpp>

namespace pr = taugait::process;
using ::testing::AllOf;
using ::testing::Field;
using ::testing::Throws;

namespace {
MATCHER_P(WhatHas, text, "whose what() holds \"" + std::string(text) + "\"") {
  return std::string(arg.what()).find(text) != std::string::npos;
}

pr::SpawnOptions program(const std::string& name, const std::string& log = "") {
  pr::SpawnOptions o;
  o.program = name;
  o.log = log;
  return o;
}
}  // namespace

TEST(ChildProcess, ExitStatusAndAProgramThatIsNotThere) {
  EXPECT_EQ(pr::run_to_completion({"sh", "-c", "exit 3"}, program("sh")), 3);
  EXPECT_THAT([] { (void)pr::run_to_completion({"nope"}, program("taugait-no-such-program")); },
              Throws<pr::SpawnError>(AllOf(Field(&pr::SpawnError::code, ENOENT), WhatHas("taugait-no-such-program"))))
      << "started a program that does not exist";
}

TEST(ChildProcess, StdoutAndStderrAreAppendedToTheLog) {
  const std::string log = ::testing::TempDir() + "/child-process.log";
  std::ofstream(log) << "before\n";
  EXPECT_EQ(pr::run_to_completion({"sh", "-c", "echo out; echo err >&2"}, program("sh", log)), 0);
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "before\nout\nerr\n");
}

TEST(ChildProcess, AParentsBlockedSignalsAreNotPassedOnAndTheOwnerStopsItsChild) {
  // Participants block SIGINT/SIGTERM for their shutdown thread; a child must still hear them.
  sigset_t term, old;
  sigemptyset(&term);
  sigaddset(&term, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &term, &old);
  int pid = -1;
  {
    pr::ChildProcess sleeper({"sleep", "30"}, program("sleep"));
    pid = sleeper.pid();
    EXPECT_TRUE(sleeper.running());
    EXPECT_EQ(sleeper.wait(50), -1) << "still running";
    sleeper.terminate();
    EXPECT_EQ(sleeper.wait(5000), 128 + SIGTERM);
  }
  {
    pr::ChildProcess sleeper({"sleep", "30"}, program("sleep"));
    pid = sleeper.pid();
  }  // its owner goes: stopped and reaped
  EXPECT_EQ(kill(pid, 0), -1);
  EXPECT_EQ(errno, ESRCH);
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
}

// A log that cannot be written is named (a read-only file system, a full disk or a missing
// directory used to read "cannot start `taugait`").
TEST(ChildProcess, ALogThatCannotBeWrittenIsNamed) {
  const std::string log = "/nonexistent-dir/child.log";
  EXPECT_THAT(
      [&] {
        (void)pr::run_to_completion({"sh", "-c", "exit 0"}, program("sh", log));
      },
      Throws<pr::SpawnError>(AllOf(Field(&pr::SpawnError::code, ENOENT),
                                   WhatHas("its log '/nonexistent-dir/child.log' cannot be written"))))
      << "started with a log that cannot be written";
}
