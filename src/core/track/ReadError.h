// The one exception readers throw: names the file, the line and, where it applies, the column.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace sharksim {

class ReadError : public std::runtime_error {
 public:
  // line 0: no line applies (missing file, ...). column "": no column applies.
  ReadError(std::string path, std::int64_t line, std::string column, std::string what_expected);

  const std::string& path() const { return path_; }
  std::int64_t line() const { return line_; }
  const std::string& column() const { return column_; }
  const std::string& detail() const { return detail_; }

 private:
  std::string path_;
  std::int64_t line_;
  std::string column_;
  std::string detail_;
};

}  // namespace sharksim
