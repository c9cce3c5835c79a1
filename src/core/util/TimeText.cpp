#include "core/util/TimeText.h"

#include <cmath>
#include <cstdio>

#include "core/track/TimeParse.h"

namespace sharksim {
namespace {

constexpr double kMinute_s = 60.0, kHour_s = 3600.0, kDay_s = 86400.0;
constexpr double kYear_s = 365.25 * kDay_s;

std::string printed(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// Two whole units, the second of two digits: "2 min 05 s", "26 h 40 min".
std::string twoUnits(long long total, long long per, const char* big, const char* small) {
  char text[64];
  std::snprintf(text, sizeof text, "%lld %s %02lld %s", total / per, big, total % per, small);
  return text;
}

}  // namespace

std::string formatSpan(double seconds) {
  if (!std::isfinite(seconds)) return "";
  if (seconds < 0.0) return "-" + formatSpan(-seconds);
  // Each branch tests the value rounded as it would print, so 59.7 s reads "1 min 00 s", not
  // "60 s", and 9.97 s reads "10 s", not "10.0 s".
  if (std::round(seconds * 10.0) < 100.0) return printed("%.1f s", seconds);
  const long long whole_s = std::llround(seconds);
  if (whole_s < 60) return printed("%.0f s", seconds);
  if (whole_s < 600) return twoUnits(whole_s, 60, "min", "s");
  const long long whole_min = std::llround(seconds / kMinute_s);
  if (whole_min < 60) return printed("%.0f min", seconds / kMinute_s);
  if (whole_min < 48 * 60) return twoUnits(whole_min, 60, "h", "min");
  const double days = seconds / kDay_s;
  if (std::round(days * 10.0) < 100.0) return printed("%.1f days", days);
  if (std::llround(days) < 730) return printed("%.0f days", days);
  const double years = seconds / kYear_s;
  if (std::round(years * 10.0) < 100.0) return printed("%.1f years", years);
  return printed("%.0f years", years);
}

SpanUnit chooseSpanUnit(double span_s) {
  if (!(span_s >= 600.0)) return {"s", 1.0};  // NaN too
  if (span_s < 3.0 * kHour_s) return {"min", kMinute_s};
  if (span_s < 3.0 * kDay_s) return {"h", kHour_s};
  if (span_s < 3.0 * kYear_s) return {"days", kDay_s};
  return {"years", kYear_s};
}

std::string formatUtcDate(double epoch_s, DateDetail detail) {
  if (!std::isfinite(epoch_s)) return "";
  const auto whole_s = static_cast<long long>(std::floor(epoch_s));
  long long days = whole_s / 86400, rem = whole_s % 86400;
  if (rem < 0) {
    rem += 86400;
    days -= 1;
  }
  const CivilDate date = civilFromDays(days);
  const int hh = static_cast<int>(rem / 3600), mm = static_cast<int>(rem % 3600 / 60),
            ss = static_cast<int>(rem % 60);
  char text[64];
  switch (detail) {
    case DateDetail::Day:
      std::snprintf(text, sizeof text, "%04lld-%02u-%02u", date.year, date.month, date.day);
      break;
    case DateDetail::Minute:
      std::snprintf(text, sizeof text, "%04lld-%02u-%02u %02d:%02d", date.year, date.month,
                    date.day, hh, mm);
      break;
    case DateDetail::Second:
      std::snprintf(text, sizeof text, "%04lld-%02u-%02u %02d:%02d:%02d", date.year, date.month,
                    date.day, hh, mm, ss);
      break;
  }
  return text;
}

std::string formatClockTime(TimeKind kind, double time_s, DateDetail detail) {
  if (!std::isfinite(time_s)) return "";
  if (kind == TimeKind::UtcDateTime) return formatUtcDate(time_s, detail) + " UTC";
  char text[64];
  std::snprintf(text, sizeof text, "t = %.1f s", time_s);
  return text;
}

DateDetail dateDetailForSpan(double span_s) {
  return span_s < kDay_s ? DateDetail::Second : DateDetail::Minute;
}

std::string formatRate(double rate) {
  if (!std::isfinite(rate)) return "";
  if (rate < 1000.0) return printed("x%.3g", rate);
  // Three significant digits, then thousands separators.
  const double magnitude = std::pow(10.0, std::floor(std::log10(rate)) - 2.0);
  const long long rounded = std::llround(std::round(rate / magnitude) * magnitude);
  std::string digits = std::to_string(rounded);
  for (int at = static_cast<int>(digits.size()) - 3; at > 0; at -= 3) digits.insert(at, ",");
  return "x" + digits;
}

}  // namespace sharksim
