#include "ImageBaseline.h"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "render/OffscreenView.h"

namespace sharksim::render::test {
namespace {

std::vector<std::uint8_t> flatten(const RgbImage& image) {
  std::vector<std::uint8_t> rgb;
  rgb.reserve(image.pixels.size() * 3);
  for (const Rgb8& p : image.pixels) rgb.insert(rgb.end(), p.begin(), p.end());
  return rgb;
}

}  // namespace

::testing::AssertionResult matchesBaseline(const RgbImage& actual, const std::string& baseline_name,
                                           const ImageTolerance& tolerance) {
  const std::string baseline_path =
      std::string(SHARKSIM_BASELINE_DIR) + "/" + baseline_name + ".png";
  const char* update = std::getenv("SHARKSIM_UPDATE_BASELINES");
  if (update && std::string(update) == "1") {
    writeRgbPng(flatten(actual), actual.width, actual.height, baseline_path);
    return ::testing::AssertionSuccess() << "wrote baseline " << baseline_path;
  }
  const std::string actual_path = renderOutputPath(baseline_name + ".actual.png");
  writeRgbPng(flatten(actual), actual.width, actual.height, actual_path);
  if (!std::filesystem::exists(baseline_path)) {
    return ::testing::AssertionFailure()
           << "no baseline " << baseline_path << "; the actual image is " << actual_path
           << " (look at it, then run with SHARKSIM_UPDATE_BASELINES=1 to accept it)";
  }
  const RgbImage baseline = readPng(baseline_path);
  if (baseline.width != actual.width || baseline.height != actual.height) {
    return ::testing::AssertionFailure()
           << baseline_name << ": size " << actual.width << "x" << actual.height
           << " but the baseline is " << baseline.width << "x" << baseline.height;
  }
  std::size_t differing = 0;
  int worst = 0;
  RgbImage diff = actual;
  for (std::size_t i = 0; i < actual.pixels.size(); ++i) {
    int d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(int(actual.pixels[i][c]) - int(baseline.pixels[i][c])));
    worst = std::max(worst, d);
    const bool bad = d > tolerance.channel;
    differing += bad;
    diff.pixels[i] = bad ? Rgb8{255, 0, 255}
                         : Rgb8{std::uint8_t(baseline.pixels[i][0] / 3 + 170),
                                std::uint8_t(baseline.pixels[i][1] / 3 + 170),
                                std::uint8_t(baseline.pixels[i][2] / 3 + 170)};
  }
  const double fraction =
      static_cast<double>(differing) / static_cast<double>(actual.pixels.size());
  if (fraction <= tolerance.pixel_fraction) return ::testing::AssertionSuccess();
  const std::string diff_path = renderOutputPath(baseline_name + ".diff.png");
  writeRgbPng(flatten(diff), diff.width, diff.height, diff_path);
  std::ostringstream message;
  message << baseline_name << ": " << differing << " pixels (" << 100.0 * fraction
          << "%) differ by more than " << tolerance.channel << " (tolerance '" << tolerance.name
          << "' allows " << 100.0 * tolerance.pixel_fraction << "%; worst channel difference "
          << worst << "). Actual: " << actual_path << ", difference: " << diff_path;
  return ::testing::AssertionFailure() << message.str();
}

}  // namespace sharksim::render::test
