// A private map of a file: the page cache is used where it lies, with no copy, and nothing
// written to the map ever reaches the file. Internal to the readers (TrackReader, MatV5Check).
#pragma once

#include <cstddef>
#include <string>

namespace sharksim::detail {

class MappedFile {
 public:
  // Throws ReadError naming the file. `populate` faults every page in at once (for a parse
  // that reads them all); without it only the pages read are loaded.
  explicit MappedFile(const std::string& path, bool populate = true);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  const char* data() const { return data_; }
  // The map made writable, for the CSV tokenizer's in-place unescaping of quoted fields: a page
  // written is copied for this process only (MAP_PRIVATE); the others stay the page cache's.
  char* writableData();
  std::size_t size() const { return size_; }

 private:
  int fd_ = -1;
  char* data_ = nullptr;
  std::size_t size_ = 0;
  bool writable_ = false;
};

}  // namespace sharksim::detail
