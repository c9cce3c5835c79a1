// How each family of QC flags looks in the 3D view and its legend: one colour per family, chosen
// to stay distinct from the viridis time colours of the path and from each other.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/track/QcTable.h"

namespace sharksim::render {

// Several QC flags that mean the same thing to a viewer share a family (and a colour).
enum class FlagFamily {
  Speed,
  Spike,
  IsolatedDetection,
  MovebankMark,
  Duplicate,
  TimeReversal,
  GapBefore,
  Invalid
};

using Rgb8 = std::array<std::uint8_t, 3>;

struct FlagFamilyStyle {
  FlagFamily family;
  std::string_view label;  // legend text
  std::uint32_t bits;      // QcFlag bits of the family
  Rgb8 colour;
  bool drawn;  // invalid fixes have no position and are never drawn
};

// Every family, in glyph priority order: a fix with several flags is marked in the colour of
// the first family it belongs to (the reason it is excluded wins over the informative flags).
const std::vector<FlagFamilyStyle>& flagFamilyStyles();

const FlagFamilyStyle& flagFamilyStyle(FlagFamily family);

// The family whose colour marks a fix with these flags; nullopt when none applies.
std::optional<FlagFamily> glyphFamily(std::uint32_t flags);

// Number of fixes carrying at least one flag of each family, indexed like flagFamilyStyles().
std::vector<std::size_t> countFlagFamilies(const QcTable& table);

inline std::array<double, 3> toUnitRgb(const Rgb8& c) {
  return {c[0] / 255.0, c[1] / 255.0, c[2] / 255.0};
}

}  // namespace sharksim::render
