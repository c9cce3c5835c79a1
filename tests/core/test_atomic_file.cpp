// AtomicFile: outputs appear whole or not at all, and what a killed writer left is cleaned up.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/util/AtomicFile.h"

namespace sharksim {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sharksim-atomic-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A temporary as a writer would leave it, `age` old.
  fs::path leftover(const std::string& name, std::chrono::seconds age) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << "half-written";
    fs::last_write_time(path, fs::file_time_type::clock::now() - age);
    return path;
  }

  static std::string contents(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }

  fs::path dir_;
};

TEST_F(AtomicFileTest, CommitReplacesTheTargetWholeAndLeavesNoTemporary) {
  const fs::path target = dir_ / "out.csv";
  std::ofstream(target) << "old";
  {
    AtomicFile file(target.string());
    file.stream() << "new contents";
    EXPECT_EQ(contents(target), "old");  // nothing visible before commit
    file.commit();
  }
  EXPECT_EQ(contents(target), "new contents");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

TEST_F(AtomicFileTest, AnAbandonedWriteLeavesTheTargetAndNoTemporary) {
  const fs::path target = dir_ / "out.csv";
  std::ofstream(target) << "old";
  {
    AtomicFile file(target.string());
    file.stream() << "partial";
  }  // no commit: an exception, a cancelled export
  EXPECT_EQ(contents(target), "old");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 1);
}

// SIGKILL runs no destructor: the temporary stays until the next writer in that directory
// finds it unlocked and over a minute old.
TEST_F(AtomicFileTest, TemporariesOfKilledWritersAreSweptByTheNextWriter) {
  const fs::path killed = leftover(".sharksim-Ab3xYz", std::chrono::seconds(120));
  const fs::path fresh = leftover(".sharksim-Fresh1", std::chrono::seconds(5));
  const fs::path live = leftover(".sharksim-Live01", std::chrono::seconds(600));
  const fs::path user_file = leftover(".sharksim-notes.txt", std::chrono::seconds(600));
  // A writer still running holds the lock on its temporary (as AtomicFile does).
  const int live_fd = ::open(live.c_str(), O_RDONLY | O_CLOEXEC);
  ASSERT_GE(live_fd, 0);
  ASSERT_EQ(::flock(live_fd, LOCK_EX | LOCK_NB), 0);

  AtomicFile file((dir_ / "out.png").string());
  file.stream() << "png";
  file.commit();
  ::close(live_fd);

  EXPECT_FALSE(fs::exists(killed));
  EXPECT_TRUE(fs::exists(fresh)) << "may belong to a writer between mkstemp and flock";
  EXPECT_TRUE(fs::exists(live)) << "its writer holds the lock";
  EXPECT_TRUE(fs::exists(user_file)) << "not a name AtomicFile makes";
  EXPECT_EQ(contents(dir_ / "out.png"), "png");
}

TEST_F(AtomicFileTest, ALiveWritersTemporaryIsLockedAgainstTheSweep) {
  AtomicFile first((dir_ / "a.csv").string());
  first.stream() << "a";
  first.stream().flush();
  fs::last_write_time(first.temporaryPath(),
                      fs::file_time_type::clock::now() - std::chrono::hours(1));
  AtomicFile second((dir_ / "b.csv").string());  // sweeps the directory
  EXPECT_TRUE(fs::exists(first.temporaryPath()));
  first.commit();
  second.stream() << "b";
  second.commit();
  EXPECT_EQ(contents(dir_ / "a.csv"), "a");
  EXPECT_EQ(contents(dir_ / "b.csv"), "b");
}

TEST_F(AtomicFileTest, ACommittedFileIsReadableLikeAnyFileTheUserWrites) {
  const mode_t mask = ::umask(022);
  {
    AtomicFile file((dir_ / "out.csv").string());
    file.stream() << "x";
    file.commit();
  }
  ::umask(mask);
  EXPECT_EQ(fs::status(dir_ / "out.csv").permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
                fs::perms::others_read);
}

}  // namespace
}  // namespace sharksim
