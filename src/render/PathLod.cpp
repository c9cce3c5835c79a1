#include "render/PathLod.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>

#include "core/sim/Simulation.h"
#include "core/track/QcFlags.h"
#include "render/TimeColours.h"

namespace sharksim::render {
namespace {

constexpr std::array<std::size_t, PathLod::kLevelCount> kStrides{1, 4, 16, 64, 256};
constexpr const char* kMarkerArray = "marker";
constexpr const char* kTimeArray = "time_s";
constexpr const char* kSpeedArray = "speed_m_s";
constexpr const char* kQcArray = "qc";

// How a chunk is coloured this frame. Only Mapped goes through a lookup table; the Knots mode
// paints chunks wholly behind or wholly beyond the horizon flat, so moving the horizon re-maps
// only the one or two chunks it lies in.
enum class Paint { Unset, Mapped, Passed, Far };

// One chunk's samples at full detail, before they become levels. Reused between chunks.
struct Samples {
  std::vector<float> xyz, marker, time_s, speed_m_s, qc;
  std::vector<std::uint8_t> keep;    // in every level: run ends, flagged knots and their previous
  std::vector<std::size_t> run_end;  // one past the last sample of each polyline
  void clear() {
    for (auto* v : {&xyz, &marker, &time_s, &speed_m_s, &qc}) v->clear();
    keep.clear();
    run_end.clear();
  }
};

struct Level {
  vtkSmartPointer<vtkPolyData> data;
  std::size_t points = 0;
};

struct Chunk {
  std::array<Level, PathLod::kLevelCount> levels;
  vtkSmartPointer<vtkPolyDataMapper> mapper;
  vtkSmartPointer<vtkActor> actor;
  double bounds[6] = {0, 0, 0, 0, 0, 0};
  float marker_min = 0.0f, marker_max = 0.0f;
  int level = 0;
  bool in_view = true;
  Paint paint = Paint::Unset;
};

vtkSmartPointer<vtkFloatArray> floatArray(const char* name, const std::vector<float>& from,
                                          const std::vector<std::size_t>& picked) {
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(static_cast<vtkIdType>(picked.size()));
  float* out = array->GetPointer(0);
  for (std::size_t i = 0; i < picked.size(); ++i) out[i] = from[picked[i]];
  return array;
}

// The samples of one level: every `stride`th of each run, its ends and the kept knots.
Level makeLevel(const Samples& s, std::size_t stride, std::vector<std::size_t>& picked) {
  picked.clear();
  auto offsets = vtkSmartPointer<vtkIdTypeArray>::New();
  offsets->InsertNextValue(0);
  std::size_t begin = 0;
  for (std::size_t end : s.run_end) {
    for (std::size_t i = begin; i < end; ++i) {
      if ((i - begin) % stride == 0 || s.keep[i] || i + 1 == end) picked.push_back(i);
    }
    offsets->InsertNextValue(static_cast<vtkIdType>(picked.size()));
    begin = end;
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(picked.size()));
  auto* xyz = static_cast<float*>(points->GetVoidPointer(0));
  auto connectivity = vtkSmartPointer<vtkIdTypeArray>::New();
  connectivity->SetNumberOfTuples(static_cast<vtkIdType>(picked.size()));
  for (std::size_t i = 0; i < picked.size(); ++i) {
    std::copy_n(&s.xyz[3 * picked[i]], 3, xyz + 3 * i);
    connectivity->SetValue(static_cast<vtkIdType>(i), static_cast<vtkIdType>(i));
  }
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  lines->SetData(offsets, connectivity);
  Level level;
  level.data = vtkSmartPointer<vtkPolyData>::New();
  level.data->SetPoints(points);
  level.data->SetLines(lines);
  vtkPointData* pd = level.data->GetPointData();
  pd->AddArray(floatArray(kMarkerArray, s.marker, picked));
  pd->AddArray(floatArray(kTimeArray, s.time_s, picked));
  pd->AddArray(floatArray(kSpeedArray, s.speed_m_s, picked));
  pd->AddArray(floatArray(kQcArray, s.qc, picked));
  level.points = picked.size();
  return level;
}

}  // namespace

struct PathLod::Impl {
  vtkSmartPointer<vtkRenderer> renderer;
  PathLodOptions options;
  PathColouring colouring = PathColouring::Knots;
  double marker_now = 0.0;
  std::size_t samples_per_segment = 1;
  double speed_max_m_s = 1.0;
  std::size_t drawn_points = 0;
  std::vector<Chunk> chunks;
  vtkSmartPointer<vtkLookupTable> knots_lut = makeKnotsLookupTable(KnotsHorizon{});
  vtkSmartPointer<vtkLookupTable> qc_lut = makeQcLookupTable();
  vtkSmartPointer<vtkColorTransferFunction> time_colours;
  vtkSmartPointer<vtkColorTransferFunction> speed_colours;

