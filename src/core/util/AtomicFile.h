// Output files that appear whole or not at all: written to a temporary file beside the target,
// then renamed over it, so a failure never leaves a half-written file behind.
#pragma once

#include <fstream>
#include <string>

namespace sharksim {

class AtomicFile {
 public:
  // Throws std::runtime_error when the directory cannot take a file. `protected_input` (if not
  // empty) is a path that must never be overwritten: the input the output was computed from.
  explicit AtomicFile(std::string target, const std::string& protected_input = "");
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  const std::string& temporaryPath() const { return temporary_; }
  // Flushes, closes and renames; throws std::runtime_error on any failure.
  void commit();

 private:
  std::string target_;
  std::string temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace sharksim
