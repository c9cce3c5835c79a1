// The animal's current position on screen: a ring with a pointer along its heading, drawn over
// everything else, so it is found at a glance in a whole-track or map view among thousands of
// fix glyphs (whose rings it must not resemble: it is dark, haloed, and points).
#pragma once

#include <vtkSmartPointer.h>

class vtkActor2D;
class vtkRenderer;

namespace sharksim::render {

class PositionMark {
 public:
  PositionMark() = default;
  ~PositionMark();
  PositionMark(const PositionMark&) = delete;
  PositionMark& operator=(const PositionMark&) = delete;

  // `scale` multiplies every size (the overlay scale of the output).
  void build(vtkRenderer* renderer, double scale = 1.0);
  void clear();
  // At viewport pixel (x, y) from the bottom-left, the pointer `heading_deg` counter-clockwise
  // from screen up, the ring round an animal drawn `animal_px` long (so it frames the animal
  // instead of covering it).
  void show(double x_px, double y_px, double heading_deg, double animal_px = 0.0);
  void hide();
  bool visible() const;
  double radiusPx() const { return radius_px_; }

 private:
  vtkSmartPointer<vtkRenderer> renderer_;
  vtkSmartPointer<vtkActor2D> actor_;
  double scale_ = 1.0;
  double drawn_heading_deg_ = 0.0;
  double radius_px_ = 11.0;
  bool drawn_ = false;  // the shapes exist, for drawn_heading_deg_
};

}  // namespace sharksim::render
