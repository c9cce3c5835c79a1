// Synthetic tracks for the benchmarks: a correlated random walk as an AUV records a shark.
#pragma once

#include <cmath>
#include <random>

#include "core/track/QcTable.h"

namespace sharksim::bench {

// n fixes 1-5 s apart, steps of `step_min_m`..`step_max_m`, heading wandering by 0.3 rad per
// fix, depth wandering by `climb_sd_m` per fix (0: level); every fix used.
inline QcTable randomWalkTable(std::size_t n, unsigned seed, double step_min_m = 1.0,
                               double step_max_m = 2.0, double climb_sd_m = 0.0) {
  QcTable table;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> interval(1.0, 5.0), step(step_min_m, step_max_m);
  std::normal_distribution<double> turn(0.0, 0.3), climb(0.0, climb_sd_m > 0 ? climb_sd_m : 1.0);
  table.fixes.resize(n);
  double t = 0, x = 0, y = 0, z = 0, heading = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Fix& f = table.fixes[i];
    f.time_s = t;
    f.x_m = x;
    f.y_m = y;
    f.z_m = z;
    f.row = static_cast<std::uint32_t>(i + 2);
    t += interval(rng);
    heading += turn(rng);
    const double s = step(rng);
    x += s * std::cos(heading);
    y += s * std::sin(heading);
    if (climb_sd_m > 0) z += climb(rng);
  }
  table.speed_m_s.assign(n, 0.0);
  table.overrides.assign(n, UseOverride::Automatic);
  table.used.assign(n, 1);
  table.summary.fixes = table.summary.used = n;
  return table;
}

}  // namespace sharksim::bench
