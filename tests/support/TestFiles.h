// Files for tests, shared by every suite (the sharksim_test_support library): temporary
// directories that remove themselves, the bundled data, and whole-file reads and writes.
#pragma once

#include <string>

namespace sharksim::testing {

// A fresh directory under the system temp dir, removed with everything in it when this goes.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  // Writes `content` to `name` in this directory and returns its path.
  std::string file(const std::string& name, const std::string& content) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A bundled file of data/ (the sample and the real tracks).
std::string dataFile(const std::string& name);
// A fixture of tests/data/.
std::string testDataFile(const std::string& name);

std::string readFile(const std::string& path);
void writeFile(const std::string& path, const std::string& text);

}  // namespace sharksim::testing
