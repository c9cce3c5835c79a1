// The one frame loop of a video of the playback scene: the window's video export and
// `sharksim-cli video` both step the scene's clock through it, so their files agree frame for
// frame.
#pragma once

#include <cstddef>
#include <functional>

#include "render/OffscreenView.h"
#include "render/PlaybackScene.h"
#include "render/VideoEncoder.h"

namespace sharksim::render {

struct VideoRange {
  double from_s = 0.0, to_s = 0.0;  // clock times
  double fps = 30.0;
  double speed = 1.0;  // clock seconds per video second
};

// round((to - from) / speed * fps), at least 1; 0 when the range is empty or fps or speed is
// not positive.
std::size_t videoFrameCount(const VideoRange& range);

// Encoder options for frames read from `view` at `fps`.
VideoOptions videoOptionsFor(const OffscreenView& view, double fps);

// Renders every frame of `range` in `view` (frame k at from + k * speed / fps, the tail beat
// drawn as playing at `speed`) and hands it to `encoder`, then finishes it. `progress(done,
// total)` after each frame returns false to stop: the encoder is left unfinished, so it removes
// its partial file when destroyed, and this returns false. Throws std::invalid_argument for an
// empty range, what the encoder throws otherwise.
bool writeVideoFrames(PlaybackScene& scene, OffscreenView& view, const VideoRange& range,
                      VideoEncoder& encoder,
                      const std::function<bool(std::size_t, std::size_t)>& progress = {});

}  // namespace sharksim::render
