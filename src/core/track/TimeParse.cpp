#include "core/track/TimeParse.h"

#include <algorithm>

#include <cmath>
#include <cstdio>

namespace sharksim {
namespace {

// Reads exactly `count` digits at `pos`; advances pos.
bool readDigits(std::string_view s, std::size_t& pos, int count, int& value) {
  if (pos + count > s.size()) return false;
  value = 0;
  for (int i = 0; i < count; ++i) {
    const char c = s[pos + i];
    if (c < '0' || c > '9') return false;
    value = value * 10 + (c - '0');
  }
  pos += count;
  return true;
}

bool expect(std::string_view s, std::size_t& pos, char c) {
  if (pos < s.size() && s[pos] == c) {
    ++pos;
    return true;
  }
  return false;
}

bool isLeap(int year) {
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

int daysInMonth(int year, int month) {
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && isLeap(year) ? 29 : kDays[month - 1];
}

}  // namespace

long long daysFromCivil(long long year, unsigned month, unsigned day) {
  year -= month <= 2;
  const long long era = (year >= 0 ? year : year - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(year - era * 400);
  const unsigned doy = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<long long>(doe) - 719468;
}

std::optional<double> parseUtcDateTime(std::string_view s, bool* had_zone) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  std::size_t pos = 0;
  int year, month, day;
  if (!readDigits(s, pos, 4, year) || !expect(s, pos, '-') || !readDigits(s, pos, 2, month) ||
      !expect(s, pos, '-') || !readDigits(s, pos, 2, day)) {
    return std::nullopt;
  }
  if (month < 1 || month > 12 || day < 1 || day > daysInMonth(year, month)) return std::nullopt;
  int hour = 0, minute = 0, second = 0;
  double fraction = 0.0;
  if (pos < s.size()) {
    if (s[pos] != 'T' && s[pos] != 't' && s[pos] != ' ') return std::nullopt;
    ++pos;
    if (!readDigits(s, pos, 2, hour) || !expect(s, pos, ':') || !readDigits(s, pos, 2, minute)) {
      return std::nullopt;
    }
    if (expect(s, pos, ':')) {
      if (!readDigits(s, pos, 2, second)) return std::nullopt;
      if (pos < s.size() && (s[pos] == '.' || s[pos] == ',')) {
        ++pos;
        double scale = 0.1;
        const std::size_t first_digit = pos;
        while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9') {
          fraction += (s[pos] - '0') * scale;
          scale *= 0.1;
          ++pos;
        }
        if (pos == first_digit) return std::nullopt;
      }
    }
    // 24:00:00 is midnight at the end of the day in ISO 8601; leap second 60 is accepted.
    if (hour > 24 || minute > 59 || second > 60) return std::nullopt;
    if (hour == 24 && (minute != 0 || second != 0 || fraction != 0.0)) return std::nullopt;
  }
  int offset_s = 0;
  if (had_zone) *had_zone = pos < s.size();
  if (pos < s.size()) {
    const char c = s[pos];
    if (c == 'Z' || c == 'z') {
      ++pos;
    } else if (c == '+' || c == '-') {
      ++pos;
      int oh = 0, om = 0;
      if (!readDigits(s, pos, 2, oh)) return std::nullopt;
      // "+02:00", "+0200" or "+02".
      if ((expect(s, pos, ':') || pos < s.size()) && !readDigits(s, pos, 2, om))
        return std::nullopt;
      if (oh > 18 || om > 59) return std::nullopt;
      offset_s = (oh * 3600 + om * 60) * (c == '-' ? -1 : 1);
    } else {
      return std::nullopt;
    }
  }
  if (pos != s.size()) return std::nullopt;
  const long long days =
      daysFromCivil(year, static_cast<unsigned>(month), static_cast<unsigned>(day));
  const double whole =
      static_cast<double>(days * 86400LL + hour * 3600LL + minute * 60LL + second - offset_s);
  return whole + fraction;
}

CivilDate civilFromDays(long long days) {
  const long long z = days + 719468;
  const long long era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  CivilDate date;
  date.day = doy - (153 * mp + 2) / 5 + 1;
  date.month = mp < 10 ? mp + 3 : mp - 9;
  date.year = static_cast<long long>(yoe) + era * 400 + (date.month <= 2);
  return date;
}

bool hasMilliseconds(double epoch_s) {
  return std::isfinite(epoch_s) && std::llround(epoch_s * 1000.0) % 1000 != 0;
}

namespace {

// ISO 8601 UTC to `decimals` digits of the second (0: none), rounded first so 59.9996 s becomes
// the next minute, not "59.1000".
std::string formatUtc(double epoch_s, int decimals) {
  // Beyond 1e12 s (year 33,658) llround overflows and no date is meant: QC calls such a time
  // invalid, and its cell stays empty.
  if (!(std::fabs(epoch_s) <= 1e12)) return "";
  long long unit = 1;
  for (int k = 0; k < decimals; ++k) unit *= 10;
  const long long total = std::llround(epoch_s * static_cast<double>(unit));
  long long secs = total / unit;
  long long fraction = total % unit;
  if (fraction < 0) {
    fraction += unit;
    secs -= 1;
  }
  long long days = secs / 86400;
  long long rem = secs % 86400;
  if (rem < 0) {
    rem += 86400;
    days -= 1;
  }
  const CivilDate date = civilFromDays(days);
  char buffer[64];
  const int hh = static_cast<int>(rem / 3600), mm = static_cast<int>(rem % 3600 / 60),
            ss = static_cast<int>(rem % 60);
  if (decimals == 0) {
    std::snprintf(buffer, sizeof buffer, "%04lld-%02u-%02uT%02d:%02d:%02dZ", date.year, date.month,
                  date.day, hh, mm, ss);
  } else {
    std::snprintf(buffer, sizeof buffer, "%04lld-%02u-%02uT%02d:%02d:%02d.%0*lldZ", date.year,
                  date.month, date.day, hh, mm, ss, decimals, fraction);
  }
  return buffer;
}

}  // namespace

std::string formatUtcDateTime(double epoch_s, bool always_milliseconds) {
  if (!always_milliseconds && !hasMilliseconds(epoch_s)) return formatUtc(epoch_s, 0);
  return formatUtc(epoch_s, 3);
}

std::string formatUtcDateTime(double epoch_s, int decimals) {
  return formatUtc(epoch_s, std::clamp(decimals, 3, 6));
}

}  // namespace sharksim
