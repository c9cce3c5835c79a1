#include "TestFiles.h"

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sharksim::testing {

TempDir::TempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "sharksim-test-XXXXXX").string();
  if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::string TempDir::file(const std::string& name, const std::string& content) const {
  const std::string p = path_ + "/" + name;
  writeFile(p, content);
  return p;
}

std::string dataFile(const std::string& name) {
  return std::string(SHARKSIM_DATA_DIR) + "/" + name;
}

std::string testDataFile(const std::string& name) {
  return std::string(SHARKSIM_TEST_DATA_DIR) + "/" + name;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace sharksim::testing
