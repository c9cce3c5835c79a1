// "WIDTHxHEIGHT" as every front end reads it (the CLI's --size, the window's --window-size, the
// export dialogs): one rule, one limit (there were three copies with different limits).
#pragma once

#include <optional>
#include <string_view>

namespace sharksim {

// The largest side an image, video or window may have: what OpenGL offscreen buffers take.
inline constexpr int kMaxImageSide_px = 16384;

struct PixelSize {
  int width = 0, height = 0;
};

// Positive whole numbers separated by x or X, spaces allowed around each; nullopt otherwise or
// when a side is over kMaxImageSide_px.
std::optional<PixelSize> parsePixelSize(std::string_view text);

}  // namespace sharksim
