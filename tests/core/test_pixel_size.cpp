// WIDTHxHEIGHT as the CLI, the window's --window-size and the export dialogs read it.
#include <gtest/gtest.h>

#include "core/util/PixelSize.h"

namespace sharksim {
namespace {

TEST(PixelSize, WholePositiveSidesUpToTheLimit) {
  const auto hd = parsePixelSize("1920x1080");
  ASSERT_TRUE(hd);
  EXPECT_EQ(hd->width, 1920);
  EXPECT_EQ(hd->height, 1080);
  const auto spaced = parsePixelSize(" 640 X 480 ");
  ASSERT_TRUE(spaced);
  EXPECT_EQ(spaced->width, 640);
  EXPECT_EQ(spaced->height, 480);
  EXPECT_TRUE(parsePixelSize("16384x1"));
  for (const char* bad : {"", "x", "1920", "1920x", "x1080", "0x10", "10x0", "-5x10", "1.5x10",
                          "16385x10", "10x99999999999", "10x10x10", "axb", "10 10"}) {
    EXPECT_FALSE(parsePixelSize(bad)) << bad;
  }
}

}  // namespace
}  // namespace sharksim
