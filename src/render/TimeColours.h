// Colour by time: a viridis ramp (perceptually uniform, colour-blind safe, readable in greyscale)
// and the unit the time axis is labelled in.
#pragma once

#include <string>

#include <vtkSmartPointer.h>

#include "render/FlagStyle.h"

class vtkColorTransferFunction;

namespace sharksim::render {

struct TimeAxis {
  std::string unit;  // "s", "min", "h", "days", "years"
  double seconds_per_unit = 1.0;
};

// A unit that keeps the labels of a track of this duration short (2097 s -> min, 290 days -> days,
// 3.4 years -> years): core's chooseSpanUnit.
TimeAxis chooseTimeAxis(double duration_s);

// The ramp at fraction 0..1 (clamped): what the path's colour is at that fraction of the track.
Rgb8 timeColour(double fraction);

// The same ramp spread over [start, end] (in any unit), for mappers and the scalar bar.
vtkSmartPointer<vtkColorTransferFunction> makeTimeColourFunction(double start, double end);

}  // namespace sharksim::render
