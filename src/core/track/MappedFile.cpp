#include "core/track/MappedFile.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "core/track/ReadError.h"

namespace sharksim::detail {

MappedFile::MappedFile(const std::string& path, bool populate) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw ReadError(path, 0, "", std::string("cannot open: ") + std::strerror(errno));
  // A throwing constructor runs no destructor: the descriptor is closed here.
  auto fail = [&](const char* what) {
    const int error = errno;
    ::close(fd_);
    throw ReadError(path, 0, "", std::string(what) + std::strerror(error));
  };
  struct stat st {};
  if (::fstat(fd_, &st) != 0) fail("cannot read: ");
  size_ = static_cast<std::size_t>(st.st_size);
  if (size_ == 0) return;
  // Private and read-only: populating it maps the page cache's pages without copying them.
  void* map =
      ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | (populate ? MAP_POPULATE : 0), fd_, 0);
  if (map == MAP_FAILED) fail("cannot read: ");
  data_ = static_cast<char*>(map);
  ::madvise(map, size_, populate ? MADV_SEQUENTIAL : MADV_RANDOM);
}

char* MappedFile::writableData() {
  if (!writable_ && data_) {
    if (::mprotect(data_, size_, PROT_READ | PROT_WRITE) != 0) {
      throw std::system_error(errno, std::generic_category(), "mprotect of a file's private map");
    }
    writable_ = true;
  }
  return data_;
}

MappedFile::~MappedFile() {
  if (data_) ::munmap(data_, size_);
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace sharksim::detail
