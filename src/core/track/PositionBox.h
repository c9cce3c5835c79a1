// Where a table's fixes are: which have a position to draw, and the box around them.
#pragma once

#include "core/track/QcTable.h"
#include "core/util/Box3.h"

namespace sharksim {

// A fix that is not invalid and has finite local x, y and z.
bool hasPosition(const Fix& fix);

// The box of the fixes with a position; with used_only, of those the path uses. Empty when
// there is none.
Box3 positionBox(const QcTable& table, bool used_only = false);

}  // namespace sharksim
