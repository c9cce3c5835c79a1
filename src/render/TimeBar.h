// The key to the path's colours: a viridis bar with round time ticks in the bottom-left corner.
#pragma once

#include <vector>

#include <vtkSmartPointer.h>

#include "render/TimeColours.h"

class vtkProp;

namespace sharksim::render {

// Props of a bar from 0 to `end` (in axis.unit), titled "time since first fix (unit)".
// Every size times `scale` (the overlay scale of the output, overlayScale()).
std::vector<vtkSmartPointer<vtkProp>> makeTimeBar(const TimeAxis& axis, double end,
                                                  double scale = 1.0);

}  // namespace sharksim::render
