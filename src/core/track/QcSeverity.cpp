#include "core/track/QcSeverity.h"

#include <cstdint>

#include "core/track/QcFlags.h"

namespace sharksim {

QcSeverity qcSeverity(const QcTable& table, std::size_t fix_index) {
  const std::uint32_t flags = table.fixes[fix_index].flags;
  if (flags == 0) return QcSeverity::None;
  if (flags & kExcludingFlags) {
    return table.used[fix_index] ? QcSeverity::Check : QcSeverity::Excluded;
  }
  return QcSeverity::Note;
}

const char* qcSeverityName(QcSeverity severity) {
  switch (severity) {
    case QcSeverity::Excluded:
      return "excluded";
    case QcSeverity::Check:
      return "check";
    case QcSeverity::Note:
      return "note";
    case QcSeverity::None:
      break;
  }
  return "";
}

}  // namespace sharksim
