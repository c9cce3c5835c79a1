// The QC table's severity: the one rule the window's column shows and sorts by.
#include <gtest/gtest.h>

#include "core/track/QcFlags.h"
#include "core/track/QcSeverity.h"

namespace sharksim {
namespace {

TEST(QcSeverity, FromTheFlagsAndWhetherTheFixIsUsed) {
  QcTable table;
  table.fixes.resize(5);
  table.used = {1, 1, 0, 1, 0};
  table.fixes[1].flags = kGapBefore;  // informs only
  table.fixes[2].flags = kSpeed;      // excludes
  table.fixes[3].flags = kSpeed;      // excludes, but the user put it back
  table.fixes[4].flags = kSpeed | kGapBefore;
  EXPECT_EQ(qcSeverity(table, 0), QcSeverity::None);
  EXPECT_EQ(qcSeverity(table, 1), QcSeverity::Note);
  EXPECT_EQ(qcSeverity(table, 2), QcSeverity::Excluded);
  EXPECT_EQ(qcSeverity(table, 3), QcSeverity::Check);
  EXPECT_EQ(qcSeverity(table, 4), QcSeverity::Excluded);
  EXPECT_STREQ(qcSeverityName(QcSeverity::Excluded), "excluded");
  EXPECT_STREQ(qcSeverityName(QcSeverity::Check), "check");
  EXPECT_STREQ(qcSeverityName(QcSeverity::Note), "note");
  EXPECT_STREQ(qcSeverityName(QcSeverity::None), "");
  // Sorting by severity puts excluded fixes first, then overridden ones, then notes.
  EXPECT_GT(QcSeverity::Excluded, QcSeverity::Check);
  EXPECT_GT(QcSeverity::Check, QcSeverity::Note);
  EXPECT_GT(QcSeverity::Note, QcSeverity::None);
}

}  // namespace
}  // namespace sharksim
