// Times as people read them, in one place for the HUD, the scene's legend, the playback bar and
// the plots: spans ("290 days", "3.4 years", "2 h 05 min"), UTC dates and playback rates. Tracks
// run from seconds (an AUV following a shark) to years (an albatross); each text keeps the
// precision a reader of that span needs, never "1.24e+03 days".
#pragma once

#include <string>

#include "core/track/Track.h"

namespace sharksim {

// A span of time, rounded to what its size needs:
//   under 10 s     "6.3 s"             under 1 min    "45 s"
//   under 10 min   "2 min 05 s"        under 1 h      "35 min"
//   under 48 h     "2 h 05 min"        under 10 days  "3.5 days"
//   under 2 years  "290 days"          beyond         "3.4 years", "12 years"
// (a year is 365.25 days). Negative spans get a "-"; a span that is not finite gives "".
std::string formatSpan(double seconds);

// The unit a time axis of this span reads best in, and its size in seconds: s (under 10 min),
// min (under 3 h), h (under 3 days), days (under 3 years), years.
struct SpanUnit {
  const char* name = "s";
  double seconds = 1.0;
};
SpanUnit chooseSpanUnit(double span_s);

// UTC date-times at the precision asked: "2011-10-05", "2011-10-05 14:22",
// "2011-10-05 14:22:05" (rounded down, so a clock's read-out ticks with it). "" if not finite.
enum class DateDetail { Day, Minute, Second };
std::string formatUtcDate(double epoch_s, DateDetail detail);

// The clock's read-out, one rule for the HUD and the playback bar: "2013-06-14 10:32:05 UTC"
// (at `detail`, rounded down) on tracks with dates, "t = 123.4 s" on tracks in seconds; "" if
// not finite.
std::string formatClockTime(TimeKind kind, double time_s, DateDetail detail);

// The detail a clock's read-out needs on a track of this span: seconds on tracks under a day
// (the AUV's), minutes on longer ones, where seconds would only flicker.
DateDetail dateDetailForSpan(double span_s);

// A playback rate to three significant digits: "x0.25", "x1", "x34.9", "x500", "x20,000",
// "x418,000" (for x417,600), "x5,000,000".
std::string formatRate(double rate);

}  // namespace sharksim