  void buildChunk(const Simulation& sim, const QcTable& table, std::size_t first, std::size_t last,
                  Samples& s, std::vector<std::size_t>& picked);
  void paint(Chunk& chunk, Paint paint);
  void repaint();
};

void PathLod::Impl::buildChunk(const Simulation& sim, const QcTable& table, std::size_t first,
                               std::size_t last, Samples& s, std::vector<std::size_t>& picked) {
  const Path& path = sim.path();
  const SpaceCurve& space = path.spaceCurve();
  const ArcLengthTable& arc = path.arcLength();
  const auto& rows = path.knotRows();
  const std::size_t n = samples_per_segment;
  auto flags = [&](std::size_t k) { return table.fixes[rows[k]].flags; };
  auto speed = [&](std::size_t k) {
    const double v = rows[k] < table.speed_m_s.size() ? table.speed_m_s[rows[k]] : NAN;
    return std::isfinite(v) ? static_cast<float>(v) : 0.0f;
  };
  auto push = [&](const glm::dvec3& p, double marker, double t_s, float v, float qc, bool keep) {
    s.xyz.push_back(static_cast<float>(p.x));
    s.xyz.push_back(static_cast<float>(p.y));
    s.xyz.push_back(static_cast<float>(p.z + sim.displayLiftAt_m(marker)));
    s.marker.push_back(static_cast<float>(marker));
    s.time_s.push_back(static_cast<float>(t_s));
    s.speed_m_s.push_back(v);
    s.qc.push_back(qc);
    s.keep.push_back(keep);
  };
  s.clear();
  std::size_t run_start = s.marker.size();
  for (std::size_t k = first; k < last; ++k) {
    // The static scene draws the gap as dashes; the swum path stops and starts again.
    if (flags(k + 1) & kGapBefore) {
      if (s.marker.size() > run_start) {
        const double t_s = table.t_s(rows[k]);
        push(space.knot(k), static_cast<double>(k), t_s, speed(k), qcCategory(flags(k)), true);
        s.run_end.push_back(s.marker.size());
      }
      run_start = s.marker.size();
      continue;
    }
    const double t0_s = table.t_s(rows[k]), t1_s = table.t_s(rows[k + 1]);
    const float segment_speed = speed(k + 1);
    const bool run_begins = s.marker.size() == run_start;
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
  if (s.marker.size() > run_start) {
    push(space.knot(last), static_cast<double>(last), table.t_s(rows[last]), speed(last),
         qcCategory(flags(last)), true);
    s.run_end.push_back(s.marker.size());
  }
  if (s.run_end.empty()) return;

  Chunk chunk;
  for (int l = 0; l < kLevelCount; ++l) chunk.levels[l] = makeLevel(s, kStrides[l], picked);
  chunk.levels[0].data->GetBounds(chunk.bounds);
  chunk.marker_min = s.marker.front();
  chunk.marker_max = s.marker.back();
  chunk.mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  chunk.mapper->SetInputData(chunk.levels[0].data);
  chunk.mapper->SetScalarModeToUsePointFieldData();
  chunk.mapper->SetColorModeToMapScalars();
  chunk.mapper->UseLookupTableScalarRangeOn();
  // Flat chunks hold a table that never changes: the mapper's time includes its table's, and a
  // moving Knots table would otherwise rebuild every chunk's buffers every frame.
  chunk.mapper->SetLookupTable(qc_lut);
  chunk.actor = vtkSmartPointer<vtkActor>::New();
  chunk.actor->SetMapper(chunk.mapper);
  chunk.actor->GetProperty()->SetLineWidth(static_cast<float>(options.line_width_px));
  chunk.actor->GetProperty()->LightingOff();
  chunks.push_back(std::move(chunk));
}

void PathLod::Impl::paint(Chunk& chunk, Paint paint) {
  if (chunk.paint == paint) return;
  chunk.paint = paint;
  if (paint == Paint::Mapped) {
    switch (colouring) {
      case PathColouring::Knots:
        chunk.mapper->SetLookupTable(knots_lut);
        chunk.mapper->SelectColorArray(kMarkerArray);
        break;
      case PathColouring::Time:
        chunk.mapper->SetLookupTable(time_colours);
        chunk.mapper->SelectColorArray(kTimeArray);
        break;
      case PathColouring::Speed:
        chunk.mapper->SetLookupTable(speed_colours);
        chunk.mapper->SelectColorArray(kSpeedArray);
        break;
      case PathColouring::Qc:
        chunk.mapper->SetLookupTable(qc_lut);
        chunk.mapper->SelectColorArray(kQcArray);
        break;
    }
    chunk.mapper->ScalarVisibilityOn();
    return;
  }
  chunk.mapper->ScalarVisibilityOff();
  chunk.mapper->SetLookupTable(qc_lut);
  const auto rgb = toUnitRgb(paint == Paint::Passed ? kPassedColour : kFarColour);
  chunk.actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
}

void PathLod::Impl::repaint() {
  const double horizon_end = marker_now + options.horizon.black_knots;
  for (Chunk& chunk : chunks) {
    Paint p = Paint::Mapped;
    if (colouring == PathColouring::Knots) {
      if (chunk.marker_max < marker_now) p = Paint::Passed;
      if (chunk.marker_min > horizon_end) p = Paint::Far;
    }
    paint(chunk, p);
  }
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
  d.knots_lut = makeKnotsLookupTable(options.horizon);
  setKnotsWindow(d.knots_lut, d.marker_now, options.horizon);
  d.time_colours = makeTimeColourFunction(0.0, sim.endTime_s() - sim.startTime_s());
  d.speed_max_m_s = speedColourMax_m_s(table);
  d.speed_colours = makeSpeedColourFunction(d.speed_max_m_s);

  const std::size_t knots = sim.path().knotCount();
  d.samples_per_segment =
      std::clamp<std::size_t>(options.sample_budget / std::max<std::size_t>(knots, 1), 1,
                              std::max<std::size_t>(options.max_samples_per_segment, 1));
  Samples samples;
  std::vector<std::size_t> picked;
  // Neighbouring chunks share their boundary knot, so no segment falls between two chunks.
  for (std::size_t first = 0; first + 1 < knots; first += d.options.chunk_knots) {
    const std::size_t last = std::min(first + d.options.chunk_knots, knots - 1);
    d.buildChunk(sim, table, first, last, samples, picked);
  }
  d.repaint();
  for (Chunk& chunk : d.chunks) renderer->AddActor(chunk.actor);
}

void PathLod::clear() {
  Impl& d = *impl_;
  if (d.renderer) {
    for (Chunk& chunk : d.chunks) d.renderer->RemoveActor(chunk.actor);
  }
  d.chunks.clear();
  d.renderer = nullptr;
  d.drawn_points = 0;
}

void PathLod::setColouring(PathColouring colouring) {
  impl_->colouring = colouring;
  for (Chunk& chunk : impl_->chunks) chunk.paint = Paint::Unset;
  impl_->repaint();
}

PathColouring PathLod::colouring() const {
  return impl_->colouring;
}

void PathLod::setCurrentMarker(double marker) {
  Impl& d = *impl_;
  d.marker_now = marker;
  if (d.colouring != PathColouring::Knots) return;
  setKnotsWindow(d.knots_lut, marker, d.options.horizon);
  d.repaint();
}

void PathLod::update(vtkRenderer* renderer) {
  Impl& d = *impl_;
  const int* size = renderer->GetSize();
  const double width_px = size[0] > 0 ? size[0] : 300.0, height_px = size[1] > 0 ? size[1] : 300.0;
  vtkMatrix4x4* m = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      renderer->GetTiledAspectRatio(), -1.0, 1.0);
  d.drawn_points = 0;
  for (Chunk& chunk : d.chunks) {
    // Clip coordinates of the 8 box corners: outside when all lie beyond one side plane.
    int outside[5] = {0, 0, 0, 0, 0};  // left, right, bottom, top, behind the eye
    double x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
    for (int c = 0; c < 8; ++c) {
      const double p[4] = {chunk.bounds[c & 1], chunk.bounds[2 + ((c >> 1) & 1)],
                           chunk.bounds[4 + ((c >> 2) & 1)], 1.0};
      double q[4];
      m->MultiplyPoint(p, q);
      outside[0] += q[0] < -q[3];
      outside[1] += q[0] > q[3];
      outside[2] += q[1] < -q[3];
      outside[3] += q[1] > q[3];
      outside[4] += q[3] <= 1e-9;
      if (q[3] > 1e-9) {
        x_min = std::min(x_min, q[0] / q[3]);
        x_max = std::max(x_max, q[0] / q[3]);
        y_min = std::min(y_min, q[1] / q[3]);
        y_max = std::max(y_max, q[1] / q[3]);
      }
    }
    chunk.in_view = std::none_of(outside, outside + 5, [](int n) { return n == 8; });
    if (!chunk.in_view) continue;  // culled by VTK too: keep its level, so no rebuild
    // A corner behind the eye: the camera is in or at the chunk, which wants every point.
    const double extent_px = outside[4] > 0 ? std::numeric_limits<double>::infinity()
                                            : std::max((x_max - x_min) * 0.5 * width_px,
                                                       (y_max - y_min) * 0.5 * height_px);
    const double wanted = d.options.points_per_px * extent_px;
    int level = 0;
    for (int l = kLevelCount - 1; l > 0; --l) {
      if (static_cast<double>(chunk.levels[l].points) >= wanted) {
        level = l;
        break;
      }
    }
    if (level != chunk.level) {
      chunk.level = level;
      chunk.mapper->SetInputData(chunk.levels[level].data);
    }
    d.drawn_points += chunk.levels[level].points;
  }
}

std::size_t PathLod::chunkCount() const {
  return impl_->chunks.size();
}
std::size_t PathLod::samplesPerSegment() const {
  return impl_->samples_per_segment;
}

std::size_t PathLod::fullPointCount() const {
  std::size_t n = 0;
  for (const Chunk& chunk : impl_->chunks) n += chunk.levels[0].points;
  return n;
}

std::size_t PathLod::drawnPointCount() const {
  return impl_->drawn_points;
}

std::size_t PathLod::colourMappedChunkCount() const {
  return static_cast<std::size_t>(
      std::count_if(impl_->chunks.begin(), impl_->chunks.end(),
                    [](const Chunk& c) { return c.paint == Paint::Mapped; }));
}
int PathLod::chunkLevel(std::size_t chunk) const {
  return impl_->chunks.at(chunk).level;
}

std::size_t PathLod::chunkPointCount(std::size_t chunk, int level) const {
  return impl_->chunks.at(chunk).levels.at(level).points;
}

bool PathLod::chunkLevelHasKnot(std::size_t chunk, int level, std::size_t knot) const {
  auto* markers = vtkFloatArray::SafeDownCast(
      impl_->chunks.at(chunk).levels.at(level).data->GetPointData()->GetArray(kMarkerArray));
  const float* m = markers->GetPointer(0);
  return std::find(m, m + markers->GetNumberOfTuples(), static_cast<float>(knot)) !=
         m + markers->GetNumberOfTuples();
}

void PathLod::bounds(double out[6]) const {
  const double empty[6] = {0, 0, 0, 0, 0, 0};
  std::copy_n(impl_->chunks.empty() ? empty : impl_->chunks.front().bounds, 6, out);
  for (const Chunk& chunk : impl_->chunks) {
    for (int a = 0; a < 3; ++a) {
      out[2 * a] = std::min(out[2 * a], chunk.bounds[2 * a]);
      out[2 * a + 1] = std::max(out[2 * a + 1], chunk.bounds[2 * a + 1]);
    }
  }
}

double PathLod::speedMax_m_s() const {
  return impl_->speed_max_m_s;
}

vtkSmartPointer<vtkScalarBarActor> PathLod::makeSpeedBar() const {
  return makeSpeedScalarBar(impl_->speed_colours);
}

}  // namespace sharksim::render
