#include "core/track/ReadError.h"

namespace sharksim {
namespace {

std::string formatMessage(const std::string& path, std::int64_t line, const std::string& column,
                          const std::string& detail) {
  // Compiler-style "file:line: column 'c': detail" so editors and users can jump to the spot.
  std::string message = path;
  if (line > 0) message += ":" + std::to_string(line);
  message += ": ";
  if (!column.empty()) message += "column '" + column + "': ";
  message += detail;
  return message;
}

}  // namespace

ReadError::ReadError(std::string path, std::int64_t line, std::string column,
                     std::string what_expected)
    : std::runtime_error(formatMessage(path, line, column, what_expected)),
      path_(std::move(path)),
      line_(line),
      column_(std::move(column)),
      detail_(std::move(what_expected)) {}

}  // namespace sharksim
