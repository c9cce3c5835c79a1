// How much a fix's flags matter, as the QC table's severity column shows and sorts it: one rule
// for every front end (it lived in the window as the numbers 0-3).
#pragma once

#include <cstddef>

#include "core/track/QcTable.h"

namespace sharksim {

// Ordered: a higher severity sorts first in a descending sort.
enum class QcSeverity {
  None = 0,      // no flag
  Note = 1,      // only flags that inform (a gap, a time reversal)
  Check = 2,     // an excluding flag the user overrode: used against QC's advice
  Excluded = 3,  // excluded by a flag
};

QcSeverity qcSeverity(const QcTable& table, std::size_t fix_index);
// "excluded", "check", "note", or "" for None.
const char* qcSeverityName(QcSeverity severity);

}  // namespace sharksim
