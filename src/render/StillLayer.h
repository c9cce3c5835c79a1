// The still part of a frame, drawn once and reused while the camera keeps still (issue 16).
//
// In the whole-track view the camera does not move during playback, and most of what is drawn
// does not change from one frame to the next: the path away from the animal, the fixes'
// glyphs, the land, the graticule. While the camera and the view's size stay as they were,
// the opaque 3D props that were not modified since the previous frame are drawn first and
// their colour and depth kept in a framebuffer of the layer's own; the following frames copy
// that in (one blit) in place of clearing and drawing them, and draw only what changed (the
// shark, the piece of path whose colours follow it, the HUD and every 2D overlay) over it,
// depth-tested against the kept depth, so the picture is the one a whole frame would give.
//
// "Modified" is VTK's modification time of the actor, its property, mapper and input data
// (vtkActor::GetRedrawMTime). What changes a prop's pixels without touching any of them (a
// shader uniform set from outside) must call invalidate(). Translucent props, assemblies and
// 2D props are always drawn; a move of the camera makes the next frame a whole one.
#pragma once

#include <cstddef>
#include <memory>

class vtkRenderer;

namespace sharksim::render {

struct StillLayerStats {
  std::size_t whole_frames = 0;    // drawn whole, nothing kept (the camera moved, or off)
  std::size_t capture_frames = 0;  // drawn whole, the still part kept on the way
  std::size_t reuse_frames = 0;    // the kept part copied in, only the rest drawn
  std::size_t kept_props = 0;      // in the part kept now
  std::size_t drawn_3d_props = 0;  // drawn over the copy in the last reuse frame
};

class StillLayer {
 public:
  StillLayer();
  ~StillLayer();
  StillLayer(const StillLayer&) = delete;
  StillLayer& operator=(const StillLayer&) = delete;

  // Joins `renderer`'s frames (a culler and a prop of its own); null leaves the one it was in.
  void attach(vtkRenderer* renderer);
  // On by default (SHARKSIM_STILL_LAYER=0 in the environment: off); off, every frame is
  // drawn whole.
  void setEnabled(bool enabled);
  bool enabled() const;
  // The next frame is drawn whole.
  void invalidate();
  const StillLayerStats& stats() const;

  struct State;

 private:
  std::shared_ptr<State> state_;
};

}  // namespace sharksim::render
