#include "render/TimeColours.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <vtkColorTransferFunction.h>

#include "core/util/TimeText.h"

namespace sharksim::render {
namespace {

// matplotlib's viridis at 9 evenly spaced stops. The ramp stops short of viridis' last, pale
// yellow (fraction 0.92 of it) so the end of a track stays visible on the light background.
constexpr std::array<std::array<double, 3>, 9> kViridis{{
    {0.267004, 0.004874, 0.329415},
    {0.282623, 0.140926, 0.457517},
    {0.229739, 0.322361, 0.545706},
    {0.172719, 0.448791, 0.557885},
    {0.127568, 0.566949, 0.550556},
    {0.157851, 0.683765, 0.501686},
    {0.369214, 0.788888, 0.382914},
    {0.678489, 0.863742, 0.189503},
    {0.993248, 0.906157, 0.143936},
}};
constexpr double kViridisUsed = 0.92;

std::array<double, 3> viridis(double v) {
  v = std::clamp(v, 0.0, 1.0) * (kViridis.size() - 1);
  const auto i = std::min<std::size_t>(static_cast<std::size_t>(v), kViridis.size() - 2);
  const double w = v - static_cast<double>(i);
  std::array<double, 3> rgb{};
  for (int c = 0; c < 3; ++c) rgb[c] = (1.0 - w) * kViridis[i][c] + w * kViridis[i + 1][c];
  return rgb;
}

}  // namespace

TimeAxis chooseTimeAxis(double duration_s) {
  const SpanUnit unit = chooseSpanUnit(duration_s);  // the plots' and the bar's unit alike
  return {unit.name, unit.seconds};
}

Rgb8 timeColour(double fraction) {
  const auto rgb = viridis(std::clamp(fraction, 0.0, 1.0) * kViridisUsed);
  Rgb8 out{};
  for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>(std::lround(rgb[c] * 255.0));
  return out;
}

vtkSmartPointer<vtkColorTransferFunction> makeTimeColourFunction(double start, double end) {
  auto function = vtkSmartPointer<vtkColorTransferFunction>::New();
  if (!(end > start)) end = start + 1.0;  // a single fix still needs a valid range
  // Enough nodes that linear RGB interpolation between them follows viridis exactly enough.
  constexpr int kNodes = 33;
  for (int k = 0; k < kNodes; ++k) {
    const double f = static_cast<double>(k) / (kNodes - 1);
    const auto rgb = viridis(f * kViridisUsed);
    function->AddRGBPoint(start + f * (end - start), rgb[0], rgb[1], rgb[2]);
  }
  function->ClampingOn();
  return function;
}

}  // namespace sharksim::render
