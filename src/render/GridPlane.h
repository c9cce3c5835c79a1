// The reference grid under a track: square cells of a round metric size, so a viewer can read
// distances off the view at any scale from an AUV's metres to Argos' hundreds of kilometres.
#pragma once

#include <string>

#include <vtkSmartPointer.h>

class vtkActor;

namespace sharksim::render {

// The smallest of 1, 2, 5 x 10^k metres that divides `extent_m` into at most `max_cells` cells.
// Extents of zero (a single fix) or non-finite get 1 m.
double chooseGridSpacing_m(double extent_m, int max_cells = 12);

// "0.5 m", "10 m", "2 km", "100 km": how a spacing is written in titles and legends.
std::string formatDistance(double metres);

struct GridPlan {
  double spacing_m = 1.0;
  double x_min_m = 0.0, x_max_m = 0.0;  // grid lines at multiples of spacing_m
  double y_min_m = 0.0, y_max_m = 0.0;
  double z_m = 0.0;  // height of the plane
};

// A grid covering bounds (xmin, xmax, ymin, ymax, zmin, zmax) with one spare cell on every side,
// in a plane a little below the lowest fix so it never hides the track.
GridPlan planGrid(const double bounds[6]);

vtkSmartPointer<vtkActor> makeGridActor(const GridPlan& plan);

}  // namespace sharksim::render
