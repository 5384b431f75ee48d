// A run directory: what a run is (run.yaml), who may write it (an exclusive lock held by the
// one evolution service that runs it), and when a new run may start in it.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <taugait/evolution_service/dispatcher.hpp>

namespace taugait::evolution_service {

// One start or resume of a run: the binary that computed what followed (its source commit and
// build type), the set-up fingerprint then, when (UTC, ISO 8601), and whether it was resumed by
// another binary than the session before it on purpose (--allow-other-binary).
struct RunSession {
  std::string commit, build_type, setup_fingerprint, started;
  bool other_binary = false;
  bool operator==(const RunSession&) const = default;
};

// run.yaml. `run_id` names the run on the wire (requests, results, progress, champion): the
// directory's name plus a random suffix, so that two runs whose directories share a name
// (x/run and y/run, or run hyperneat-1 of two studies) never take each other's results.
struct RunFile {
  std::string run_id, method, neat_config, config_dir;
  std::uint64_t seed = 1;
  std::uint32_t generations = 0, population = 0;
  bool local = false;
  // The robot it evolves (--robot; written only when not the Quadratot, as before robots/ existed).
  std::string robot = "quadratot";
  // The set-up fingerprint of config_dir when the run started ("" in runs from before it was
  // recorded): a resume whose configs differ from it is refused, naming the files.
  std::string setup_fingerprint;
  // Every start and resume, oldest first (empty in runs from before they were recorded).
  std::vector<RunSession> sessions;
};

// neat_config and config_dir are written relative to `dir` and read back as absolute paths, so
// a run directory can move together with its configs, and resuming works from anywhere. The
// file starts with a checksum line, so a hand edit (a changed seed) is noticed.
void write_run_file(const std::filesystem::path& dir, const RunFile& run);
// BadInput naming the file and what is wrong: missing, unreadable, not YAML, a key missing,
// unknown or repeated, or a checksum that does not match (edited by hand).
RunFile read_run_file(const std::filesystem::path& dir);
// The run id in dir/run.yaml, or "" while there is none (yet).
std::string run_id_in(const std::filesystem::path& dir);

// dir/dispatch.yaml: what the DDS dispatch did in this process's session of the run (counts of
// requests, re-dispatches, backups, ignored and rejected results, lost, mismatched and
// unreachable workers, best results re-scored here and contradicted), then when it evaluated
// (unix times of the first generation's start and the last one's end, and the seconds spent in
// generations) and, under `workers:`, each worker's host, seconds from the service listening to
// its joining, results counted, late copies, busy seconds and the part of them spent on late copies. Rewritten after
// every generation, so a stopped run keeps it; a resumed run's file counts from its restart.
struct DispatchTally {
  DispatchCounters dispatch;
  std::uint64_t rescored = 0, contradicted = 0;  // the generations' best, scored again here
  std::map<std::string, WorkerRecord> workers;
  Dispatcher::Time listening_since{};
  std::chrono::system_clock::time_point evaluating_from{}, evaluating_until{};
  double evaluating_seconds = 0;
};
void write_dispatch_file(const std::filesystem::path& dir, const DispatchTally& tally);

// `<directory name>-<8 hex digits from the system's entropy>`, at most 64 characters (the wire's
// bound). Not derived from the seed: it names the run, it does not change what it computes.
std::string new_run_id(const std::filesystem::path& dir);

// The default run directory name: runs/<YYYYmmdd-HHMMSS>-<method>-s<seed>.
std::string default_run_directory(const std::string& method, std::uint64_t seed);

// Whether a new run may be written into `dir`: it may not exist yet, be empty, hold only
// `taugait evolve`'s processes.log, or hold a run of ours that never finished a generation
// (a run.yaml that reads as one, no checkpoint, nothing but a run's own files; it starts again).
// BadInput for a directory that holds a run (resume it) or anybody else's files, naming one.
void check_new_run_directory(const std::filesystem::path& dir);

// An exclusive advisory lock (flock) on dir/run.lock, released when this object or the process
// goes, so a crash never leaves a stale lock. run.lock is opened without following a symlink and
// must be a regular file: a link to someone's file is refused, never truncated. BadInput naming the holder's PID
// when another process holds it: two services may never write one run.
class RunDirectoryLock {
 public:
  explicit RunDirectoryLock(const std::filesystem::path& dir, const std::string& file = "run.lock",
                            const std::string& holder_does = "an evolution of this run is already running");
  ~RunDirectoryLock();
  RunDirectoryLock(const RunDirectoryLock&) = delete;
  RunDirectoryLock& operator=(const RunDirectoryLock&) = delete;

 private:
  int fd_ = -1;
};

// Whether some process holds dir's lock now (for an early, clear refusal before starting one).
bool run_directory_locked(const std::filesystem::path& dir, std::string* holder = nullptr);

}  // namespace taugait::evolution_service
