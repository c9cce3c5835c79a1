#include "core/track/TrackReader.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/track/CsvReader.h"
#include "core/track/MatReader.h"

namespace sharksim {
namespace {

std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReadError(path, 0, "", std::string("cannot open: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw ReadError(path, 0, "", "cannot determine the file size");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.seekg(0, std::ios::beg);
  if (size > 0 && !in.read(text.data(), size)) {
    throw ReadError(path, 0, "", std::string("cannot read: ") + std::strerror(errno));
  }
  return text;
}

bool startsWith(const std::string& s, const char* prefix) {
  return s.compare(0, std::strlen(prefix), prefix) == 0;
}

}  // namespace

TrackFile readTrackFile(const std::string& path, const ReadOptions& options) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw ReadError(path, 0, "", "no such file");
  }
  if (std::filesystem::is_directory(status)) {
    throw ReadError(path, 0, "", "is a directory; expected a track file (.csv, .txt, .tsv or .mat)");
  }
  std::string text = readWholeFile(path);
  if (text.empty()) throw ReadError(path, 0, "", "file is empty; expected a header line and fixes");
  // MATLAB files (v5 and v7.3 alike) begin with a 128-byte text header "MATLAB 5.0 MAT-file ...".
  if (startsWith(text, "MATLAB")) {
    text.clear();
    text.shrink_to_fit();
    return readMatFile(path, options);
  }
  const std::size_t probe = std::min<std::size_t>(text.size(), 64 * 1024);
  const void* nul = std::memchr(text.data(), '\0', probe);
  if (nul) {
    const auto offset = static_cast<const char*>(nul) - text.data();
    throw ReadError(path, 0, "",
                    "looks like a binary file (NUL byte at offset " + std::to_string(offset) +
                        "); expected CSV text or a MATLAB .mat file");
  }
  return readCsvText(path, std::move(text), options);
}

}  // namespace sharksim
