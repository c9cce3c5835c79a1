#include "core/util/TimeTicks.h"

#include "core/util/NiceStep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/track/TimeParse.h"

namespace sharksim {
namespace {

constexpr double kDay_s = 86400.0;
constexpr const char* kMonths[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                   "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};

enum class StepKind { Seconds, Days, Months, Years };
struct DateStep {
  StepKind kind;
  long long n;
  double approx_s;
};

// The calendar steps from finest to coarsest; years continue beyond the list by 1-2-5.
std::vector<DateStep> dateSteps() {
  std::vector<DateStep> steps;
  for (long long s :
       {1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 900, 1800, 3600, 7200, 10800, 21600, 43200})
    steps.push_back({StepKind::Seconds, s, static_cast<double>(s)});
  for (long long d : {1, 2, 5, 10, 15}) steps.push_back({StepKind::Days, d, d * kDay_s});
  for (long long m : {1, 2, 3, 6}) steps.push_back({StepKind::Months, m, m * 30.44 * kDay_s});
  for (long long y = 1; y <= 1000000000LL; y *= 10) {
    for (long long k : {1LL, 2LL, 5LL})
      steps.push_back({StepKind::Years, k * y, k * y * 365.25 * kDay_s});
  }
  return steps;
}

struct Civil {
  CivilDate date;
  long long day_index = 0;  // days since 1970-01-01
  int hh = 0, mm = 0, ss = 0;
};

Civil civilAt(double epoch_s) {
  const auto whole = static_cast<long long>(std::floor(epoch_s));
  Civil c;
  c.day_index = whole / 86400;
  long long rem = whole % 86400;
  if (rem < 0) {
    rem += 86400;
    c.day_index -= 1;
  }
  c.date = civilFromDays(c.day_index);
  c.hh = static_cast<int>(rem / 3600);
  c.mm = static_cast<int>(rem % 3600 / 60);
  c.ss = static_cast<int>(rem % 60);
  return c;
}

double epochOf(long long year, unsigned month, unsigned day) {
  return static_cast<double>(daysFromCivil(year, month, day)) * kDay_s;
}

std::string dayMonth(const CivilDate& d) {
  return std::to_string(d.day) + " " + kMonths[d.month - 1];
}

std::vector<double> stepTimes(const DateStep& step, double e0, double e1) {
  std::vector<double> times;
  switch (step.kind) {
    case StepKind::Seconds: {
      // Every step divides a day, and UTC days are whole multiples of 86400 s since 1970.
      const double n = static_cast<double>(step.n);
      for (double t = std::ceil(e0 / n) * n; t <= e1; t += n) times.push_back(t);
      break;
    }
    case StepKind::Days: {
      const auto first = static_cast<long long>(std::floor(e0 / kDay_s));
      const auto last = static_cast<long long>(std::floor(e1 / kDay_s));
      for (long long day = first; day <= last; ++day) {
        const CivilDate d = civilFromDays(day);
        // From the first of the month: 1, 6, 11, ... for 5 days; 1 and 16 for 15.
        if ((d.day - 1) % step.n != 0 || (step.n > 1 && d.day + step.n / 2 > 31)) continue;
        const double t = static_cast<double>(day) * kDay_s;
        if (t >= e0 && t <= e1) times.push_back(t);
      }
      break;
    }
    case StepKind::Months: {
      const CivilDate start = civilAt(e0).date;
      long long year = start.year;
      unsigned month = start.month;
      for (;;) {
        const double t = epochOf(year, month, 1);
        if (t > e1) break;
        if (t >= e0 && (month - 1) % step.n == 0) times.push_back(t);
        if (++month > 12) {
          month = 1;
          ++year;
        }
      }
      break;
    }
    case StepKind::Years: {
      const long long first = civilAt(e0).date.year;
      for (long long year = first - first % step.n;; year += step.n) {
        const double t = epochOf(year, 1, 1);
        if (t > e1) break;
        if (t >= e0) times.push_back(t);
      }
      break;
    }
  }
  return times;
}

std::string dateLabel(const DateStep& step, const Civil& now, const Civil* before) {
  char text[64];
  switch (step.kind) {
    case StepKind::Seconds: {
      if (step.n < 60)
        std::snprintf(text, sizeof text, "%02d:%02d:%02d", now.hh, now.mm, now.ss);
      else
        std::snprintf(text, sizeof text, "%02d:%02d", now.hh, now.mm);
      const bool new_day = before == nullptr || before->day_index != now.day_index;
      return new_day ? dayMonth(now.date) + " " + text : text;
    }
    case StepKind::Days: {
      const bool new_year = before == nullptr || before->date.year != now.date.year;
      return new_year ? dayMonth(now.date) + " " + std::to_string(now.date.year)
                      : dayMonth(now.date);
    }
    case StepKind::Months: {
      const std::string month = kMonths[now.date.month - 1];
      const bool show_year = before == nullptr || now.date.month == 1;
      return show_year ? month + " " + std::to_string(now.date.year) : month;
    }
    case StepKind::Years:
      return std::to_string(now.date.year);
  }
  return "";
}

}  // namespace

std::vector<TimeTick> relativeTimeTicks(double t0_s, double t1_s, double max_ticks, SpanUnit unit) {
  std::vector<TimeTick> ticks;
  if (!std::isfinite(t0_s) || !std::isfinite(t1_s) || !(t1_s > t0_s) || !(unit.seconds > 0.0))
    return ticks;
  const double lo = t0_s / unit.seconds, hi = t1_s / unit.seconds;
  const double step = niceStep(hi - lo, max_ticks);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1.0) {
    char text[64];
    const double value = k * step;
    std::snprintf(text, sizeof text, "%.*f", decimals, value == 0.0 ? 0.0 : value);  // no "-0"
    ticks.push_back({value * unit.seconds, text});
  }
  return ticks;
}

std::vector<TimeTick> dateTicks(double epoch0_s, double epoch1_s, double max_ticks) {
  std::vector<TimeTick> ticks;
  if (!std::isfinite(epoch0_s) || !std::isfinite(epoch1_s) || !(epoch1_s > epoch0_s)) return ticks;
  const double span_s = epoch1_s - epoch0_s;
  const std::vector<DateStep> steps = dateSteps();
  const auto fits = [&](const DateStep& s) {
    return span_s / s.approx_s <= std::max(1.0, max_ticks);
  };
  const auto found = std::find_if(steps.begin(), steps.end(), fits);
  const DateStep& step = found != steps.end() ? *found : steps.back();
  Civil before;
  bool first = true;
  for (double t : stepTimes(step, epoch0_s, epoch1_s)) {
    const Civil now = civilAt(t);
    ticks.push_back({t, dateLabel(step, now, first ? nullptr : &before)});
    before = now;
    first = false;
  }
  return ticks;
}

}  // namespace sharksim
