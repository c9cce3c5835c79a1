#include "render/PathLod.h"

#include <glm/geometric.hpp>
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

#include "core/path/NearbyCurve.h"
#include "core/sim/Simulation.h"
#include "core/track/QcFlags.h"
#include "render/PathPieces.h"

namespace sharksim::render {
namespace {

using detail::kAttributeCount;
using detail::kLevelCount;
using detail::kMarker;
using detail::Piece;
using detail::Samples;

struct Group {
  std::size_t first_chunk = 0, end_chunk = 0;
  std::unique_ptr<Piece> piece;  // none for a group of one chunk
};

// How far the chords of a segment stand off the spline: the largest distance between the
// middle of a sub-chord and the curve at the middle parameter (a close estimate for these
// smooth cubics, at one evaluation per sample).
double chordDeviation_m(const HermiteSegment& segment, const std::vector<double>& u,
                        const std::vector<glm::dvec3>& p) {
  double worst = 0.0;
  for (std::size_t j = 0; j + 1 < u.size(); ++j) {
    const glm::dvec3 mid = segment.position(0.5 * (u[j] + u[j + 1]));
    worst = std::max(worst, glm::length(mid - 0.5 * (p[j] + p[j + 1])));
  }
  return worst;
}

}  // namespace

// What the colourings need of the knots: rows, flags, speeds, and a point's attributes.
struct KnotData {
  const Simulation& sim;
  const QcTable& table;
  const BigVector<std::uint32_t>& rows;

  KnotData(const Simulation& s, const QcTable& t) : sim(s), table(t), rows(s.path().knotRows()) {}
  std::uint32_t flags(std::size_t k) const { return table.fixes[rows[k]].flags; }
  float speed(std::size_t k) const {
    const double v = rows[k] < table.speed_m_s.size() ? table.speed_m_s[rows[k]] : NAN;
    return std::isfinite(v) ? static_cast<float>(v) : 0.0f;
  }
  bool gapInto(std::size_t k) const { return (flags(k + 1) & kGapBefore) != 0; }
  // A point of segment k at fraction f of its length: marker, time, the segment's speed, and
  // the QC category of the knot it leads into.
  std::array<float, kAttributeCount> along(std::size_t k, double f) const {
    const double t0 = table.t_s(rows[k]), t1 = table.t_s(rows[k + 1]);
    return {static_cast<float>(static_cast<double>(k) + f), static_cast<float>(t0 + f * (t1 - t0)),
            speed(k + 1), qcCategory(flags(k + 1))};
  }
  std::array<float, kAttributeCount> atKnot(std::size_t k, float v) const {
    return {static_cast<float>(k), static_cast<float>(table.t_s(rows[k])), v, qcCategory(flags(k))};
  }
  glm::dvec3 lifted(const glm::dvec3& p, double marker) const {
    return p + glm::dvec3(0.0, 0.0, sim.displayLiftAt_m(marker));
  }
};

struct PathLod::Impl {
  vtkSmartPointer<vtkRenderer> renderer;
  PathLodOptions options;
  PathColouring colouring = PathColouring::Knots;
  PathColourMaps colours;
  std::vector<std::unique_ptr<Piece>> chunks;
  std::vector<Group> groups;
  std::unique_ptr<Piece> gaps;             // the spline across gaps, thin and grey
  std::unique_ptr<Piece> near, near_gaps;  // the path near the view, exactly
  bool near_shown = false;
  double line_scale = 1.0;
  void applyLineWidths() {
    forEachPiece([&](Piece& p) {
      const double w = isGapPiece(p) ? options.gap_line_width_px : options.line_width_px;
      p.actor->GetProperty()->SetLineWidth(static_cast<float>(w * line_scale));
    });
  }

