#include "render/FlagStyle.h"

#include <stdexcept>

#include "core/track/QcFlags.h"

namespace sharksim::render {

const std::vector<FlagFamilyStyle>& flagFamilyStyles() {
  // Colours from the Tableau/Okabe-Ito families, avoiding viridis' purple-teal-yellow range.
  // Gaps are routine in Argos data (hundreds per seal): white with the dark outline every
  // flagged disc has, so they show without drowning the path.
  static const std::vector<FlagFamilyStyle> styles{
      {FlagFamily::Speed, "speed", kSpeed, {214, 39, 40}, true},
      {FlagFamily::Spike, "spike", kSpike, {255, 127, 14}, true},
      {FlagFamily::IsolatedDetection,
       "isolated detection",
       kIsolatedDetection,
       {44, 160, 44},
       true},
      {FlagFamily::MovebankMark,
       "Movebank mark",
       kNotVisible | kMarkedOutlier,
       {140, 86, 75},
       true},
      {FlagFamily::Duplicate, "duplicate", kExactDuplicate | kDuplicateTime, {227, 60, 200}, true},
      {FlagFamily::TimeReversal, "time reversal", kTimeReversal, {0, 170, 240}, true},
      {FlagFamily::GapBefore, "gap before", kGapBefore, {255, 255, 255}, true},
      {FlagFamily::Invalid, "invalid (not drawn)", kInvalid, {127, 127, 127}, false},
  };
  return styles;
}

const FlagFamilyStyle& flagFamilyStyle(FlagFamily family) {
  for (const auto& style : flagFamilyStyles()) {
    if (style.family == family) return style;
  }
  throw std::logic_error("flagFamilyStyle: unknown family");
}

std::optional<FlagFamily> glyphFamily(std::uint32_t flags) {
  if (flags & kInvalid) return FlagFamily::Invalid;  // no position: nothing to mark
  for (const auto& style : flagFamilyStyles()) {
    if (flags & style.bits) return style.family;
  }
  return std::nullopt;
}

std::vector<std::size_t> countFlagFamilies(const QcTable& table) {
  const auto& styles = flagFamilyStyles();
  std::vector<std::size_t> counts(styles.size(), 0);
  for (const Fix& fix : table.fixes) {
    if (fix.flags == 0) continue;
    for (std::size_t k = 0; k < styles.size(); ++k) {
      if (fix.flags & styles[k].bits) ++counts[k];
    }
  }
  return counts;
}

}  // namespace sharksim::render
