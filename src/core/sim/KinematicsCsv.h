// The kinematics table (`sharksim-cli kinematics`, and File > Export kinematics in the app):
// one row per clock time with the path's state and the shark's locomotion, in one format so
// both front ends write the same bytes.
#pragma once

#include <cstddef>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "core/sim/KinematicsTimes.h"
#include "core/sim/Simulation.h"
#include "core/track/QcTable.h"

namespace sharksim {

// Called after every few thousand rows with the rows written so far and the total; returning
// false stops the writer there (the caller then discards the output). Runs on the writer's
// thread.
using KinematicsProgress = std::function<bool(std::size_t rows_done, std::size_t rows_total)>;

// The header line (without '\n'): the path and locomotion columns, then `timestamp` when the
// table's times are UTC date-times and `lon,lat` when its positions came from lon/lat.
std::string kinematicsCsvHeader(const QcTable& table);

// Header and one row per time (seconds since the individual's first fix). Positions are the
// path's, without the display's lift. `table` is the one `sim` was built from: it gives the
// first fix's date-time and the geo frame. Returns false when `progress` stopped it.
bool writeKinematicsCsv(std::ostream& out, const Simulation& sim, const QcTable& table,
                        const std::vector<double>& times, const KinematicsProgress& progress = {});

}  // namespace sharksim
