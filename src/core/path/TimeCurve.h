// The time curve (thesis 2.1.1, 4.2.1; SPEC 5): simulation clock -> location marker, the first
// stage of every frame. A cubic Hermite curve through the knots (t_i, i) with Fritsch-Carlson
// tangents computed exactly as SciPy's PchipInterpolator does, so the marker never decreases.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <vector>

#include "core/util/BigVector.h"

namespace sharksim {

class TimeCurve {
 public:
  // No knots: marker() is 0 and the times are 0; only a placeholder until a track is loaded.
  TimeCurve() = default;
  // `knot_times_s` must be finite and strictly increasing (QC removes duplicates and reversals
  // first); at least one knot. Throws std::invalid_argument otherwise. The storage is huge-page
  // backed like the other per-fix arrays, so a BigVector is moved in and a std::vector copied;
  // the list form is for literals, which the other two make ambiguous.
  explicit TimeCurve(BigVector<double> knot_times_s);
  explicit TimeCurve(const std::vector<double>& knot_times_s);
  TimeCurve(std::initializer_list<double> knot_times_s);

  std::size_t size() const { return times_s_.size(); }
  double startTime_s() const { return times_s_.empty() ? 0.0 : times_s_.front(); }
  double endTime_s() const { return times_s_.empty() ? 0.0 : times_s_.back(); }

  // Location marker: knot index plus progress 0..1 to the next knot, clamped to [0, n-1]
  // outside the knots; exactly i at t_i. Binary search, O(log n). NaN gives NaN.
  double marker(double t_s) const;
  // The same value, bit for bit, found from the segment of the previous call: amortised O(1)
  // while the clock moves by small steps either way; a jump falls back to binary search.
  struct Cursor {
    std::size_t segment = 0;
  };
  double marker(double t_s, Cursor& cursor) const;
  // d marker / dt in 1/s; 0 outside the knots, the last tangent at t_{n-1}.
  double markerRate_per_s(double t_s) const;
  // Inverse of marker() on [0, n-1] (clamped): the time where the marker crosses `marker`, to
  // 1e-12 relative to the segment's times (a few ulps in practice). timeAt_s(marker(t)) is t
  // only as far as the marker's own rounding allows: to about 1e-16 n / markerRate_per_s(t).
  double timeAt_s(double marker) const;

  const BigVector<double>& knotTimes_s() const { return times_s_; }
  // d(index)/dt at knot k, in 1/s: SciPy's PCHIP derivative, bit for bit. Computed from the
  // knot's neighbours when asked (a few divisions) rather than stored: 8 bytes a knot less, and
  // a million-fix path touches 8 MB fewer fresh pages while it is built.
  double tangent_per_s(std::size_t k) const;
  std::size_t memoryBytes() const;

 private:
  std::size_t segmentAt(double t_s) const;  // i with t_i <= t_s < t_{i+1}, t_s inside the knots
  double markerOn(std::size_t segment, double t_s) const;

  BigVector<double> times_s_;
};

}  // namespace sharksim
