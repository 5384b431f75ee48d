// A process::Launcher that starts nothing: fake processes that record every call, so tests drive
// RunSupervisor and what is built on it (StudyRunner) without a child process.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <taugait/process/run_supervisor.hpp>

namespace taugait::test {

// Every call of every fake, in order, e.g. "start worker a", "terminate svc", "kill svc".
struct Journal {
  std::vector<std::string> lines;
};

// Named by its second argument; exits when the test sets `alive` to false.
struct FakeProcess : process::Process {
  Journal& journal;
  std::string name;
  std::vector<std::string> args;
  bool alive = true;
  bool obeys_sigterm = true;  // false: only SIGKILL stops it
  int exit_status = 0;
  FakeProcess(Journal& j, std::vector<std::string> a) : journal(j), name(a.at(1)), args(std::move(a)) {}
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

struct FakeLauncher : process::Launcher {
  Journal journal;
  std::vector<FakeProcess*> started;  // owned by the supervisor
  std::unique_ptr<process::Process> start(const std::vector<std::string>& args) override {
    journal.lines.push_back("start " + args.at(0) + " " + args.at(1));
    auto p = std::make_unique<FakeProcess>(journal, args);
    started.push_back(p.get());
    return p;
  }
};

}  // namespace taugait::test
