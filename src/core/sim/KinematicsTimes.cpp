#include "core/sim/KinematicsTimes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sharksim {
namespace {

// The 1-2-5 ladder: rung n is {1, 2, 5}[n mod 3] x 10^floor(n / 3). Negative powers divide by an
// exact power of ten, so rung -3 is the same double as the literal 0.1.
double rung_s(long n) {
  const long decade = n >= 0 ? n / 3 : -((-n + 2) / 3);
  const double mantissa = (n - 3 * decade) == 0 ? 1.0 : (n - 3 * decade) == 1 ? 2.0 : 5.0;
  double power = 1.0;
  for (long k = 0; k < std::labs(decade); ++k) power *= 10.0;
  return decade >= 0 ? mantissa * power : mantissa / power;
}

// The highest rung at or below x (x > 0), allowing for rounding in x (0.30000000000000004).
long rungAtOrBelow(double x) {
  long n = 3 * static_cast<long>(std::floor(std::log10(x)));
  const double slack = 1.0 + 1e-9;
  while (rung_s(n) > x * slack) --n;
  while (rung_s(n + 1) <= x * slack) ++n;
  return n;
}

}  // namespace

std::size_t regularRowCount(double from_s, double to_s, double dt_s) {
  if (!(dt_s > 0.0) || !(to_s >= from_s)) return 0;
  const double steps = std::floor((to_s - from_s) / dt_s + 1e-9);
  if (!(steps < 1e18)) return std::numeric_limits<std::size_t>::max();
  return static_cast<std::size_t>(steps) + 1;
}

double defaultKinematicsStep_s(double median_interval_s, double from_s, double to_s,
                               std::size_t max_rows) {
  const double span_s = to_s - from_s;
  if (!(span_s > 0.0)) return 1.0;
  // No typical interval (a table without two distinct valid times): the range is the one
  // interval there is.
  const double interval_s =
      median_interval_s > 0.0 && std::isfinite(median_interval_s) ? median_interval_s : span_s;
  long n = rungAtOrBelow(interval_s / 10.0);
  // Rungs below span / max_rows give more than max_rows rows: start the climb there.
  n = std::max(n, rungAtOrBelow(span_s / static_cast<double>(std::max<std::size_t>(max_rows, 2))));
  while (regularRowCount(from_s, to_s, rung_s(n)) > max_rows) ++n;
  return rung_s(n);
}

double defaultKinematicsStep_s(const Simulation& sim, const QcTable& table) {
  return defaultKinematicsStep_s(table.summary.median_interval_s, sim.startTime_s(),
                                 sim.endTime_s());
}

std::vector<double> regularTimes(double from_s, double to_s, double dt_s) {
  if (!(dt_s > 0.0) || !(to_s >= from_s)) throw std::invalid_argument("bad time range or step");
  const std::size_t rows = regularRowCount(from_s, to_s, dt_s);
  if (rows > kMaxKinematicsRows)
    throw std::invalid_argument("--dt is too small for this time range (over 5e7 rows)");
  std::vector<double> times;
  times.reserve(rows);
  for (std::size_t k = 0; k < rows; ++k) times.push_back(from_s + static_cast<double>(k) * dt_s);
  return times;
}

std::vector<double> knotTimes(const Simulation& sim, const QcTable& table, double from_s,
                              double to_s) {
  std::vector<double> times;
  for (std::uint32_t row : sim.path().knotRows()) {
    const double t = table.t_s(row);
    if (t >= from_s && t <= to_s) times.push_back(t);
  }
  return times;
}

KinematicsSampling kinematicsSampling(const Simulation& sim, const QcTable& table,
                                      const KinematicsRequest& request) {
  const Path& path = sim.path();
  const double from = request.from_s.value_or(path.startTime_s());
  const double to = request.to_s.value_or(path.endTime_s());
  if (!(to >= from)) throw std::invalid_argument("--to must not be before --from");
  KinematicsSampling sampling;
  if (request.at_fixes) {
    sampling.times = knotTimes(sim, table, from, to);
    return sampling;
  }
  sampling.step_chosen = !request.dt_s.has_value();
  sampling.dt_s =
      request.dt_s.value_or(defaultKinematicsStep_s(table.summary.median_interval_s, from, to));
  sampling.times = regularTimes(from, to, sampling.dt_s);
  return sampling;
}

}  // namespace sharksim
