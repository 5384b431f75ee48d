// taugait's error vocabulary: what went wrong, by kind, so that every command says it the same
// way and exits with the same status for it. Libraries throw these (or types derived from
// them: evolution::InvalidInput, config::ConfigError, sim::ModelError, recording::McapError are
// BadInput; hardware::SerialError and process::SpawnError are Unavailable); the CLI maps them to
// exit statuses in one place, exit_status_of().
#pragma once

#include <exception>
#include <stdexcept>

namespace taugait {

// Input the user can fix: a file, a config, an option, a genome, a study directory. The message
// names the input and the defect.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Something the command needs is not there or does not answer: a serial port, a device, a
// program to start. The message names it.
struct Unavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Exit statuses of `taugait`.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;        // the command ran and failed (anything not below)
inline constexpr int kExitBadInput = 2;       // BadInput, and a refused command line
inline constexpr int kExitUnavailable = 3;    // Unavailable
inline constexpr int kExitInterrupted = 130;  // SIGINT or SIGTERM: stopped, with what was finished kept

inline int exit_status_of(const std::exception& e) {
  if (dynamic_cast<const BadInput*>(&e)) return kExitBadInput;
  if (dynamic_cast<const Unavailable*>(&e)) return kExitUnavailable;
  return kExitFailure;
}

}  // namespace taugait
