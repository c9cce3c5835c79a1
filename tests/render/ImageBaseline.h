// The one image comparison every baseline test uses (as F3D does): a render against a PNG in
// tests/baselines/, within a named tolerance. On failure the actual image and a difference image
// are written beside the build's test output, and the message says where.
// SHARKSIM_UPDATE_BASELINES=1 writes the actual image as the new baseline instead (look at it
// before committing it).
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "RenderTestSupport.h"

namespace sharksim::render::test {

struct ImageTolerance {
  const char* name;
  int channel;            // a pixel differs when any channel differs by more than this
  double pixel_fraction;  // the images differ when more than this fraction of pixels differ
};

// Same Mesa, same scene: only rounding in rasterisation may differ.
inline constexpr ImageTolerance kStrictImage{"strict", 6, 0.002};
// Scenes with thin lines and text, where an edge pixel may flip.
inline constexpr ImageTolerance kSceneImage{"scene", 24, 0.01};

::testing::AssertionResult matchesBaseline(const RgbImage& actual, const std::string& baseline_name,
                                           const ImageTolerance& tolerance);

}  // namespace sharksim::render::test
