#include "core/util/AtomicFile.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace sharksim {
namespace {

std::mutex& inputsMutex() {
  static std::mutex mutex;
  return mutex;
}

std::vector<std::string>& protectedInputs() {
  static std::vector<std::string> inputs;
  return inputs;
}

bool isProtected(const std::string& target, const std::string& extra) {
  namespace fs = std::filesystem;
  std::error_code ec;
  auto same = [&](const std::string& input) {
    return !input.empty() && fs::equivalent(target, input, ec);  // false when either is missing
  };
  if (same(extra)) return true;
  std::lock_guard<std::mutex> lock(inputsMutex());
  for (const std::string& input : protectedInputs()) {
    if (same(input)) return true;
  }
  return false;
}

constexpr const char* kTemporaryPrefix = ".sharksim-";
// A temporary younger than this is never swept: another writer may have made it with mkstemp
// and not yet locked it.
constexpr time_t kSweepAge_s = 60;

// Removes temporaries that writers killed mid-write left behind (SIGKILL, power loss: nothing
// ran their destructor). A live writer holds an exclusive flock on its temporary for as long as
// it exists, and the kernel drops the lock when the process dies, so a temporary whose lock we
// can take, and that is older than a minute, has no writer.
void sweepAbandonedTemporaries(const std::filesystem::path& directory) {
  const std::string dir = directory.empty() ? std::string(".") : directory.string();
  DIR* listing = ::opendir(dir.c_str());
  if (listing == nullptr) return;
  const time_t now = ::time(nullptr);
  while (const dirent* entry = ::readdir(listing)) {
    const std::string name = entry->d_name;
    if (name.size() != std::strlen(kTemporaryPrefix) + 6 || name.rfind(kTemporaryPrefix, 0) != 0)
      continue;
    const int fd = ::openat(::dirfd(listing), name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) continue;
    struct stat info {};
    if (::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && info.st_uid == ::geteuid() &&
        now - info.st_mtime > kSweepAge_s && ::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      ::unlinkat(::dirfd(listing), name.c_str(), 0);
    }
    ::close(fd);
  }
  ::closedir(listing);
}

// Makes the rename durable: without it a crash soon after could leave the old file, or none.
void syncDirectory(const std::filesystem::path& directory) {
  const std::string dir = directory.empty() ? std::string(".") : directory.string();
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void protectInputFile(const std::string& path) {
  std::lock_guard<std::mutex> lock(inputsMutex());
  protectedInputs().push_back(path);
}

AtomicFile::AtomicFile(std::string target, const std::string& protected_input)
    : target_(std::move(target)) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status status = fs::status(target_, ec);
  if (fs::exists(status)) {
    if (isProtected(target_, protected_input)) {
      throw OutputError(target_ + ": refusing to overwrite the input file");
    }
    if (fs::is_directory(status)) {
      throw OutputError(target_ + ": is a directory; expected an output file name");
    }
    if (!fs::is_regular_file(status)) {
      throw OutputError(target_ +
                        ": is not a regular file (a device or FIFO); expected an output file name");
    }
  }
  // mkstemp gives a unique name in the target's directory, so the final rename stays on one
  // file system and is atomic. The name is short and fixed, so any legal output name works
  // (appending to a 250-byte name overflowed NAME_MAX).
  const fs::path parent = fs::path(target_).parent_path();
  sweepAbandonedTemporaries(parent);
  const std::string pattern = (parent / (std::string(kTemporaryPrefix) + "XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  lock_fd_ = ::mkostemp(name.data(), O_CLOEXEC);
  if (lock_fd_ < 0) {
    throw OutputError(target_ + ": cannot write: " + std::strerror(errno));
  }
  ::flock(lock_fd_, LOCK_EX);  // held until commit or destruction: see sweepAbandonedTemporaries
  temporary_ = name.data();
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    const int error = errno;
    std::remove(temporary_.c_str());
    ::close(lock_fd_);
    throw OutputError(target_ + ": cannot write: " + std::strerror(error));
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temporary_.c_str());
  }
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  // fsync before the rename, so the name never points at data still only in the page cache.
  if (!ok || out_.fail() || ::fsync(lock_fd_) != 0) {
    throw OutputError(target_ + ": write failed (disk full?)");
  }
  // mkstemp creates 0600; outputs should be readable like any file the user writes.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  std::filesystem::permissions(temporary_, static_cast<std::filesystem::perms>(0666 & ~mask),
                               std::filesystem::perm_options::replace);
  if (std::rename(temporary_.c_str(), target_.c_str()) != 0) {
    throw OutputError(target_ + ": cannot write: " + std::strerror(errno));
  }
  committed_ = true;
  syncDirectory(std::filesystem::path(target_).parent_path());
}

}  // namespace sharksim
