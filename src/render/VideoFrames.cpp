#include "render/VideoFrames.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace sharksim::render {

std::size_t videoFrameCount(const VideoRange& range) {
  if (!(range.to_s > range.from_s) || !(range.fps > 0) || !(range.speed > 0)) return 0;
  return static_cast<std::size_t>(
      std::max(1.0, std::round((range.to_s - range.from_s) / range.speed * range.fps)));
}

VideoOptions videoOptionsFor(const OffscreenView& view, double fps) {
  VideoOptions options;
  options.width = view.width();
  options.height = view.height();
  options.fps = fps;
  return options;
}

bool writeVideoFrames(PlaybackScene& scene, OffscreenView& view, const VideoRange& range,
                      VideoEncoder& encoder,
                      const std::function<bool(std::size_t, std::size_t)>& progress) {
  const std::size_t frames = videoFrameCount(range);
  if (frames == 0) throw std::invalid_argument("the video's end must be after its start");
  std::vector<std::uint8_t> rgb;
  const double wall_dt = 1.0 / range.fps;
  scene.setPlaybackRate(range.speed);  // a fast video's tail beat is drawn slowed too
  for (std::size_t k = 0; k < frames; ++k) {
    const double t = std::min(range.to_s, range.from_s + double(k) * range.speed * wall_dt);
    scene.setTime(t, k == 0 ? 0.0 : wall_dt);
    view.render();
    view.readRgb(rgb);
    encoder.addFrame(rgb.data());
    if (progress && !progress(k + 1, frames)) return false;
  }
  encoder.finish();
  return true;
}

}  // namespace sharksim::render
