#include "render/PathLod.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <vtkActor.h>
#include <vtkBoundingBox.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTypeInt32Array.h>

#include "core/sim/Simulation.h"
#include "core/track/QcFlags.h"

namespace sharksim::render {
namespace {

constexpr std::array<std::size_t, PathLod::kLevelCount> kStrides{1, 4, 16, 64, 256};

enum Attribute { kMarker, kTime, kSpeed, kQc, kAttributeCount };
constexpr std::array<const char*, kAttributeCount> kAttributeNames{kMarkerArray, kPathTimeArray,
                                                                   kPathSpeedArray, kQcArray};

// Samples at full detail, before they become levels: of one chunk, or of a group of chunks.
struct Samples {
  std::vector<float> xyz;
  std::array<std::vector<float>, kAttributeCount> attributes;
  std::vector<std::uint8_t> keep;    // in every level: run ends, flagged knots and their previous
  std::vector<std::size_t> run_end;  // one past the last sample of each polyline
  std::size_t size() const { return keep.size(); }
  void clear() {
    xyz.clear();
    for (auto& a : attributes) a.clear();
    keep.clear();
    run_end.clear();
  }
  void append(const Samples& o) {
    for (std::size_t end : o.run_end) run_end.push_back(size() + end);
    xyz.insert(xyz.end(), o.xyz.begin(), o.xyz.end());
    for (int a = 0; a < kAttributeCount; ++a)
      attributes[a].insert(attributes[a].end(), o.attributes[a].begin(), o.attributes[a].end());
    keep.insert(keep.end(), o.keep.begin(), o.keep.end());
  }
};

struct Level {
  vtkSmartPointer<vtkPolyData> data;
  std::size_t points = 0;
};

// A chunk, or a group of chunks: one actor and its levels.
struct Piece {
  std::array<Level, PathLod::kLevelCount> levels;
  vtkSmartPointer<vtkPolyDataMapper> mapper;
  vtkSmartPointer<vtkActor> actor;
  double bounds[6] = {0, 0, 0, 0, 0, 0};
  float marker_min = 0.0f, marker_max = 0.0f;
  int level = 0;
  double wanted = 0.0;  // points wanted this frame; negative when out of view
  PathPaint paint = PathPaint::Unset;
};

struct Group {
  std::size_t first_chunk = 0, end_chunk = 0;
  std::unique_ptr<Piece> piece;  // none for a group of one chunk
};

// The samples of one level: every `stride`th of each run, its ends and the kept knots.
Level makeLevel(const Samples& s, std::size_t stride, std::vector<std::size_t>& picked) {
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
  for (std::size_t i = 0; i < picked.size(); ++i) {
    std::copy_n(&s.xyz[3 * picked[i]], 3, xyz + 3 * i);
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

// Levels from `first_level` on: a group has no full-detail level of its own, since its chunks
// draw that as well and a second copy of every sample would cost 40 bytes a fix.
std::unique_ptr<Piece> makePiece(const Samples& s, double line_width_px,
                                 std::vector<std::size_t>& picked, int first_level) {
  auto piece = std::make_unique<Piece>();
  for (int l = first_level; l < PathLod::kLevelCount; ++l)
    piece->levels[l] = makeLevel(s, kStrides[l], picked);
  piece->level = first_level;
  piece->levels[first_level].data->GetBounds(piece->bounds);
  piece->marker_min = s.attributes[kMarker].front();
  piece->marker_max = s.attributes[kMarker].back();
  piece->mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  piece->mapper->SetInputData(piece->levels[first_level].data);
  piece->actor = vtkSmartPointer<vtkActor>::New();
  piece->actor->SetMapper(piece->mapper);
  piece->actor->GetProperty()->SetLineWidth(static_cast<float>(line_width_px));
  piece->actor->GetProperty()->LightingOff();
  return piece;
}

// Points a piece wants for its projected extent; negative when it is out of view. The box's
// corners in clip coordinates: out of view when all 8 lie beyond one side plane.
double wantedPoints(const Piece& piece, vtkMatrix4x4* clip, double width_px, double height_px,
                    double points_per_px) {
  int outside[5] = {0, 0, 0, 0, 0};  // left, right, bottom, top, behind the eye
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};  // normalised device x, y
  for (int c = 0; c < 8; ++c) {
    const double p[4] = {piece.bounds[c & 1], piece.bounds[2 + ((c >> 1) & 1)],
                         piece.bounds[4 + ((c >> 2) & 1)], 1.0};
    double q[4];
    clip->MultiplyPoint(p, q);
    outside[4] += q[3] <= 1e-9;
    for (int a = 0; a < 2; ++a) {
      outside[2 * a] += q[a] < -q[3];
      outside[2 * a + 1] += q[a] > q[3];
      if (q[3] > 1e-9) lo[a] = std::min(lo[a], q[a] / q[3]), hi[a] = std::max(hi[a], q[a] / q[3]);
    }
  }
  if (std::any_of(outside, outside + 5, [](int n) { return n == 8; })) return -1.0;
  // A corner behind the eye: the camera is in or at the piece, which wants every point.
  if (outside[4] > 0) return std::numeric_limits<double>::infinity();
  return points_per_px *
         std::max((hi[0] - lo[0]) * 0.5 * width_px, (hi[1] - lo[1]) * 0.5 * height_px);
}

// The coarsest level with at least `wanted` points; swapping the mapper's input only when the
// level changes keeps a still camera free of buffer uploads.
std::size_t showLevel(Piece& piece, double wanted) {
  int level = PathLod::kLevelCount - 1;
  while (level > 0 && static_cast<double>(piece.levels[level].points) < wanted) --level;
  if (level != piece.level) {
    piece.level = level;
    piece.mapper->SetInputData(piece.levels[level].data);
  }
  return piece.levels[level].points;
}

}  // namespace

struct PathLod::Impl {
  vtkSmartPointer<vtkRenderer> renderer;
  PathLodOptions options;
  PathColouring colouring = PathColouring::Knots;
  PathColourMaps colours;
  std::vector<std::unique_ptr<Piece>> chunks;
  std::vector<Group> groups;