  // Samples of knots [first, last] into `s`; segments into a gap go to `gap_samples` instead.
  void sampleChunk(const KnotData& knots, std::size_t n, std::size_t first, std::size_t last,
                   Samples& s, Samples& gap_samples, std::vector<float>& deviations) const;
  template <class F>
  void forEachPiece(F f) {
    for (auto& chunk : chunks) f(*chunk);
    for (Group& group : groups)
      if (group.piece) f(*group.piece);
    if (gaps) f(*gaps);
    if (near) f(*near);
    if (near_gaps) f(*near_gaps);
  }
  bool isGapPiece(const Piece& p) const { return &p == gaps.get() || &p == near_gaps.get(); }
  void paintGaps(Piece& p) const {
    p.mapper->ScalarVisibilityOff();
    p.actor->GetProperty()->SetColor(0.45, 0.46, 0.5);
  }
  void repaint() {
    forEachPiece([&](Piece& p) {
      if (isGapPiece(p)) return;
      const PathPaint paint = colours.paintFor(colouring, p.marker_min, p.marker_max);
      if (paint == p.paint) return;
      p.paint = paint;
      colours.apply(colouring, paint, p.mapper, p.actor->GetProperty());
    });
  }
};

void PathLod::Impl::sampleChunk(const KnotData& knots, std::size_t n, std::size_t first,
                                std::size_t last, Samples& s, Samples& gap_samples,
                                std::vector<float>& deviations) const {
  const Path& path = knots.sim.path();
  const SpaceCurve& space = path.spaceCurve();
  const ArcLengthTable& arc = path.arcLength();
  std::vector<double> us;
  std::vector<glm::dvec3> ps;
  // Segment k at n samples: the knot, then n - 1 points at equal fractions of its length.
  auto sampleSegment = [&](std::size_t k) {
    us.assign(1, 0.0);
    ps.assign(1, space.knot(k));
    const double length_m = arc.segmentLength_m(k);
    const HermiteSegment segment = space.segment(k);
    for (std::size_t j = 1; j < n; ++j) {
      const double f = static_cast<double>(j) / static_cast<double>(n);
      us.push_back(length_m > 0.0 ? arc.parameterAt(segment, k, f * length_m) : f);
      ps.push_back(segment.position(us.back()));
    }
    us.push_back(1.0);
    ps.push_back(space.knot(k + 1));
    deviations.push_back(static_cast<float>(chordDeviation_m(segment, us, ps)));
  };
  auto endRun = [&](std::size_t k) {
    s.push(knots.lifted(space.knot(k), static_cast<double>(k)), knots.atKnot(k, knots.speed(k)),
           true);
    s.endRun();
  };
  s.clear();
  gap_samples.clear();
  std::size_t run_start = 0;
  for (std::size_t k = first; k < last; ++k) {
    sampleSegment(k);
    if (knots.gapInto(k)) {
      // The animal swims the spline across a gap too: drawn apart, thin and grey, so the
      // path stays under it without claiming the fixes were there.
      if (s.size() > run_start) endRun(k);
      run_start = s.size();
      for (std::size_t j = 0; j < ps.size(); ++j) {
        const double f = static_cast<double>(j) / static_cast<double>(ps.size() - 1);
        const auto values = knots.along(k, f);
        gap_samples.push(knots.lifted(ps[j], values[kMarker]), values, true);
      }
      gap_samples.endRun();
      continue;
    }
    const bool run_begins = s.size() == run_start;
    // The knot before a flagged knot is kept too, so the segment into it keeps its own shape
    // and colour at every level.
    const bool keep_knot = run_begins || knots.flags(k) != 0 || knots.flags(k + 1) != 0;
    s.push(knots.lifted(ps[0], static_cast<double>(k)),
           knots.atKnot(k, run_begins ? knots.speed(k + 1) : knots.speed(k)), keep_knot);
    for (std::size_t j = 1; j + 1 < ps.size(); ++j) {
      const auto values = knots.along(k, static_cast<double>(j) / static_cast<double>(n));
      s.push(knots.lifted(ps[j], values[kMarker]), values, false);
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

  const KnotData knot_data(sim, table);
  const std::size_t knots = sim.path().knotCount();
  counts_.samples_per_segment =
      std::clamp<std::size_t>(options.sample_budget / std::max<std::size_t>(knots, 1), 1,
                              std::max<std::size_t>(options.max_samples_per_segment, 1));
  Samples chunk, group, chunk_gaps, all_gaps;
  std::vector<float> deviations;
  deviations.reserve(knots);
  auto closeGroup = [&] {
    Group& g = d.groups.back();
    g.end_chunk = d.chunks.size();
    if (g.end_chunk - g.first_chunk > 1)
      g.piece = detail::makePiece(group, d.options.line_width_px, 1);
    group.clear();
  };
  // Neighbouring chunks share their boundary knot, so no segment falls between two chunks.
  for (std::size_t first = 0; first + 1 < knots; first += d.options.chunk_knots) {
    const std::size_t last = std::min(first + d.options.chunk_knots, knots - 1);
    d.sampleChunk(knot_data, counts_.samples_per_segment, first, last, chunk, chunk_gaps,
                  deviations);
    all_gaps.append(chunk_gaps);
    if (chunk.run_end.empty()) continue;  // only gaps
    if (d.groups.empty() ||
        d.chunks.size() - d.groups.back().first_chunk == d.options.group_chunks) {
      if (!d.groups.empty()) closeGroup();
      d.groups.push_back({d.chunks.size(), d.chunks.size(), nullptr});
    }
    d.chunks.push_back(detail::makePiece(chunk, d.options.line_width_px, 0));
    group.append(chunk);
  }
  if (!d.groups.empty()) closeGroup();
  if (all_gaps.size() > 0) {
    d.gaps = detail::makePiece(all_gaps, d.options.gap_line_width_px, 0, 0);
    d.paintGaps(*d.gaps);
  }
  counts_.chunks = d.chunks.size();
  for (const auto& c : d.chunks) counts_.full_points += c->levels[0].points;
  if (!deviations.empty()) {
    // A high quantile, not the maximum: one wild segment must not send every view close up.
    auto q = deviations.begin() + static_cast<std::ptrdiff_t>(0.95 * (deviations.size() - 1));
    std::nth_element(deviations.begin(), q, deviations.end());
    counts_.chord_error_m = *q;
  }
  // float32 keeps 24 bits: a vertex is off by up to 2^-24 of its distance from its anchor, and
  // the matrix product in the shader doubles that.
  d.forEachPiece([&](Piece& p) {
    counts_.float_error_m = std::max(counts_.float_error_m, 1.2e-7 * p.radius_m());
  });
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
  d.gaps.reset();
  d.near.reset();
  d.near_gaps.reset();
  d.near_shown = false;
  d.renderer = nullptr;
  counts_ = Counts{};
}

void PathLod::dropActors() {
  impl_->forEachPiece([](Piece& p) {
    p.actor = nullptr;
    p.mapper = nullptr;
  });
}

namespace {

// The part [t_in, t_out] of the chord a + t (b - a), t in [0, 1], inside the ball; false when
// it misses the ball.
bool chordInBall(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& centre,
                 double radius_m, double& t_in, double& t_out) {
  const glm::dvec3 d = b - a, m = a - centre;
  const double dd = glm::dot(d, d);
  if (!(dd > 0.0)) return false;
  const double half_b = glm::dot(m, d), c = glm::dot(m, m) - radius_m * radius_m;
  const double discriminant = half_b * half_b - dd * c;
  if (discriminant < 0.0) return false;
  const double root = std::sqrt(discriminant);
  t_in = std::max((-half_b - root) / dd, 0.0);
  t_out = std::min((-half_b + root) / dd, 1.0);
  return t_in < t_out;
}

// The close-up's chords are as long as the curve allows (a third of a pixel off it): on an
// Argos track one runs from a knot far behind the animal to one far ahead, and the colours,
// interpolated along it from a red end to a white one, would be one smear at the animal. So
// inside the close-up no chord is longer than this share of its radius.
constexpr double kNearColourStep = 1.0 / 64.0;
constexpr int kMaxColourSteps = 512;

}  // namespace

void PathLod::showNear(const Simulation& sim, const QcTable& table, const NearbyCurve& path,
                       const NearbyCurve& gaps, const glm::dvec3& centre, double radius_m) {
  Impl& d = *impl_;
  const KnotData knots(sim, table);
  const SpaceCurve& space = sim.path().spaceCurve();
  const ArcLengthTable& arc = sim.path().arcLength();
  auto toSamples = [&](const NearbyCurve& curve) {
    Samples s;
    std::size_t begin = 0;
    for (std::size_t end : curve.run_ends) {
      // Where each point is along its segment, for the colours: the chords' lengths summed
      // (they are within a third of a pixel of the curve), so the arc length is integrated
      // only where a run starts inside a segment. Per point it cost 25 ms for a dense track.
      double along_m = 0.0;
      std::array<float, kAttributeCount> previous{};
      for (std::size_t i = begin; i < end; ++i) {
        const CurvePoint& p = curve.points[i];
        const CurvePoint* before = i > begin ? &curve.points[i - 1] : nullptr;
        if (before && before->segment == p.segment) {
          along_m += glm::length(p.position - before->position);
        } else if (before && p.segment == before->segment + 1 && before->u == 1.0) {
          along_m = glm::length(p.position - before->position);  // from the knot
        } else {
          along_m = p.u > 0.0 ? arc.lengthTo_m(space, p.segment, p.u) : 0.0;
        }
        const double length_m = arc.segmentLength_m(p.segment);
        const double f = length_m > 0.0 ? along_m / length_m : p.u;
        const auto values = knots.along(p.segment, std::clamp(f, 0.0, 1.0));
        double t_in = 0.0, t_out = 0.0;
        if (before && radius_m > 0.0 &&
            chordInBall(before->position, p.position, centre, radius_m, t_in, t_out)) {
          const double chord_m = glm::length(p.position - before->position);
          const int steps = static_cast<int>(std::min<double>(
              kMaxColourSteps, std::ceil((t_out - t_in) * chord_m / (kNearColourStep * radius_m))));
          for (int j = 0; j <= steps; ++j) {
            const double t = t_in + (t_out - t_in) * j / std::max(steps, 1);
            if (!(t > 0.0 && t < 1.0)) continue;  // the chord's own ends are pushed as they are
            std::array<float, kAttributeCount> between;
            for (int a = 0; a < kAttributeCount; ++a)
              between[a] = static_cast<float>(previous[a] + t * (values[a] - previous[a]));
            const glm::dvec3 q = before->position + t * (p.position - before->position);
            s.push(knots.lifted(q, between[kMarker]), between, true);
          }
        }
        s.push(knots.lifted(p.position, values[kMarker]), values, true);
        previous = values;
      }
      s.endRun();
      begin = end;
    }
    return s;
  };
  auto replace = [&](std::unique_ptr<Piece>& piece, const NearbyCurve& curve, double width_px) {
    if (piece && d.renderer) d.renderer->RemoveActor(piece->actor);
    piece.reset();
    if (curve.points.empty()) return;
    piece = detail::makePiece(toSamples(curve), width_px, 0, 0);
    if (d.renderer) d.renderer->AddActor(piece->actor);
  };
  replace(d.near, path, d.options.line_width_px);
  replace(d.near_gaps, gaps, d.options.gap_line_width_px);
  if (d.near_gaps) d.paintGaps(*d.near_gaps);
  d.applyLineWidths();
  d.near_shown = true;
  d.repaint();
}

void PathLod::hideNear() {
  impl_->near_shown = false;
}

bool PathLod::nearShown() const {
  return impl_->near_shown;
}

void PathLod::setLineScale(double scale) {
  impl_->line_scale = scale > 0.0 ? scale : 1.0;
  impl_->applyLineWidths();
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
  counts_.drawn_points = counts_.drawn_actors = 0;
  for (std::unique_ptr<Piece>* near : {&d.near, &d.near_gaps}) {
    if (!*near) continue;
    (*near)->actor->SetVisibility(d.near_shown);
    if (d.near_shown) {
      counts_.drawn_points += (*near)->levels[0].points;
      ++counts_.drawn_actors;
    }
  }
  if (d.gaps) d.gaps->actor->SetVisibility(!d.near_shown);
  if (d.near_shown) {
    // Close up the near pieces draw everything in view, exactly; the chords would stand beside.
    for (auto& chunk : d.chunks) chunk->actor->SetVisibility(false);
    for (Group& g : d.groups)
      if (g.piece) g.piece->actor->SetVisibility(false);
    return;
  }
  const int* size = renderer->GetSize();
  const double width_px = size[0] > 0 ? size[0] : 300.0, height_px = size[1] > 0 ? size[1] : 300.0;
  vtkMatrix4x4* clip = renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      renderer->GetTiledAspectRatio(), -1.0, 1.0);
  const double ppp = d.options.points_per_px;
  for (Group& g : d.groups) {
    bool all_in_view = true;
    double wanted = 0.0;
    for (std::size_t c = g.first_chunk; c < g.end_chunk; ++c) {
      Piece& chunk = *d.chunks[c];
      chunk.wanted = detail::wantedPoints(chunk, clip, width_px, height_px, ppp);
      all_in_view = all_in_view && chunk.wanted >= 0.0;
      wanted += std::max(chunk.wanted, 0.0);
    }
    // Nothing to cull and no full detail wanted: one actor draws what its chunks would have.
    // Not the group around the animal in the Knots colouring, which re-maps its colours every
    // frame: as chunks, only the one or two there change, and the rest stay in the still
    // layer's kept part (StillLayer) with the other flat pieces.
    const bool moving_colours =
        d.colouring == PathColouring::Knots && g.piece && g.piece->paint == PathPaint::Mapped;
    const bool as_group =
        g.piece && all_in_view && wanted <= g.piece->levels[1].points && !moving_colours;
    if (g.piece) g.piece->actor->SetVisibility(as_group);
    for (std::size_t c = g.first_chunk; c < g.end_chunk; ++c) {
      Piece& chunk = *d.chunks[c];
      chunk.actor->SetVisibility(!as_group);
      if (as_group || chunk.wanted < 0.0) continue;  // culled by VTK too: keep its level
      counts_.drawn_points += detail::showLevel(chunk, chunk.wanted);
      ++counts_.drawn_actors;
    }
    if (as_group) {
      counts_.drawn_points += detail::showLevel(*g.piece, wanted);
      ++counts_.drawn_actors;
    }
  }
  if (d.gaps) {
    counts_.drawn_points += d.gaps->levels[0].points;
    ++counts_.drawn_actors;
  }
}

std::size_t PathLod::gapPointCount() const {
  return impl_->gaps ? impl_->gaps->levels[0].points : 0;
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
