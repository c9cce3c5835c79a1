// renderTableToPng: size, content and atomic writing of the PNG, read back pixel by pixel.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "RenderTestSupport.h"
#include "core/track/QcFlags.h"
#include "render/FlagStyle.h"
#include "render/Screenshot.h"
#include "render/TimeColours.h"

namespace sharksim::render {
namespace {

using test::haveDisplay;
using test::loadDataTable;
using test::readPng;
using test::renderOutputPath;

// Sprites and lines are drawn flat (no lighting, no multisampling), so their pixels carry the
// exact colour; a small tolerance absorbs texture-mapped colour interpolation.
constexpr int kTolerance = 6;

SceneOptions geometryOnly() {
  SceneOptions options;
  options.show_title = options.show_legend = options.show_time_bar = false;
  return options;
}
const SceneOptions kGeometryOnly = geometryOnly();

// How many of ten evenly spaced time colours appear on at least `min_pixels` pixels.
int timeColoursPresent(const test::RgbImage& image, std::size_t min_pixels) {
  int present = 0;
  for (int k = 0; k < 10; ++k) {
    present += image.countNear(timeColour(0.05 + 0.1 * k), 8) >= min_pixels;
  }
  return present;
}

std::size_t flagPixels(const test::RgbImage& image, FlagFamily family) {
  return image.countNear(flagFamilyStyle(family).colour, kTolerance);
}

TEST(Screenshot, SampleTrackHasTheRequestedSizeAndIsNotBlank) {
  if (!haveDisplay()) return;
  const QcTable table = loadDataTable("sample_leopard_shark_auv.csv");
  const std::string path = renderOutputPath("sample_640x480.png");
  renderTableToPng(table, "sample_leopard_shark_auv.csv", 640, 480, path);
  const test::RgbImage image = readPng(path);
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 480);
  // A blank or background-only image has a few hundred gradient shades at most.
  EXPECT_GT(image.distinctColours(), 1500u);
  // The legend lists the flag families present, so their colours appear in it too.
  EXPECT_GE(flagPixels(image, FlagFamily::Speed), 20u);
  EXPECT_GE(flagPixels(image, FlagFamily::Duplicate), 20u);
}

TEST(Screenshot, FlaggedFixesAndTheTimeColouredPathAreDrawnInTheScene) {
  if (!haveDisplay()) return;
  const QcTable table = loadDataTable("sample_leopard_shark_auv.csv");
  const std::string path = renderOutputPath("sample_geometry_only.png");
  renderTableToPng(table, "", 640, 480, path, kGeometryOnly);
  const test::RgbImage image = readPng(path);
  // 3 speed outliers and 6 duplicates, as rings a few pixels wide.
  EXPECT_GE(flagPixels(image, FlagFamily::Speed), 15u);
  EXPECT_GE(flagPixels(image, FlagFamily::Duplicate), 15u);
  EXPECT_GE(flagPixels(image, FlagFamily::GapBefore), 5u);  // white; the background never is
  EXPECT_EQ(flagPixels(image, FlagFamily::Spike), 0u);      // the sample has no spikes
  // The path's colour runs from the start of the ramp to its end.
  EXPECT_GE(timeColoursPresent(image, 5), 9);
}

TEST(Screenshot, AnUnflaggedTrackShowsNoFlagColours) {
  if (!haveDisplay()) return;
  QcTable table = loadDataTable("sample_leopard_shark_auv.csv");
  for (std::size_t i = 0; i < table.size(); ++i) {
    table.fixes[i].flags &= kInvalid;  // keep the sample's positions, forget its flags
    table.used[i] = (table.fixes[i].flags & kInvalid) == 0;
  }
  const std::string path = renderOutputPath("sample_unflagged.png");
  renderTableToPng(table, "unflagged", 640, 480, path, kGeometryOnly);
  const test::RgbImage image = readPng(path);
  EXPECT_EQ(flagPixels(image, FlagFamily::Speed), 0u);
  EXPECT_EQ(flagPixels(image, FlagFamily::Duplicate), 0u);
  EXPECT_GE(timeColoursPresent(image, 5), 9);
}

TEST(Screenshot, ATrackWithoutUsedFixesHasNoTimeColouredPath) {
  if (!haveDisplay()) return;
  QcTable table = loadDataTable("sample_leopard_shark_auv.csv");
  for (std::size_t i = 0; i < table.size(); ++i) table.setOverride(i, UseOverride::ForceExclude);
  const std::string path = renderOutputPath("sample_all_excluded.png");
  renderTableToPng(table, "", 640, 480, path, kGeometryOnly);
  EXPECT_LE(timeColoursPresent(readPng(path), 5), 1);
}

TEST(Screenshot, OtherSizesAreExact) {
  if (!haveDisplay()) return;
  const QcTable table = loadDataTable("thesis_appendix_a.csv");
  const std::string path = renderOutputPath("thesis_333x211.png");
  renderTableToPng(table, "thesis", 333, 211, path);
  const test::RgbImage image = readPng(path);
  EXPECT_EQ(image.width, 333);
  EXPECT_EQ(image.height, 211);
}

TEST(Screenshot, AnUnwritablePathThrowsAndLeavesNoFile) {
  if (!haveDisplay()) return;
  const QcTable table = loadDataTable("thesis_appendix_a.csv");
  namespace fs = std::filesystem;
  const fs::path missing_dir = fs::temp_directory_path() / "sharksim-no-such-dir" / "view.png";
  try {
    renderTableToPng(table, "", 64, 48, missing_dir.string());
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing_dir.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(missing_dir.parent_path()));

  // A directory where the file should go: refused, and nothing is left in the parent.
  const fs::path dir = fs::temp_directory_path() / "sharksim-screenshot-test-dir";
  fs::remove_all(dir);
  fs::create_directories(dir / "taken.png");
  EXPECT_THROW(renderTableToPng(table, "", 64, 48, (dir / "taken.png").string()),
               std::runtime_error);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++entries;
  EXPECT_EQ(entries, 1u);
  fs::remove_all(dir);
}

TEST(Screenshot, ANonPositiveSizeIsRejected) {
  const QcTable table = loadDataTable("thesis_appendix_a.csv");
  const std::string path = renderOutputPath("never.png");
  EXPECT_THROW(renderTableToPng(table, "", 0, 480, path), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(Screenshot, BundledDataRendersForALook) {
  if (!haveDisplay()) return;
  struct Case {
    const char* file;
    const char* individual;
    const char* png;
  };
  for (const Case& c :
       {Case{"sample_leopard_shark_auv.csv", "", "look_sample_1280x720.png"},
        Case{"bearded_seal_argos_alaska.csv", "", "look_seal_1280x720.png"},
        Case{"bearded_seal_argos_alaska.csv", "EB2011_3002", "look_seal3_1280x720.png"},
        Case{"thesis_appendix_a.csv", "", "look_thesis_1280x720.png"}}) {
    const QcTable table = loadDataTable(c.file, c.individual);
    const std::string path = renderOutputPath(c.png);
    renderTableToPng(table, std::string(c.file) + (*c.individual ? " - " : "") + c.individual, 1280,
                     720, path);
    EXPECT_GT(readPng(path).distinctColours(), 1000u) << c.file;
  }
}

}  // namespace
}  // namespace sharksim::render
