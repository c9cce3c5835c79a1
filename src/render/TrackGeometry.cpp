#include "render/TrackGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>

#include "core/track/QcFlags.h"
#include "render/FlagStyle.h"

namespace sharksim::render {
namespace {

// Fixes excluded by the user without any flag: a neutral grey ring.
constexpr Rgb8 kExcludedWithoutFlag{110, 110, 110};

// Point sets whose every point is also a vertex cell, with one optional scalar array.
struct PointSet {
  glm::dvec3 origin{0.0};
  vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
  vtkSmartPointer<vtkCellArray> cells = vtkSmartPointer<vtkCellArray>::New();
  vtkSmartPointer<vtkDoubleArray> time;
  vtkSmartPointer<vtkUnsignedCharArray> colour;

  explicit PointSet(const glm::dvec3& o) : origin(o) { points->SetDataTypeToDouble(); }

  vtkIdType point(double x, double y, double z) {
    return points->InsertNextPoint(x - origin.x, y - origin.y, z - origin.z);
  }
  vtkIdType add(const Fix& fix) {
    const vtkIdType id = point(fix.x_m, fix.y_m, fix.z_m);
    cells->InsertNextCell(1, &id);
    return id;
  }

  void useTime() {
    time = vtkSmartPointer<vtkDoubleArray>::New();
    time->SetName(kTimeArray);
  }

  void useColour() {
    colour = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colour->SetName(kColourArray);
    colour->SetNumberOfComponents(3);
  }

  vtkSmartPointer<vtkPolyData> finish(bool as_lines) const {
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    if (as_lines) {
      data->SetLines(cells);
    } else {
      data->SetVerts(cells);
    }
    if (time) data->GetPointData()->SetScalars(time);
    if (colour) data->GetPointData()->SetScalars(colour);
    return data;
  }
};

Rgb8 glyphColour(std::uint32_t flags) {
  const auto family = glyphFamily(flags);
  return family ? flagFamilyStyle(*family).colour : kExcludedWithoutFlag;
}

// The polyline cells: one per run of used fixes without a gap in it.
vtkSmartPointer<vtkPolyData> buildPath(const QcTable& table, const std::vector<std::size_t>& rows,
                                       double seconds_per_unit, const glm::dvec3& origin) {
  PointSet set(origin);
  set.useTime();
  set.cells = vtkSmartPointer<vtkCellArray>::New();
  std::vector<vtkIdType> run;
  auto closeRun = [&]() {
    if (run.size() >= 2) set.cells->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
    run.clear();
  };
  for (std::size_t i : rows) {
    const Fix& fix = table.fixes[i];
    if (fix.flags & kGapBefore) closeRun();
    run.push_back(set.point(fix.x_m, fix.y_m, fix.z_m));
    set.time->InsertNextValue(table.t_s(i) / seconds_per_unit);
  }
  closeRun();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(set.points);
  data->SetLines(set.cells);
  data->GetPointData()->SetScalars(set.time);
  return data;
}

// Dash and space of equal length along the segment from a to b; at least 3 dashes so a short
// gap still reads as dashed, at most 400 so a huge one stays cheap.
void addDashes(const Fix& a, const Fix& b, double dash_length_m, PointSet& set) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m, dz = b.z_m - a.z_m;
  const double length = std::sqrt(dx * dx + dy * dy + dz * dz);
  if (!(length > 0.0)) return;
  const double periods = std::clamp(std::floor(length / (2.0 * dash_length_m)), 3.0, 400.0);
  const double step = 1.0 / periods;
  for (int k = 0; k < static_cast<int>(periods); ++k) {
    const double f0 = k * step, f1 = (k + 0.5) * step;
    const vtkIdType ids[2] = {set.point(a.x_m + f0 * dx, a.y_m + f0 * dy, a.z_m + f0 * dz),
                              set.point(a.x_m + f1 * dx, a.y_m + f1 * dy, a.z_m + f1 * dz)};
    set.cells->InsertNextCell(2, ids);
  }
}

}  // namespace

FixGlyphSets buildFixGlyphSets(const QcTable& table, double seconds_per_unit,
                               const glm::dvec3& origin, std::size_t plain_stride,
                               const std::vector<std::size_t>* only) {
  plain_stride = std::max<std::size_t>(plain_stride, 1);
  std::size_t plain_seen = 0;
  PointSet plain(origin), flagged(origin), excluded(origin);
  plain.useTime();
  flagged.useColour();
  excluded.useColour();
  auto addFix = [&](std::size_t i) {
    const Fix& fix = table.fixes[i];
    if (!hasPosition(fix)) return;
    if (!table.used[i]) {
      excluded.add(fix);
      const Rgb8 c = glyphColour(fix.flags);
      excluded.colour->InsertNextTypedTuple(c.data());
    } else if (fix.flags != 0) {
      flagged.add(fix);
      const Rgb8 c = glyphColour(fix.flags);
      flagged.colour->InsertNextTypedTuple(c.data());
    } else if (plain_seen++ % plain_stride == 0) {
      plain.add(fix);
      plain.time->InsertNextValue(table.t_s(i) / seconds_per_unit);
    }
  };
  if (only) {
    for (std::size_t i : *only) addFix(i);
  } else {
    for (std::size_t i = 0; i < table.size(); ++i) addFix(i);
  }
  return {plain.finish(false), flagged.finish(false), excluded.finish(false)};
}

TrackGeometry buildTrackGeometry(const QcTable& table, double seconds_per_unit,
                                 double dash_length_m, std::size_t plain_stride,
                                 const glm::dvec3& origin) {
  TrackGeometry geometry;
  geometry.origin = origin;
  const std::vector<std::size_t> rows = table.usedRows();
  geometry.path = buildPath(table, rows, seconds_per_unit, origin);

  PointSet gaps(origin);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    const Fix& fix = table.fixes[rows[k]];
    if (fix.flags & kGapBefore) addDashes(table.fixes[rows[k - 1]], fix, dash_length_m, gaps);
  }
  geometry.gaps = gaps.finish(true);

  PointSet raw(origin);
  std::vector<vtkIdType> raw_ids;
  for (const Fix& fix : table.fixes) {
    if (hasPosition(fix)) raw_ids.push_back(raw.point(fix.x_m, fix.y_m, fix.z_m));
  }
  if (raw_ids.size() >= 2) {
    raw.cells->InsertNextCell(static_cast<vtkIdType>(raw_ids.size()), raw_ids.data());
  }
  geometry.raw = raw.finish(true);
  FixGlyphSets glyphs = buildFixGlyphSets(table, seconds_per_unit, origin, plain_stride);
  geometry.plain_fixes = glyphs.plain;
  geometry.flagged_used = glyphs.flagged_used;
  geometry.excluded = glyphs.excluded;
  const Box3 box = positionBox(table);
  geometry.has_bounds = !box.empty();
  if (geometry.has_bounds) box.toBounds(geometry.bounds);
  return geometry;
}

}  // namespace sharksim::render
