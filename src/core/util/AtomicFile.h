// Output files that appear whole or not at all: written to a temporary file beside the target,
// fsync-ed, then renamed over it, so a failure never leaves a half-written file behind. A
// temporary left by a killed writer is removed by the next AtomicFile in that directory.
#pragma once

#include <fstream>
#include <stdexcept>
#include <string>

namespace sharksim {

// The output cannot be written (no such directory, no permission, disk full, or it is the input).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Registers a file no AtomicFile of this process may replace: the inputs an output is computed
// from (the track, map layers). Every writer checks every registered input, so a new command
// cannot forget to (render and video once overwrote their input).
void protectInputFile(const std::string& path);

class AtomicFile {
 public:
  // Throws OutputError when the directory cannot take a file, when the target is an input
  // (`protected_input`, if not empty, or any protectInputFile path; under any alias: relative,
  // .., symbolic or hard link), or when it exists and is not a regular file (a directory, a
  // device such as /dev/null, a FIFO: renaming over it would replace it).
  explicit AtomicFile(std::string target, const std::string& protected_input = "");
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  const std::string& temporaryPath() const { return temporary_; }
  // Flushes, closes and renames; throws OutputError on any failure.
  void commit();

 private:
  std::string target_;
  std::string temporary_;
  std::ofstream out_;
  int lock_fd_ = -1;  // the temporary, open and flock-ed while this object lives
  bool committed_ = false;
};

}  // namespace sharksim
