// Removal of Fast DDS shared-memory files left in /dev/shm by processes that died. Fast DDS 2.9's
// `fastdds shm clean` misses fast_datasharing_* files and unlocked port files (reference/dds.md
// M7), and they pile up after crashes. A file is stale when no live process maps it or holds it
// open (read from /proc) and it is older than `min_age` (a process that is starting may not have
// mapped it yet).
#pragma once

#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace taugait::dds {

// Names of the files removed. Files of other users, or that cannot be checked, are left alone.
std::vector<std::string> remove_stale_shm_files(const std::filesystem::path& dir = "/dev/shm",
                                                std::chrono::seconds min_age = std::chrono::seconds(10));

// As above on /dev/shm, at most once per process (called when the first Participant is made).
void remove_stale_shm_files_once();

// True for names Fast DDS creates: fastrtps_*, fast_datasharing_*, sem.fastrtps_*.
bool is_fast_dds_shm_name(const std::string& name);

}  // namespace taugait::dds
