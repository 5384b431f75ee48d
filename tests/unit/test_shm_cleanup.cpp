#include <gtest/gtest.h>

#include <fcntl.h>
#include <unistd.h>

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

TEST(ShmCleanup, RemovesOnlyStaleUnusedFastDdsFiles) {
  TempDir dir;
  touch_old(dir.path / "fast_datasharing_dead");      // stale: old, nobody holds it
  touch_old(dir.path / "fastrtps_port7410");          // stale
  touch_old(dir.path / "fastrtps_held");              // old but open in this process
  touch_old(dir.path / "unrelated_file");             // not Fast DDS's
  std::ofstream(dir.path / "fastrtps_young") << "x";  // just made: its creator may not have mapped it yet
  const int fd = ::open((dir.path / "fastrtps_held").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);

  auto removed = remove_stale_shm_files(dir.path, std::chrono::seconds(10));
  std::sort(removed.begin(), removed.end());
  EXPECT_EQ(removed, (std::vector<std::string>{"fast_datasharing_dead", "fastrtps_port7410"}));
  EXPECT_TRUE(fs::exists(dir.path / "fastrtps_held"));
  EXPECT_TRUE(fs::exists(dir.path / "unrelated_file"));
  EXPECT_TRUE(fs::exists(dir.path / "fastrtps_young"));
  ::close(fd);
}

TEST(ShmCleanup, MissingDirectoryIsNotAnError) {
  EXPECT_TRUE(remove_stale_shm_files("/nonexistent/taugait").empty());
}
