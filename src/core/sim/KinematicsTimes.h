// The clock times the kinematics table samples: every dt_s (the user's step, or one chosen for
// the track) or the used fixes' own times. Shared by `sharksim-cli kinematics` and the window's
// export, so both pick the same default step and refuse the same ranges.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "core/sim/Simulation.h"
#include "core/track/QcTable.h"

namespace sharksim {

// The most rows a step chosen by defaultKinematicsStep_s gives: 140-190 MB of CSV and a few
// seconds to write, and still a tenth of the median fix interval on most real tracks.
constexpr std::size_t kDefaultKinematicsMaxRows = 1'000'000;
// The most rows any step may give (regularTimes refuses more): 5e7 steps after the first row,
// about 7 GB of CSV.
constexpr std::size_t kMaxKinematicsRows = 50'000'001;

// Rows of regularTimes(from_s, to_s, dt_s), counted without building them; 0 for a step that
// is not positive or a range that ends before it starts. Saturates instead of overflowing.
std::size_t regularRowCount(double from_s, double to_s, double dt_s);

// The step for [from_s, to_s] when the user gives none: a tenth of the median fix interval,
// rounded down to 1, 2 or 5 x 10^k s (so at least ten rows per typical interval, in a step a
// person can read), then raised along the same 1-2-5 ladder until the range takes at most
// `max_rows` rows. With no median interval (one fix, or all at one time) the bound alone
// decides; an empty range gets 1 s.
double defaultKinematicsStep_s(double median_interval_s, double from_s, double to_s,
                               std::size_t max_rows = kDefaultKinematicsMaxRows);
// The same for the table's median interval over the path's whole time range.
double defaultKinematicsStep_s(const Simulation& sim, const QcTable& table);

// Every dt_s from `from_s` to `to_s` (inclusive within rounding); throws std::invalid_argument
// for a bad range or step, and when that is over kMaxKinematicsRows rows (the message names
// `--dt`, as the command line has it).
std::vector<double> regularTimes(double from_s, double to_s, double dt_s);
// The times of the used fixes within [from_s, to_s].
std::vector<double> knotTimes(const Simulation& sim, const QcTable& table, double from_s,
                              double to_s);

// What a front end asks for (the command line's --dt, --from, --to, --at-fixes; the Python
// module's keywords of the same names), and the times that gives.
struct KinematicsRequest {
  std::optional<double> dt_s;          // default: defaultKinematicsStep_s over the range
  std::optional<double> from_s, to_s;  // default: the first and last used fix
  bool at_fixes = false;               // the used fixes' times instead of every dt_s
};
struct KinematicsSampling {
  std::vector<double> times;
  double dt_s = 0.0;         // the step taken (0 at the fixes)
  bool step_chosen = false;  // dt_s was chosen for the track, not asked for
};
// Throws std::invalid_argument for a range that ends before it starts, or a step that is not
// positive or gives over kMaxKinematicsRows rows.
KinematicsSampling kinematicsSampling(const Simulation& sim, const QcTable& table,
                                      const KinematicsRequest& request);

}  // namespace sharksim
