// Removal of Fast DDS shared-memory files left in /dev/shm by processes that died. /dev/shm is
// shared by every user, container and PID namespace of the host, so a file is only removed when
// it is provably dead:
//  - a segment or port with a lock file (<name>_el / <name>_sl) is dead when that lock can be
//    taken: the kernel releases a flock when its holder dies, in whatever namespace it ran (the
//    rule of `fastdds shm clean`). The lock file, the file and a port's sem.<name>_mutex go.
//  - files without such a lock (fast_datasharing_*, and port files Fast DDS 2.9 leaves unlocked,
//    which `fastdds shm clean` misses and which pile up after crashes) are removed only when this
//    process can see every process of the host (it is in the initial PID namespace), none of them
//    maps or holds the file open (from /proc), the file belongs to this user, and it is older
//    than `min_age` (its creator may not have mapped it yet). Elsewhere they are left alone.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace taugait::dds {

struct ShmCleanupRules {
  std::chrono::seconds min_age{10};
  // Whether every process of the host is visible here; by default read from /proc/self/status
  // (NSpid has one entry only in the initial PID namespace). Tests set it.
  bool all_processes_visible = true;
};

// Names of the files removed. Anything that cannot be checked is left alone.
std::vector<std::string> remove_stale_shm_files(const std::filesystem::path& dir, const ShmCleanupRules& rules);
std::vector<std::string> remove_stale_shm_files(const std::filesystem::path& dir = "/dev/shm");

// As above on /dev/shm, at most once per process (called when the first Participant is made).
void remove_stale_shm_files_once();

// True for names Fast DDS creates: fastrtps_*, fast_datasharing_*, sem.fastrtps_*.
bool is_fast_dds_shm_name(const std::string& name);

// Whether this process is in the initial PID namespace (sees every process of the host).
bool in_initial_pid_namespace();

}  // namespace taugait::dds
