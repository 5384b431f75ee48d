// An environment variable set (or cleared) for one scope, and put back as it was after it: what a
// test uses for the TAUGAIT_* variables that commands and the processes they start read.
#pragma once

#include <cstdlib>
#include <string>

namespace taugait::test {

class ScopedEnv {
 public:
  // `value` nullptr clears the variable.
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* v = std::getenv(name)) saved_ = v, had_ = true;
    value ? setenv(name, value, 1) : unsetenv(name);
  }
  ~ScopedEnv() { had_ ? setenv(name_.c_str(), saved_.c_str(), 1) : unsetenv(name_.c_str()); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_, saved_;
  bool had_ = false;
};

}  // namespace taugait::test
