#include "core/track/TrackReader.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <new>
#include <optional>

#include "core/track/CsvReader.h"
#include "core/track/MappedFile.h"
#include "core/track/MatReader.h"

namespace sharksim {
using detail::MappedFile;

namespace {

TrackFile readAnyTrackFile(const std::string& path, const ReadOptions& options) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw ReadError(path, 0, "", "no such file");
  }
  if (std::filesystem::is_directory(status)) {
    throw ReadError(path, 0, "",
                    "is a directory; expected a track file (.csv, .txt, .tsv or .mat)");
  }
  // Opening a FIFO without a writer blocks for ever, and devices never end: only files are read.
  if (!std::filesystem::is_regular_file(status)) {
    throw ReadError(path, 0, "",
                    "is not a regular file (a FIFO, device or socket); expected a track file "
                    "(.csv, .txt, .tsv or .mat)");
  }
  std::optional<MappedFile> mapped;
  mapped.emplace(path);
  if (mapped->size() == 0) {
    throw ReadError(path, 0, "",
                    "file is empty (0 bytes; files whose size the system does not give, as in "
                    "/proc, are not read); expected a header line and fixes");
  }
  // MATLAB files (v5 and v7.3 alike) begin with a 128-byte text header "MATLAB 5.0 MAT-file ..."
  // ending in the endian mark "IM" or "MI": a CSV whose first header cell says MATLAB is a CSV.
  const char* d = mapped->data();
  const bool mat_header = mapped->size() >= 128 && std::memcmp(d, "MATLAB", 6) == 0 &&
                          ((d[126] == 'I' && d[127] == 'M') || (d[126] == 'M' && d[127] == 'I'));
  if (mat_header) {
    mapped.reset();
    return readMatFile(path, options);
  }
  const std::size_t probe = std::min<std::size_t>(mapped->size(), 64 * 1024);
  const void* nul = std::memchr(mapped->data(), '\0', probe);
  if (nul) {
    const auto offset = static_cast<const char*>(nul) - mapped->data();
    throw ReadError(path, 0, "",
                    "looks like a binary file (NUL byte at offset " + std::to_string(offset) +
                        "); expected CSV text or a MATLAB .mat file");
  }
  // Quoted fields are unescaped in place, on this process's copies of the pages they are on; a
  // scan for quotes and a copy of the whole file used to come first (a pass of 17 ms over a
  // 31 MB file, the first to touch it).
  return readCsvBuffer(path, mapped->writableData(), mapped->size(), options);
}

}  // namespace

TrackFile readTrackFile(const std::string& path, const ReadOptions& options) {
  // The size checks keep hostile files from asking for memory (docs/reliability.md); a file
  // that is simply larger than the machine still deserves its name in the message.
  try {
    return readAnyTrackFile(path, options);
  } catch (const std::bad_alloc&) {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(path, ec);
    throw ReadError(path, 0, "",
                    "not enough memory to read this file" +
                        (ec ? std::string() : " (" + std::to_string(bytes) + " bytes)") +
                        "; expected a track that fits in this machine's memory");
  }
}

}  // namespace sharksim
