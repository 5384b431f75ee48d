#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <taugait/dds/shm_cleanup.hpp>

namespace fs = std::filesystem;
using taugait::dds::is_fast_dds_shm_name;
using taugait::dds::remove_stale_shm_files;

namespace {
struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/taugait_shm_XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { fs::remove_all(path); }
};

void touch_old(const fs::path& p) {
  std::ofstream(p) << "x";
  fs::last_write_time(p, fs::file_time_type::clock::now() - std::chrono::minutes(5));
}
}  // namespace

TEST(ShmCleanup, RecognisesFastDdsNames) {
  EXPECT_TRUE(is_fast_dds_shm_name("fastrtps_3c5a8e33d1b1f2a4"));
  EXPECT_TRUE(is_fast_dds_shm_name("fastrtps_port7412_el"));
  EXPECT_TRUE(is_fast_dds_shm_name("fast_datasharing_01.0f.4e.2c_0.0.1.3"));
  EXPECT_TRUE(is_fast_dds_shm_name("sem.fastrtps_port7410_mutex"));
  EXPECT_FALSE(is_fast_dds_shm_name("pulse-shm-1234"));
  EXPECT_FALSE(is_fast_dds_shm_name("sem.other"));
}

TEST(ShmCleanup, LocklessFilesGoOnlyWhenUnusedOldOursAndEveryProcessIsVisible) {
  TempDir dir;
  touch_old(dir.path / "fast_datasharing_dead");        // stale: old, nobody holds it
  touch_old(dir.path / "fastrtps_port7410");            // stale (a port Fast DDS left unlocked)
  touch_old(dir.path / "sem.fastrtps_port7410_mutex");  // its mutex
  touch_old(dir.path / "fastrtps_held");                // old but open in this process
  touch_old(dir.path / "unrelated_file");               // not Fast DDS's
  touch_old(dir.path / "fast_datasharing_theirs");      // another user's
  ASSERT_EQ(::chown((dir.path / "fast_datasharing_theirs").c_str(), 12345, 12345), 0);
  std::ofstream(dir.path / "fastrtps_young") << "x";  // just made: its creator may not have mapped it yet
  const int fd = ::open((dir.path / "fastrtps_held").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);

  // Inside a PID namespace other processes could be using them unseen: all stay.
  EXPECT_TRUE(remove_stale_shm_files(dir.path, {std::chrono::seconds(10), false}).empty());
  auto removed = remove_stale_shm_files(dir.path, {std::chrono::seconds(10), true});
  std::sort(removed.begin(), removed.end());
  EXPECT_EQ(removed,
            (std::vector<std::string>{"fast_datasharing_dead", "fastrtps_port7410", "sem.fastrtps_port7410_mutex"}));
  EXPECT_TRUE(fs::exists(dir.path / "fastrtps_held"));
  EXPECT_TRUE(fs::exists(dir.path / "unrelated_file"));
  EXPECT_TRUE(fs::exists(dir.path / "fast_datasharing_theirs"));
  EXPECT_TRUE(fs::exists(dir.path / "fastrtps_young"));
  ::close(fd);
}

TEST(ShmCleanup, ASegmentGoesWhenItsLockIsFreeInAnyNamespace) {
  TempDir dir;
  for (const char* name :
       {"fastrtps_aaaaaaaaaaaaaaaa", "fastrtps_aaaaaaaaaaaaaaaa_el", "fastrtps_bbbbbbbbbbbbbbbb",
        "fastrtps_bbbbbbbbbbbbbbbb_el", "fastrtps_port7411", "fastrtps_port7411_el", "sem.fastrtps_port7411_mutex",
        "fastrtps_port7413", "fastrtps_port7413_el", "sem.fastrtps_port7413_mutex"})
    touch_old(dir.path / name);
  // A live owner holds its lock (as Fast DDS does for as long as the segment or port is open).
  const int b = ::open((dir.path / "fastrtps_bbbbbbbbbbbbbbbb_el").c_str(), O_RDONLY);
  const int port = ::open((dir.path / "fastrtps_port7413_el").c_str(), O_RDONLY);
  ASSERT_EQ(::flock(b, LOCK_EX | LOCK_NB), 0);
  ASSERT_EQ(::flock(port, LOCK_SH | LOCK_NB), 0);
  // Even where not every process is visible: the lock is the kernel's word.
  auto removed = remove_stale_shm_files(dir.path, {std::chrono::seconds(10), false});
  std::sort(removed.begin(), removed.end());
  EXPECT_EQ(removed,
            (std::vector<std::string>{"fastrtps_aaaaaaaaaaaaaaaa", "fastrtps_aaaaaaaaaaaaaaaa_el", "fastrtps_port7411",
                                      "fastrtps_port7411_el", "sem.fastrtps_port7411_mutex"}));
  // Live ones stay, with the lockless rule too.
  EXPECT_TRUE(remove_stale_shm_files(dir.path, {std::chrono::seconds(10), true}).empty());
  EXPECT_TRUE(fs::exists(dir.path / "sem.fastrtps_port7413_mutex"));
  ::close(b);
  ::close(port);
  removed = remove_stale_shm_files(dir.path, {std::chrono::seconds(10), false});
  EXPECT_EQ(removed.size(), 5u);  // the owners are gone now
}

TEST(ShmCleanup, MissingDirectoryIsNotAnError) {
  EXPECT_TRUE(remove_stale_shm_files("/nonexistent/taugait").empty());
}
