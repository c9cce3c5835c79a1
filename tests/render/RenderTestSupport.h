// Shared by the render tests: loading the bundled data, and reading a PNG back as pixels.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/sim/Simulation.h"
#include "core/track/QcTable.h"
#include "render/FlagStyle.h"

namespace sharksim::render {
class OffscreenView;
}

namespace sharksim::render::test {

// The QC table of one individual of a file in data/ ("" = the first individual).
QcTable loadDataTable(const std::string& file_name, const std::string& individual = "");

// A correlated random walk, every fix used, 1-5 s and 1-2 m apart, level (so the display
// lifts it); speeds are the chords' as QC computes them.
QcTable randomWalk(std::size_t n, unsigned seed);

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<Rgb8> pixels;  // row-major, bottom row first (VTK's order)

  // Pixels within `tolerance` (per channel) of `colour`.
  std::size_t countNear(const Rgb8& colour, int tolerance) const;
  std::size_t distinctColours() const;
};

RgbImage readPng(const std::string& path);

// What the view shows now: rendered, then read back.
RgbImage renderAndRead(OffscreenView& view);

// The simulation options of the scene tests: a 4,000-vertex shark, quick to skin.
SimulationOptions smallShark();

// A directory for this test's renders (created), so a human can look at them afterwards.
std::string renderOutputPath(const std::string& file_name);

// Fails the current test (and returns false) when there is no X display.
bool haveDisplay();

}  // namespace sharksim::render::test
