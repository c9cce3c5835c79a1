#include "render/PathPieces.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>

#include <vtkTypeInt32Array.h>
#include "render/CameraFit.h"

namespace sharksim::render::detail {
namespace {

constexpr std::array<const char*, kAttributeCount> kAttributeNames{kMarkerArray, kPathTimeArray,
                                                                   kPathSpeedArray, kQcArray};

// The samples of one level: every `stride`th of each run, its ends and the kept knots, as
// float offsets from `anchor`.
Level makeLevel(const Samples& s, std::size_t stride, const glm::dvec3& anchor,
                std::vector<std::size_t>& picked) {
  picked.clear();
  // 32-bit cell indices: no piece holds 2^31 points, and a million fixes save 8 MB a copy.
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->InsertNextValue(0);
  std::size_t begin = 0;
  for (std::size_t end : s.run_end) {
    for (std::size_t i = begin; i < end; ++i) {
      if ((i - begin) % stride == 0 || s.keep[i] || i + 1 == end) picked.push_back(i);
    }
    offsets->InsertNextValue(static_cast<std::int32_t>(picked.size()));
    begin = end;
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(picked.size()));
  auto* xyz = static_cast<float*>(points->GetVoidPointer(0));
  auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(picked.size()));
  const double origin[3] = {anchor.x, anchor.y, anchor.z};
  for (std::size_t i = 0; i < picked.size(); ++i) {
    for (int c = 0; c < 3; ++c)
      xyz[3 * i + c] = static_cast<float>(s.xyz[3 * picked[i] + c] - origin[c]);
    connectivity->SetValue(static_cast<vtkIdType>(i), static_cast<std::int32_t>(i));
  }
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  lines->SetData(offsets, connectivity);
  Level level;
  level.data = vtkSmartPointer<vtkPolyData>::New();
  level.data->SetPoints(points);
  level.data->SetLines(lines);
  for (int a = 0; a < kAttributeCount; ++a) {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetName(kAttributeNames[a]);
    array->SetNumberOfTuples(static_cast<vtkIdType>(picked.size()));
    float* out = array->GetPointer(0);
    for (std::size_t i = 0; i < picked.size(); ++i) out[i] = s.attributes[a][picked[i]];
    level.data->GetPointData()->AddArray(array);
  }
  level.points = picked.size();
  // The mapper's bounds (of the points its cells use) are cached once computed: here, on the
  // thread that builds the geometry, not in the first frame's clipping range (36 ms of a
  // million-fix load's GUI thread).
  double bounds[6];
  level.data->GetCellsBounds(bounds);
  return level;
}

}  // namespace

void Samples::clear() {
  xyz.clear();
  for (auto& a : attributes) a.clear();
  keep.clear();
  run_end.clear();
}

void Samples::append(const Samples& o) {
  for (std::size_t end : o.run_end) run_end.push_back(size() + end);
  xyz.insert(xyz.end(), o.xyz.begin(), o.xyz.end());
  for (int a = 0; a < kAttributeCount; ++a)
    attributes[a].insert(attributes[a].end(), o.attributes[a].begin(), o.attributes[a].end());
  keep.insert(keep.end(), o.keep.begin(), o.keep.end());
}

void Samples::push(const glm::dvec3& p, const std::array<float, kAttributeCount>& values,
                   bool keep_it) {
  xyz.push_back(p.x);
  xyz.push_back(p.y);
  xyz.push_back(p.z);
  for (int a = 0; a < kAttributeCount; ++a) attributes[a].push_back(values[a]);
  keep.push_back(keep_it);
}

double Piece::radius_m() const {
  return 0.5 * std::hypot(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]);
}

std::unique_ptr<Piece> makePiece(const Samples& s, double line_width_px, int first_level,
                                 int last_level) {
  auto piece = std::make_unique<Piece>();
  glm::dvec3 lo{1e300}, hi{-1e300};
  for (std::size_t i = 0; i < s.size(); ++i) {
    const glm::dvec3 p{s.xyz[3 * i], s.xyz[3 * i + 1], s.xyz[3 * i + 2]};
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  piece->anchor = s.size() > 0 ? 0.5 * (lo + hi) : glm::dvec3(0.0);
  std::vector<std::size_t> picked;
  for (int l = first_level; l <= last_level; ++l)
    piece->levels[l] = makeLevel(s, kStrides[l], piece->anchor, picked);
  for (int l = last_level + 1; l < kLevelCount; ++l) piece->levels[l] = piece->levels[last_level];
  piece->level = first_level;
  if (s.size() > 0) {
    const double b[6] = {lo.x, hi.x, lo.y, hi.y, lo.z, hi.z};
    std::copy(std::begin(b), std::end(b), piece->bounds);
    piece->marker_min = s.attributes[kMarker].front();
    piece->marker_max = s.attributes[kMarker].back();
  }
  piece->mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  piece->mapper->SetInputData(piece->levels[first_level].data);
  piece->actor = vtkSmartPointer<vtkActor>::New();
  piece->actor->SetMapper(piece->mapper);
  piece->actor->SetPosition(piece->anchor.x, piece->anchor.y, piece->anchor.z);
  piece->actor->GetProperty()->SetLineWidth(static_cast<float>(line_width_px));
  piece->actor->GetProperty()->LightingOff();
  return piece;
}

// The box's corners in clip coordinates: out of view when all 8 lie beyond one side plane.
double wantedPoints(const Piece& piece, vtkMatrix4x4* clip, double width_px, double height_px,
                    double points_per_px) {
  const ProjectedBox box = projectBox(clip, piece.bounds);
  if (box.behind == 8 ||
      std::any_of(std::begin(box.outside), std::end(box.outside), [](int n) { return n == 8; }))
    return -1.0;
  // A corner behind the eye: the camera is in or at the piece, which wants every point.
  if (box.behind > 0) return std::numeric_limits<double>::infinity();
  const double *lo = box.lo, *hi = box.hi;
  return points_per_px *
         std::max((hi[0] - lo[0]) * 0.5 * width_px, (hi[1] - lo[1]) * 0.5 * height_px);
}

std::size_t showLevel(Piece& piece, double wanted) {
  int level = kLevelCount - 1;
  // A group has no full-detail level: it stops at its finest.
  while (level > 0 && static_cast<double>(piece.levels[level].points) < wanted &&
         piece.levels[level - 1].data) {
    --level;
  }
  if (level != piece.level) {
    piece.level = level;
    piece.mapper->SetInputData(piece.levels[level].data);
  }
  return piece.levels[level].points;
}

}  // namespace sharksim::render::detail
