// The building blocks of the playback path (PathLod): samples of the spline, their levels of
// detail as poly data, and the pieces (one actor each) that draw them. Internal to the render
// library.
//
// Every piece's points are stored relative to its own anchor, the centre of its box, and its
// actor stands at the anchor: VTK composes the actor and camera matrices in double precision,
// so a vertex is placed to float precision of its distance from the anchor (a metre of a
// 5,000 km track is 0.5 m of float rounding at the origin of the track, 1e-7 of a chunk's size
// at its own).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include <vtkSmartPointer.h>

#include "render/TrackColouring.h"

class vtkActor;
class vtkMatrix4x4;
class vtkPolyData;
class vtkPolyDataMapper;

namespace sharksim::render::detail {

inline constexpr int kLevelCount = 5;
inline constexpr std::array<std::size_t, kLevelCount> kStrides{1, 4, 16, 64, 256};

enum Attribute { kMarker, kTime, kSpeed, kQc, kAttributeCount };

// Samples at full detail, before they become levels: of one chunk, of a group of chunks, of
// the gaps, or of the path near the view.
struct Samples {
  std::vector<double> xyz;  // world metres: float only relative to an anchor
  std::array<std::vector<float>, kAttributeCount> attributes;
  std::vector<std::uint8_t> keep;    // in every level: run ends, flagged knots and their previous
  std::vector<std::size_t> run_end;  // one past the last sample of each polyline
  std::size_t size() const { return keep.size(); }
  void clear();
  void append(const Samples& o);
  void push(const glm::dvec3& p, const std::array<float, kAttributeCount>& values, bool keep_it);
  void endRun() { run_end.push_back(size()); }
};

struct Level {
  vtkSmartPointer<vtkPolyData> data;
  std::size_t points = 0;
};

// A chunk, a group of chunks, the gaps or the near path: one actor and its levels.
struct Piece {
  std::array<Level, kLevelCount> levels;
  vtkSmartPointer<vtkPolyDataMapper> mapper;
  vtkSmartPointer<vtkActor> actor;
  glm::dvec3 anchor{0.0};                 // where the actor stands; points are relative to it
  double bounds[6] = {0, 0, 0, 0, 0, 0};  // world
  float marker_min = 0.0f, marker_max = 0.0f;
  int level = 0;
  double wanted = 0.0;  // points wanted this frame; negative when out of view
  PathPaint paint = PathPaint::Unset;
  // Half the box's diagonal: how far a vertex can be from the anchor.
  double radius_m() const;
};

// Levels from `first_level` to `last_level` (inclusive) of the samples, relative to the box
// centre. A group has no full-detail level of its own, since its chunks draw that as well.
std::unique_ptr<Piece> makePiece(const Samples& s, double line_width_px, int first_level,
                                 int last_level = kLevelCount - 1);

// Points a piece wants for its projected extent; negative when it is out of view.
double wantedPoints(const Piece& piece, vtkMatrix4x4* clip, double width_px, double height_px,
                    double points_per_px);

// The coarsest level with at least `wanted` points; swapping the mapper's input only when the
// level changes keeps a still camera free of buffer uploads.
std::size_t showLevel(Piece& piece, double wanted);

}  // namespace sharksim::render::detail
