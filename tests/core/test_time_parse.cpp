#include <gtest/gtest.h>

#include <cmath>

#include "core/track/TimeParse.h"

namespace sharksim {
namespace {

// Reference values computed independently with Python:
// datetime(2011,6,16,22,55,10,tzinfo=timezone.utc).timestamp() == 1308264910.
TEST(TimeParse, IsoWithZ) {
  EXPECT_DOUBLE_EQ(*parseUtcDateTime("2011-06-16T22:55:10Z"), 1308264910.0);
  EXPECT_DOUBLE_EQ(*parseUtcDateTime("1970-01-01T00:00:00Z"), 0.0);
}

TEST(TimeParse, NoZoneIsUtc) {
  EXPECT_DOUBLE_EQ(*parseUtcDateTime("2011-06-16T22:55:10"), 1308264910.0);
  EXPECT_DOUBLE_EQ(*parseUtcDateTime("2011-06-16 22:55:10"), 1308264910.0);
}

TEST(TimeParse, MovebankMilliseconds) {
  EXPECT_NEAR(*parseUtcDateTime("2011-06-16 22:55:10.250"), 1308264910.25, 1e-6);
  EXPECT_NEAR(*parseUtcDateTime("2011-06-16T22:55:10.123456Z"), 1308264910.123456, 1e-6);
}

TEST(TimeParse, NumericOffsets) {
  // 22:55:10+02:00 is 20:55:10Z.
  EXPECT_DOUBLE_EQ(*parseUtcDateTime("2011-06-16T22:55:10+02:00"), 1308264910.0 - 7200.0);
  EXPECT_DOUBLE_EQ(*parseUtcDateTime("2011-06-16T22:55:10+0200"), 1308264910.0 - 7200.0);
  EXPECT_DOUBLE_EQ(*parseUtcDateTime("2011-06-16T22:55:10-05"), 1308264910.0 + 5 * 3600.0);
  EXPECT_DOUBLE_EQ(*parseUtcDateTime("2011-06-16T22:55:10-09:30"), 1308264910.0 + 9.5 * 3600.0);
}

TEST(TimeParse, MinutesOnlyAndDateOnly) {
  EXPECT_DOUBLE_EQ(*parseUtcDateTime("2011-06-16T22:55Z"), 1308264900.0);
  EXPECT_DOUBLE_EQ(*parseUtcDateTime("2011-06-16"), 1308182400.0);
}

TEST(TimeParse, LeapYearAndBefore1970) {
  EXPECT_DOUBLE_EQ(*parseUtcDateTime("2012-02-29T00:00:00Z"), 1330473600.0);
  EXPECT_DOUBLE_EQ(*parseUtcDateTime("1969-12-31T23:59:59Z"), -1.0);
  EXPECT_FALSE(parseUtcDateTime("2011-02-29T00:00:00Z"));
}

TEST(TimeParse, Rejects) {
  for (const char* bad : {"", "abc", "2011-13-01", "2011-06-16T25:00:00Z", "2011-06-16T22:61:00Z",
                          "2011-06-16X22:55:10", "2011-06-16T22:55:10Q", "2011-6-16",
                          "2011-06-16T22:55:10.", "16/06/2011 22:55"}) {
    EXPECT_FALSE(parseUtcDateTime(bad)) << bad;
  }
}

TEST(TimeParse, FormatRoundTrip) {
  EXPECT_EQ(formatUtcDateTime(1308264910.0), "2011-06-16T22:55:10Z");
  EXPECT_EQ(formatUtcDateTime(1308264910.25), "2011-06-16T22:55:10.250Z");
  EXPECT_EQ(formatUtcDateTime(-1.0), "1969-12-31T23:59:59Z");
  EXPECT_EQ(formatUtcDateTime(59.9996), "1970-01-01T00:01:00Z");
  for (double t : {0.0, 951782400.0, 1330473600.5, 4102444800.0}) {
    EXPECT_DOUBLE_EQ(*parseUtcDateTime(formatUtcDateTime(t)), t);
  }
}

TEST(TimeParse, MillisecondsOnRequestForAColumnOfOneFormat) {
  EXPECT_EQ(formatUtcDateTime(1308264910.0, true), "2011-06-16T22:55:10.000Z");
  EXPECT_EQ(formatUtcDateTime(1308264910.25, true), "2011-06-16T22:55:10.250Z");
  EXPECT_FALSE(hasMilliseconds(1308264910.0));
  EXPECT_FALSE(hasMilliseconds(1308264910.0004));  // rounds to the whole second
  EXPECT_TRUE(hasMilliseconds(1308264910.25));
  EXPECT_TRUE(hasMilliseconds(-0.5));
  EXPECT_FALSE(hasMilliseconds(std::nan("")));
}

}  // namespace
}  // namespace sharksim

namespace sharksim {
namespace {

TEST(TimeParse, SaysWhetherTheTextNamedItsZone) {
  bool zone = false;
  ASSERT_TRUE(parseUtcDateTime("2011-06-16T22:55:10Z", &zone));
  EXPECT_TRUE(zone);
  ASSERT_TRUE(parseUtcDateTime("2011-06-16T22:55:10+02:00", &zone));
  EXPECT_TRUE(zone);
  ASSERT_TRUE(parseUtcDateTime("2011-06-16 22:55:10.250", &zone));
  EXPECT_FALSE(zone);
  ASSERT_TRUE(parseUtcDateTime("2011-06-16", &zone));
  EXPECT_FALSE(zone);
}

}  // namespace
}  // namespace sharksim
