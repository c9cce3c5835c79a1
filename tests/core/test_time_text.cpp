// Times as text: spans from tenths of a second to decades, UTC dates, playback rates, and the
// ticks of relative and date time axes, on the spans of the bundled tracks (a 35 min AUV track,
// 290-day seals, a 3-year albatross).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "core/track/TimeParse.h"
#include "core/util/TimeText.h"
#include "core/util/TimeTicks.h"

namespace sharksim {
namespace {

constexpr double kDay_s = 86400.0;
constexpr double kYear_s = 365.25 * kDay_s;

double utc(const char* text) {
  return *parseUtcDateTime(text);
}

std::vector<std::string> labels(const std::vector<TimeTick>& ticks) {
  std::vector<std::string> out;
  for (const TimeTick& t : ticks) out.push_back(t.label);
  return out;
}

TEST(TimeText, ShortSpans) {
  EXPECT_EQ(formatSpan(0.0), "0.0 s");
  EXPECT_EQ(formatSpan(0.43), "0.4 s");
  EXPECT_EQ(formatSpan(6.25), "6.2 s");  // printf rounds the binary value 6.25 to even
  EXPECT_EQ(formatSpan(9.94), "9.9 s");
  EXPECT_EQ(formatSpan(9.97), "10 s");  // not "10.0 s"
  EXPECT_EQ(formatSpan(45.2), "45 s");
  EXPECT_EQ(formatSpan(59.7), "1 min 00 s");  // not "60 s"
  EXPECT_EQ(formatSpan(125.0), "2 min 05 s");
  EXPECT_EQ(formatSpan(599.6), "10 min");
  EXPECT_EQ(formatSpan(2096.7), "35 min");  // the sample
  EXPECT_EQ(formatSpan(3599.0), "1 h 00 min");
  EXPECT_EQ(formatSpan(7500.0), "2 h 05 min");
  EXPECT_EQ(formatSpan(47.99 * 3600.0), "47 h 59 min");
  EXPECT_EQ(formatSpan(-125.0), "-2 min 05 s");
}

TEST(TimeText, LongSpans) {
  EXPECT_EQ(formatSpan(48.0 * 3600.0), "2.0 days");
  EXPECT_EQ(formatSpan(3.5 * kDay_s), "3.5 days");
  EXPECT_EQ(formatSpan(9.97 * kDay_s), "10 days");
  EXPECT_EQ(formatSpan(290.4 * kDay_s), "290 days");  // a bearded seal's track
  EXPECT_EQ(formatSpan(729.0 * kDay_s), "729 days");
  EXPECT_EQ(formatSpan(730.0 * kDay_s), "2.0 years");
  EXPECT_EQ(formatSpan(1240.0 * kDay_s), "3.4 years");  // was "1.24e+03 days"
  EXPECT_EQ(formatSpan(3.0 * kYear_s), "3.0 years");    // an albatross
  EXPECT_EQ(formatSpan(12.4 * kYear_s), "12 years");
  EXPECT_EQ(formatSpan(std::numeric_limits<double>::quiet_NaN()), "");
  EXPECT_EQ(formatSpan(std::numeric_limits<double>::infinity()), "");
}

TEST(TimeText, SpanUnits) {
  EXPECT_STREQ(chooseSpanUnit(6.25).name, "s");
  EXPECT_STREQ(chooseSpanUnit(2096.7).name, "min");
  EXPECT_STREQ(chooseSpanUnit(30000.0).name, "h");
  EXPECT_STREQ(chooseSpanUnit(290.0 * kDay_s).name, "days");
  EXPECT_DOUBLE_EQ(chooseSpanUnit(290.0 * kDay_s).seconds, kDay_s);
  EXPECT_STREQ(chooseSpanUnit(3.2 * kYear_s).name, "years");
  EXPECT_DOUBLE_EQ(chooseSpanUnit(3.2 * kYear_s).seconds, kYear_s);
}

TEST(TimeText, Dates) {
  const double t = utc("2011-10-05T14:22:05.8Z");
  EXPECT_EQ(formatUtcDate(t, DateDetail::Day), "2011-10-05");
  EXPECT_EQ(formatUtcDate(t, DateDetail::Minute), "2011-10-05 14:22");
  EXPECT_EQ(formatUtcDate(t, DateDetail::Second), "2011-10-05 14:22:05");  // rounded down
  EXPECT_EQ(formatUtcDate(utc("1969-12-31T23:59:59Z"), DateDetail::Second), "1969-12-31 23:59:59");
  EXPECT_EQ(formatUtcDate(utc("2012-02-29T00:00:00Z"), DateDetail::Day), "2012-02-29");
  EXPECT_EQ(formatUtcDate(std::nan(""), DateDetail::Day), "");
  EXPECT_EQ(dateDetailForSpan(2096.7), DateDetail::Second);
  EXPECT_EQ(dateDetailForSpan(290.0 * kDay_s), DateDetail::Minute);
}

// The HUD and the playback bar read the clock through this one rule.
TEST(TimeText, ClockReadingInTheDataTimeBase) {
  EXPECT_EQ(formatClockTime(TimeKind::UtcDateTime, 1371205925.0, DateDetail::Second),
            "2013-06-14 10:32:05 UTC");
  EXPECT_EQ(formatClockTime(TimeKind::UtcDateTime, 1371205925.97, DateDetail::Second),
            "2013-06-14 10:32:05 UTC");
  EXPECT_EQ(formatClockTime(TimeKind::UtcDateTime, 0.0, DateDetail::Second),
            "1970-01-01 00:00:00 UTC");
  EXPECT_EQ(formatClockTime(TimeKind::Seconds, 123.44, DateDetail::Second), "t = 123.4 s");
  EXPECT_EQ(formatClockTime(TimeKind::Seconds, std::nan(""), DateDetail::Second), "");
}

TEST(TimeText, ClockReadingKeepsTheDetailAsked) {
  EXPECT_EQ(formatClockTime(TimeKind::UtcDateTime, 1371205925.0, DateDetail::Minute),
            "2013-06-14 10:32 UTC");
  EXPECT_EQ(formatClockTime(TimeKind::UtcDateTime, 1371205925.0, DateDetail::Day),
            "2013-06-14 UTC");
  EXPECT_EQ(formatClockTime(TimeKind::Seconds, 3600.04, DateDetail::Minute), "t = 3600.0 s");
}

TEST(TimeText, Rates) {
  EXPECT_EQ(formatRate(0.25), "x0.25");
  EXPECT_EQ(formatRate(1.0), "x1");
  EXPECT_EQ(formatRate(500.0), "x500");
  EXPECT_EQ(formatRate(34.945), "x34.9");  // the sample's fit
  EXPECT_EQ(formatRate(1000.0), "x1,000");
  EXPECT_EQ(formatRate(20000.0), "x20,000");
  EXPECT_EQ(formatRate(417600.0), "x418,000");
  EXPECT_EQ(formatRate(5e6), "x5,000,000");
}

TEST(TimeTicks, RelativeTicksInTheTracksUnit) {
  // The sample, 35 min in minutes, about 12 ticks: every 5 min, labelled in minutes.
  const auto ticks = relativeTimeTicks(0.0, 2096.7, 12.0, chooseSpanUnit(2096.7));
  ASSERT_EQ(ticks.size(), 7u);
  EXPECT_EQ(labels(ticks), (std::vector<std::string>{"0", "5", "10", "15", "20", "25", "30"}));
  EXPECT_DOUBLE_EQ(ticks[3].t_s, 900.0);
  // Zoomed in to 90 s of it: steps of 0.1 min with one decimal.
  const auto zoomed = relativeTimeTicks(600.0, 690.0, 10.0, chooseSpanUnit(2096.7));
  ASSERT_FALSE(zoomed.empty());
  EXPECT_EQ(zoomed.front().label, "10.0");
  EXPECT_EQ(zoomed[1].label, "10.2");
  EXPECT_NEAR(zoomed[1].t_s, 612.0, 1e-9);
  EXPECT_LE(zoomed.size(), 10u);
  // A 3-year track in years.
  const auto years = relativeTimeTicks(0.0, 3.0 * kYear_s, 8.0, chooseSpanUnit(3.0 * kYear_s));
  EXPECT_EQ(labels(years),
            (std::vector<std::string>{"0.0", "0.5", "1.0", "1.5", "2.0", "2.5", "3.0"}));
  EXPECT_TRUE(relativeTimeTicks(5.0, 5.0, 10.0, SpanUnit{}).empty());
}

TEST(TimeTicks, ASealsYearInMonths) {
  const double e0 = utc("2011-09-21T03:10:00Z"), e1 = utc("2012-07-07T20:00:00Z");  // 290 days
  const auto ticks = dateTicks(e0, e1, 12.0);
  EXPECT_EQ(labels(ticks), (std::vector<std::string>{"Oct 2011", "Nov", "Dec", "Jan 2012", "Feb",
                                                     "Mar", "Apr", "May", "Jun", "Jul"}));
  EXPECT_DOUBLE_EQ(ticks.front().t_s, utc("2011-10-01T00:00:00Z"));
  EXPECT_DOUBLE_EQ(ticks[3].t_s, utc("2012-01-01T00:00:00Z"));
  // Fewer ticks fit: every third month, from January.
  EXPECT_EQ(labels(dateTicks(e0, e1, 4.0)),
            (std::vector<std::string>{"Oct 2011", "Jan 2012", "Apr", "Jul"}));
}

TEST(TimeTicks, YearsDaysAndHours) {
  // An albatross's three years: every 6 months, then every year when only 4 fit.
  EXPECT_EQ(labels(dateTicks(utc("2003-03-10T00:00:00Z"), utc("2006-03-01T00:00:00Z"), 4.0)),
            (std::vector<std::string>{"2004", "2005", "2006"}));
  // Two weeks: every 2 days from the first of the month (not the 31st, a day before the next
  // first), the year on the first label and on the first of a new year.
  const auto days = dateTicks(utc("2011-12-26T05:00:00Z"), utc("2012-01-09T00:00:00Z"), 8.0);
  EXPECT_EQ(labels(days), (std::vector<std::string>{"27 Dec 2011", "29 Dec", "1 Jan 2012", "3 Jan",
                                                    "5 Jan", "7 Jan", "9 Jan"}));
  // Within a day: hours, the date on the first label only.
  const auto hours = dateTicks(utc("2011-10-05T01:30:00Z"), utc("2011-10-05T13:00:00Z"), 4.0);
  EXPECT_EQ(labels(hours), (std::vector<std::string>{"5 Oct 03:00", "06:00", "09:00", "12:00"}));
  // Across midnight, the new day is named; repeats of "06:00" are possible, distinct days.
  const auto two = dateTicks(utc("2011-10-05T20:00:00Z"), utc("2011-10-06T09:00:00Z"), 5.0);
  EXPECT_EQ(labels(two),
            (std::vector<std::string>{"5 Oct 21:00", "6 Oct 00:00", "03:00", "06:00", "09:00"}));
  // Seconds.
  const auto secs = dateTicks(utc("2011-10-05T14:22:03Z"), utc("2011-10-05T14:22:14Z"), 3.0);
  EXPECT_EQ(labels(secs), (std::vector<std::string>{"5 Oct 14:22:05", "14:22:10"}));
}

TEST(TimeTicks, EveryStepKeepsWithinTheAskedCountAndInsideTheRange) {
  const double e0 = utc("2010-05-17T08:13:27Z");
  for (double span : {20.0, 700.0, 5e3, 9e4, 6e5, 4e6, 2.5e7, 1e8, 1e9}) {
    for (double count : {3.0, 7.0, 15.0}) {
      const auto ticks = dateTicks(e0, e0 + span, count);
      EXPECT_FALSE(ticks.empty()) << span << " " << count;
      EXPECT_LE(static_cast<double>(ticks.size()), count + 1.0) << span << " " << count;
      for (std::size_t k = 0; k < ticks.size(); ++k) {
        EXPECT_GE(ticks[k].t_s, e0);
        EXPECT_LE(ticks[k].t_s, e0 + span);
        if (k > 0) {
          EXPECT_GT(ticks[k].t_s, ticks[k - 1].t_s);
        }
      }
    }
  }
}

}  // namespace
}  // namespace sharksim

namespace sharksim {
namespace {

// Issue 14: a .mat datenum of 1e300 printed as year -292275055 (llround out of range).
TEST(TimeText, TimesBeyondAnyDateFormatEmpty) {
  EXPECT_EQ(formatUtcDateTime(1e300), "");
  EXPECT_EQ(formatUtcDateTime(-1e300, 6), "");
  EXPECT_EQ(formatUtcDateTime(std::nan("")), "");
  EXPECT_EQ(formatUtcDateTime(253402300799.0), "9999-12-31T23:59:59Z");
}

}  // namespace
}  // namespace sharksim
