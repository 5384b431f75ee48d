#include <taugait/evolution_service/run_directory.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/chrono.h>
#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <fstream>
#include <random>
#include <system_error>

#include <taugait/config/config_set.hpp>
#include <taugait/config/field_reader.hpp>
#include <taugait/config/input_file.hpp>
#include <taugait/errors/errors.hpp>
#include <taugait/evolution/serialization.hpp>

namespace taugait::evolution_service {

namespace fs = std::filesystem;
namespace ev = evolution;

namespace {
// Config paths are kept relative to the run directory: a run (or a committed study) can move with
// the configs it names, and a resume from any working directory reads the same files.
std::string relative_to(const fs::path& dir, const std::string& path) {
  const fs::path p(path);
  if (p.is_relative()) return path;  // already relative to the run directory
  const fs::path rel = p.lexically_normal().lexically_relative(fs::absolute(dir).lexically_normal());
  return rel.empty() ? path : rel.string();
}
std::string resolved(const fs::path& dir, const std::string& path) {
  const fs::path p(path);
  return p.is_absolute() ? path : (fs::absolute(dir) / p).lexically_normal().string();
}
}  // namespace

void write_run_file(const fs::path& dir, const RunFile& run) {
  RunFile r = run;
  r.neat_config = relative_to(dir, run.neat_config);
  r.config_dir = relative_to(dir, run.config_dir);
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "taugait_run" << YAML::Value << 1 << YAML::Key << "run_id" << YAML::Value
    << r.run_id << YAML::Key << "method" << YAML::Value << r.method << YAML::Key << "seed" << YAML::Value << r.seed
    << YAML::Key << "generations" << YAML::Value << r.generations << YAML::Key << "population" << YAML::Value
    << r.population << YAML::Key << "neat_config" << YAML::Value << r.neat_config << YAML::Key << "config_dir"
    << YAML::Value << r.config_dir << YAML::Key << "local" << YAML::Value << r.local;
  if (r.robot != config::kDefaultRobot) e << YAML::Key << "robot" << YAML::Value << r.robot;
  if (!r.setup_fingerprint.empty()) e << YAML::Key << "setup_fingerprint" << YAML::Value << r.setup_fingerprint;
  if (!r.sessions.empty()) {
    e << YAML::Key << "sessions" << YAML::Value << YAML::BeginSeq;
    for (const RunSession& s : r.sessions) {
      e << YAML::BeginMap << YAML::Key << "commit" << YAML::Value << s.commit << YAML::Key << "build_type"
        << YAML::Value << s.build_type << YAML::Key << "setup_fingerprint" << YAML::Value << s.setup_fingerprint
        << YAML::Key << "started" << YAML::Value << s.started;
      if (s.other_binary) e << YAML::Key << "other_binary" << YAML::Value << true;
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
  }
  e << YAML::EndMap;
  const std::string body = std::string(e.c_str()) + "\n";
  ev::write_file_atomically(dir / "run.yaml", ev::checksum_line(body) + body);
}

void write_dispatch_file(const fs::path& dir, const DispatchTally& tally) {
  const DispatchCounters& t = tally.dispatch;
  YAML::Emitter e;
  e << YAML::BeginMap;
  const std::pair<const char*, std::uint64_t> rows[] = {
      {"requests", t.sent},
      {"redispatched", t.redispatched},
      {"backup_copies", t.backups},
      {"duplicate_results", t.duplicates},
      {"stale_results", t.stale},
      {"results_for_other_runs", t.foreign},
      {"implausible_results", t.rejected},
      {"workers_lost", t.workers_lost},
      {"mismatched_workers", t.mismatched_workers},
      {"unreachable_workers", t.unreachable_workers},
      {"best_results_rescored", tally.rescored},
      {"rescored_contradicted", tally.contradicted},
  };
  for (const auto& [key, value] : rows) e << YAML::Key << key << YAML::Value << value;
  auto unix_seconds = [](std::chrono::system_clock::time_point when) {
    return std::chrono::duration<double>(when.time_since_epoch()).count();
  };
  e << YAML::Key << "evaluating_from_unix" << YAML::Value << unix_seconds(tally.evaluating_from) << YAML::Key
    << "evaluating_until_unix" << YAML::Value << unix_seconds(tally.evaluating_until) << YAML::Key
    << "evaluating_seconds" << YAML::Value << tally.evaluating_seconds;
  e << YAML::Key << "workers" << YAML::Value << YAML::BeginSeq;
  for (const auto& [id, w] : tally.workers) {
    e << YAML::BeginMap << YAML::Key << "id" << YAML::Value << id << YAML::Key << "host" << YAML::Value << w.host
      << YAML::Key << "joined_after_seconds" << YAML::Value
      << std::chrono::duration<double>(w.joined - tally.listening_since).count() << YAML::Key << "results"
      << YAML::Value << w.results << YAML::Key << "late_copies" << YAML::Value << w.late_copies << YAML::Key
      << "busy_seconds" << YAML::Value << w.busy_seconds << YAML::Key << "wasted_seconds" << YAML::Value
      << w.wasted_seconds << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  ev::write_file_atomically(dir / "dispatch.yaml", std::string(e.c_str()) + "\n");
}

RunFile read_run_file(const fs::path& dir) {
  const fs::path p = dir / "run.yaml";
  const std::optional<std::string> text =
      ev::body_after_checksum_line(config::read_input_file_or_throw<BadInput>(p, 1u << 20, "run file"));
  if (!text)
    throw BadInput("run file '" + p.string() +
                   "': its checksum does not match its content (edited by hand, or damaged); a run's "
                   "seed, method and budget are what its checkpoints were computed with");
  YAML::Node n;
  try {
    n = config::load_text(*text, "run file '" + p.string() + "'");
  } catch (const config::ConfigError& e) {
    throw BadInput(e.what());
  }
  RunFile r;
  try {
    config::FieldReader f(n, "run file '" + p.string() + "'");
    auto need = [&](const char* key) {
      const YAML::Node v = f.node(key);
      if (!v) f.fail(key, "is missing");
      return v;
    };
    if (need("taugait_run").as<int>() != 1) f.fail("taugait_run", "only version 1 is known");
    r.run_id = need("run_id").as<std::string>();
    r.method = need("method").as<std::string>();
    r.seed = need("seed").as<std::uint64_t>();
    r.generations = need("generations").as<std::uint32_t>();
    r.population = need("population").as<std::uint32_t>();
    r.neat_config = need("neat_config").as<std::string>();
    r.config_dir = need("config_dir").as<std::string>();
    r.local = need("local").as<bool>();
    r.robot = f.text("robot", std::string(config::kDefaultRobot));
    r.setup_fingerprint = f.text("setup_fingerprint", "");
    if (const YAML::Node sessions = f.node("sessions")) {
      if (!sessions.IsSequence()) f.fail("sessions", "is not a list");
      for (std::size_t i = 0; i < sessions.size(); ++i) {
        config::FieldReader sf(sessions[i], "run file '" + p.string() + "': sessions[" + std::to_string(i) + "]");
        RunSession s;
        s.commit = sf.text("commit", "");
        s.build_type = sf.text("build_type", "");
        s.setup_fingerprint = sf.text("setup_fingerprint", "");
        s.started = sf.text("started", "");
        s.other_binary = sf.flag("other_binary", false);
        sf.finish();
        r.sessions.push_back(std::move(s));
      }
    }
    f.finish();
  } catch (const config::ConfigError& e) {
    throw BadInput(e.what());
  } catch (const YAML::Exception& e) {
    throw BadInput("run file '" + p.string() + "' has a malformed value: " + e.what());
  }
  r.neat_config = resolved(dir, r.neat_config);
  r.config_dir = resolved(dir, r.config_dir);
  if (r.run_id.empty() || r.run_id.size() > 64)
    throw BadInput("run file '" + p.string() + "': run_id must have 1 to 64 characters");
  return r;
}

std::string run_id_in(const fs::path& dir) {
  std::error_code ec;
  if (!fs::exists(dir / "run.yaml", ec)) return "";
  try {
    return read_run_file(dir).run_id;
  } catch (const BadInput&) {
    return "";  // being written (atomically, so only before it exists) or not ours
  }
}

std::string new_run_id(const fs::path& dir) {
  std::random_device entropy;
  const std::uint32_t suffix = entropy();
  fs::path path = fs::absolute(dir).lexically_normal();
  if (path.filename().empty()) path = path.parent_path();  // "runs/x/" names x
  std::string name = path.filename().string();
  if (name.empty()) name = "run";
  if (name.size() > 55) name.resize(55);
  return fmt::format("{}-{:08x}", name, suffix);
}

std::string default_run_directory(const std::string& method, std::uint64_t seed) {
  return fmt::format("runs/{:%Y%m%d-%H%M%S}-{}-s{}", fmt::localtime(std::time(nullptr)), method, seed);
}

void check_new_run_directory(const fs::path& dir) {
  if (ev::has_run_checkpoint(dir)) {
    throw BadInput("'" + dir.string() + "' already holds a run; resume it with --resume or choose another --out");
  }
  if (!fs::exists(dir)) return;
  // A run that never finished a generation starts again; anything else that calls itself run.yaml
  // is somebody's file.
  const bool our_run = fs::exists(dir / "run.yaml") && !run_id_in(dir).empty();
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto name = e.path().filename();
    const bool ours = name == "processes.log" || name == "run.lock" ||
                      (our_run && (name == "run.yaml" || name == "generations.csv" || name == "dispatch.yaml"));
    if (!ours) {
      throw BadInput("'" + dir.string() + "' is not empty (it holds '" + name.string() + "'" +
                     (name == "run.yaml" ? ", which is not a taugait run file" : "") + "): choose another --out");
    }
  }
}

namespace {
std::string holder_of(const fs::path& lock) {
  std::string error;
  const std::string text = config::read_input_file(lock, 64, "run lock", error);
  const std::string pid = text.substr(0, text.find_first_not_of("0123456789"));
  return pid.empty() ? "another process" : "process " + pid;
}
}  // namespace

RunDirectoryLock::RunDirectoryLock(const fs::path& dir, const std::string& file, const std::string& holder_does) {
  const fs::path path = dir / file;
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
  if (fd_ < 0) {
    const int err = errno;
    throw BadInput("cannot open '" + path.string() + "': " +
                   (err == ELOOP ? std::string("it is a symbolic link, which a run never makes")
                                 : std::generic_category().message(err)));
  }
  if (struct stat st{}; ::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    throw BadInput("'" + path.string() + "' is not a regular file: it is not a run's lock");
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK)
      throw BadInput("'" + dir.string() + "' is in use by " + holder_of(path) + " (" + holder_does + ")");
    throw BadInput("cannot lock '" + path.string() + "': " + std::generic_category().message(err));
  }
  // Who holds it, for the next one's message; the lock, not this text, is what excludes.
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // Only the message suffers.
  }
}

RunDirectoryLock::~RunDirectoryLock() {
  if (fd_ >= 0) ::close(fd_);  // closing the last descriptor releases the flock
}

bool run_directory_locked(const fs::path& dir, std::string* holder) {
  const fs::path path = dir / "run.lock";
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) return false;
  const bool locked = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);
  if (locked && holder) *holder = holder_of(path);
  return locked;
}

}  // namespace taugait::evolution_service
