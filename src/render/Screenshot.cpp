#include "render/Screenshot.h"

#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "core/util/AtomicFile.h"
#include "render/OffscreenView.h"
#include "render/TrackScene.h"

namespace sharksim::render {

void renderTableToPng(const QcTable& table, const std::string& title, int width, int height,
                      const std::string& png_path, const SceneOptions& options) {
  if (width <= 0 || height <= 0) {
    throw std::invalid_argument("screenshot size must be positive, got " + std::to_string(width) +
                                "x" + std::to_string(height));
  }
  // Open the output before rendering: a bad path fails fast, and AtomicFile removes its
  // temporary file on every early exit.
  AtomicFile output(png_path);
  OffscreenView view(width, height);
  TrackScene scene;
  scene.build(table, view.renderer(), title, options);
  view.render();
  std::vector<std::uint8_t> rgb;
  view.readRgb(rgb);
  encodePng(rgb, width, height, output.stream(), png_path);
  output.commit();
}

}  // namespace sharksim::render
