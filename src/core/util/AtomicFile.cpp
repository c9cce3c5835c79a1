#include "core/util/AtomicFile.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace sharksim {

AtomicFile::AtomicFile(std::string target, const std::string& protected_input)
    : target_(std::move(target)) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!protected_input.empty() && fs::exists(target_, ec) &&
      fs::equivalent(target_, protected_input, ec)) {
    throw OutputError(target_ + ": refusing to overwrite the input file");
  }
  if (fs::is_directory(target_, ec)) {
    throw OutputError(target_ + ": is a directory; expected an output file name");
  }
  // mkstemp gives a unique name in the target's directory, so the final rename stays on one
  // file system and is atomic.
  std::vector<char> name(target_.begin(), target_.end());
  const std::string suffix = ".tmp-XXXXXX";
  name.insert(name.end(), suffix.begin(), suffix.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    throw OutputError(target_ + ": cannot write: " + std::strerror(errno));
  }
  ::close(fd);
  temporary_ = name.data();
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    std::remove(temporary_.c_str());
    throw OutputError(target_ + ": cannot write: " + std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temporary_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok || out_.fail()) {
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
}

}  // namespace sharksim