  void sampleChunk(const Simulation& sim, const QcTable& table, std::size_t n, std::size_t first,
                   std::size_t last, Samples& s) const;
  template <class F>
  void forEachPiece(F f) {
    for (auto& chunk : chunks) f(*chunk);
    for (Group& group : groups)
      if (group.piece) f(*group.piece);
  }
  void repaint() {
    forEachPiece([&](Piece& p) {
      const PathPaint paint = colours.paintFor(colouring, p.marker_min, p.marker_max);
      if (paint == p.paint) return;
      p.paint = paint;
      colours.apply(colouring, paint, p.mapper, p.actor->GetProperty());
    });
  }
};

void PathLod::Impl::sampleChunk(const Simulation& sim, const QcTable& table, std::size_t n,
                                std::size_t first, std::size_t last, Samples& s) const {
  const Path& path = sim.path();
  const SpaceCurve& space = path.spaceCurve();
  const ArcLengthTable& arc = path.arcLength();
  const auto& rows = path.knotRows();
  auto flags = [&](std::size_t k) { return table.fixes[rows[k]].flags; };
  auto speed = [&](std::size_t k) {
    const double v = rows[k] < table.speed_m_s.size() ? table.speed_m_s[rows[k]] : NAN;
    return std::isfinite(v) ? static_cast<float>(v) : 0.0f;
  };
  auto push = [&](const glm::dvec3& p, double marker, double t_s, float v, float qc, bool keep) {
    s.xyz.push_back(static_cast<float>(p.x));
    s.xyz.push_back(static_cast<float>(p.y));
    s.xyz.push_back(static_cast<float>(p.z + sim.displayLiftAt_m(marker)));
    const float values[kAttributeCount] = {static_cast<float>(marker), static_cast<float>(t_s), v,
                                           qc};
    for (int a = 0; a < kAttributeCount; ++a) s.attributes[a].push_back(values[a]);
    s.keep.push_back(keep);
  };
  auto endRun = [&](std::size_t k) {
    push(space.knot(k), static_cast<double>(k), table.t_s(rows[k]), speed(k), qcCategory(flags(k)),
         true);
    s.run_end.push_back(s.size());
  };
  s.clear();
  std::size_t run_start = 0;
  for (std::size_t k = first; k < last; ++k) {
    // The static scene draws the gap as dashes; the swum path stops and starts again.
    if (flags(k + 1) & kGapBefore) {
      if (s.size() > run_start) endRun(k);
      run_start = s.size();
      continue;
    }
    const double t0_s = table.t_s(rows[k]), t1_s = table.t_s(rows[k + 1]);
    const float segment_speed = speed(k + 1);
    const bool run_begins = s.size() == run_start;
    const float into_next = qcCategory(flags(k + 1));
    // The knot before a flagged knot is kept too, so the segment into it keeps its own shape
    // and colour at every level.
    const bool keep_knot = run_begins || flags(k) != 0 || flags(k + 1) != 0;
    push(space.knot(k), static_cast<double>(k), t0_s, run_begins ? segment_speed : speed(k),
         qcCategory(flags(k)), keep_knot);
    const double length_m = arc.segmentLength_m(k);
    const HermiteSegment segment = space.segment(k);
    for (std::size_t j = 1; j < n; ++j) {
      const double f = static_cast<double>(j) / static_cast<double>(n);
      const double u = length_m > 0.0 ? arc.parameterAt(space, k, f * length_m) : f;
      push(segment.position(u), static_cast<double>(k) + f, t0_s + f * (t1_s - t0_s), segment_speed,
           into_next, false);
    }
  }
  if (s.size() > run_start) endRun(last);
}

PathLod::PathLod() : impl_(std::make_unique<Impl>()) {}
PathLod::~PathLod() {
  clear();
}

void PathLod::build(const Simulation& sim, const QcTable& table, vtkRenderer* renderer,
                    const PathLodOptions& options) {
  clear();
  Impl& d = *impl_;
  d.renderer = renderer;
  d.options = options;
  d.options.chunk_knots = std::max<std::size_t>(options.chunk_knots, 1);
  d.options.group_chunks = std::max<std::size_t>(options.group_chunks, 1);
  counts_.speed_max_m_s = speedColourMax_m_s(table);
  d.colours.build(sim.endTime_s() - sim.startTime_s(), counts_.speed_max_m_s, options.horizon);

  const std::size_t knots = sim.path().knotCount();
  counts_.samples_per_segment =
      std::clamp<std::size_t>(options.sample_budget / std::max<std::size_t>(knots, 1), 1,
                              std::max<std::size_t>(options.max_samples_per_segment, 1));
  Samples chunk, group;
  std::vector<std::size_t> picked;
  auto closeGroup = [&] {
    Group& g = d.groups.back();
    g.end_chunk = d.chunks.size();
    if (g.end_chunk - g.first_chunk > 1)
      g.piece = makePiece(group, d.options.line_width_px, picked, 1);
    group.clear();
  };
  // Neighbouring chunks share their boundary knot, so no segment falls between two chunks.
  for (std::size_t first = 0; first + 1 < knots; first += d.options.chunk_knots) {
    const std::size_t last = std::min(first + d.options.chunk_knots, knots - 1);
    d.sampleChunk(sim, table, counts_.samples_per_segment, first, last, chunk);
    if (chunk.run_end.empty()) continue;  // only gaps
    if (d.groups.empty() ||
        d.chunks.size() - d.groups.back().first_chunk == d.options.group_chunks) {
      if (!d.groups.empty()) closeGroup();
      d.groups.push_back({d.chunks.size(), d.chunks.size(), nullptr});
    }
    d.chunks.push_back(makePiece(chunk, d.options.line_width_px, picked, 0));
    group.append(chunk);
  }
  if (!d.groups.empty()) closeGroup();
  counts_.chunks = d.chunks.size();
  for (const auto& c : d.chunks) counts_.full_points += c->levels[0].points;
  d.repaint();
  if (renderer) attach(renderer);
}

void PathLod::attach(vtkRenderer* renderer) {
  Impl& d = *impl_;
  if (d.renderer) d.forEachPiece([&](Piece& p) { d.renderer->RemoveActor(p.actor); });
  d.renderer = renderer;
  if (renderer) d.forEachPiece([&](Piece& p) { renderer->AddActor(p.actor); });
}

void PathLod::clear() {
  Impl& d = *impl_;
  if (d.renderer) d.forEachPiece([&](Piece& p) { d.renderer->RemoveActor(p.actor); });
  d.chunks.clear();
  d.groups.clear();
  d.renderer = nullptr;
  counts_ = Counts{};
}

void PathLod::setColouring(PathColouring colouring) {
  impl_->colouring = colouring;
  impl_->forEachPiece([](Piece& p) { p.paint = PathPaint::Unset; });
  impl_->repaint();
}

void PathLod::setCurrentMarker(double marker) {
  impl_->colours.setMarker(marker);
  if (impl_->colouring == PathColouring::Knots) impl_->repaint();
}

void PathLod::update(vtkRenderer* renderer) {
  Impl& d = *impl_;
  const int* size = renderer->GetSize();
  const double width_px = size[0] > 0 ? size[0] : 300.0, height_px = size[1] > 0 ? size[1] : 300.0;
  vtkMatrix4x4* clip = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      renderer->GetTiledAspectRatio(), -1.0, 1.0);
  const double ppp = d.options.points_per_px;
  counts_.drawn_points = counts_.drawn_actors = 0;
  for (Group& g : d.groups) {
    bool all_in_view = true;
    double wanted = 0.0;
    for (std::size_t c = g.first_chunk; c < g.end_chunk; ++c) {
      Piece& chunk = *d.chunks[c];
      chunk.wanted = wantedPoints(chunk, clip, width_px, height_px, ppp);
      all_in_view = all_in_view && chunk.wanted >= 0.0;
      wanted += std::max(chunk.wanted, 0.0);
    }
    // Nothing to cull and no full detail wanted: one actor draws what its chunks would have.
    const bool as_group = g.piece && all_in_view && wanted <= g.piece->levels[1].points;
    if (g.piece) g.piece->actor->SetVisibility(as_group);
    for (std::size_t c = g.first_chunk; c < g.end_chunk; ++c) {
      Piece& chunk = *d.chunks[c];
      chunk.actor->SetVisibility(!as_group);
      if (as_group || chunk.wanted < 0.0) continue;  // culled by VTK too: keep its level
      counts_.drawn_points += showLevel(chunk, chunk.wanted);
      ++counts_.drawn_actors;
    }
    if (as_group) {
      counts_.drawn_points += showLevel(*g.piece, wanted);
      ++counts_.drawn_actors;
    }
  }
}

std::size_t PathLod::colourMappedPieceCount() const {
  std::size_t n = 0;
  impl_->forEachPiece([&](Piece& p) { n += p.paint == PathPaint::Mapped; });
  return n;
}

int PathLod::chunkLevel(std::size_t chunk) const {
  return impl_->chunks.at(chunk)->level;
}

std::size_t PathLod::chunkPointCount(std::size_t chunk, int level) const {
  return impl_->chunks.at(chunk)->levels.at(level).points;
}

bool PathLod::chunkLevelHasKnot(std::size_t chunk, int level, std::size_t knot) const {
  auto* markers = vtkFloatArray::SafeDownCast(
      impl_->chunks.at(chunk)->levels.at(level).data->GetPointData()->GetArray(kMarkerArray));
  const float *m = markers->GetPointer(0), *end = m + markers->GetNumberOfTuples();
  return std::find(m, end, static_cast<float>(knot)) != end;
}

void PathLod::bounds(double out[6]) const {
  vtkBoundingBox box;
  for (const auto& chunk : impl_->chunks) box.AddBounds(chunk->bounds);
  std::fill_n(out, 6, 0.0);
  if (box.IsValid()) box.GetBounds(out);
}

vtkSmartPointer<vtkScalarBarActor> PathLod::makeSpeedBar() const {
  return makeSpeedScalarBar(impl_->colours.speedColours());
}

}  // namespace sharksim::render
