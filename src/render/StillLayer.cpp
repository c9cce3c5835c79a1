#include "render/StillLayer.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCuller.h>
#include <vtkCullerCollection.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkProp.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTimeStamp.h>

namespace sharksim::render {
namespace {

// The OpenGL 3.0 names used here, without a loader's header (as FixGlyphs).
constexpr unsigned kGlDrawFramebufferBinding = 0x8CA6;
constexpr unsigned kGlReadFramebuffer = 0x8CA8;
constexpr unsigned kGlDrawFramebuffer = 0x8CA9;
constexpr unsigned kGlColorBufferBit = 0x4000;
constexpr unsigned kGlDepthBufferBit = 0x0100;
constexpr unsigned kGlNearest = 0x2600;
constexpr unsigned kGlDepthTest = 0x0B71;

// A prop drawn whole this many frames in a row without a change joins the kept part (the next
// frame is a capture): the piece of path the animal has left, the glyphs after a seek.
constexpr int kJoinAfterFrames = 8;

enum class FrameKind { Whole, Capture, Reuse };

// What the kept pixels depend on besides the props themselves.
struct ViewKey {
  std::array<double, 32> matrices{};  // view, then projection
  std::array<int, 4> viewport{};      // width, height, x, y in the window
  std::array<double, 7> background{};
  bool operator==(const ViewKey& o) const {
    return matrices == o.matrices && viewport == o.viewport && background == o.background;
  }
};

ViewKey viewKeyOf(vtkRenderer* renderer) {
  ViewKey key;
  vtkCamera* camera = renderer->GetActiveCamera();
  const vtkMatrix4x4* view = camera->GetViewTransformMatrix();
  std::copy(view->GetData(), view->GetData() + 16, key.matrices.begin());
  // The camera's own matrix (the overload taking a renderer returns a new one to delete).
  const vtkMatrix4x4* projection =
      camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1.0, 1.0);
  std::copy(projection->GetData(), projection->GetData() + 16, key.matrices.begin() + 16);
  renderer->GetTiledSizeAndOrigin(&key.viewport[0], &key.viewport[1], &key.viewport[2],
                                  &key.viewport[3]);
  const double* b1 = renderer->GetBackground();
  const double* b2 = renderer->GetBackground2();
  key.background = {
      b1[0], b1[1], b1[2], b2[0], b2[1], b2[2], renderer->GetGradientBackground() ? 1.0 : 0.0};
  return key;
}

// Kept: opaque actors whose pixels change only with their modification times (a level-of-
// detail actor chooses by the time it was given, not by them).
bool keepable(vtkProp* prop) {
  auto* actor = vtkActor::SafeDownCast(prop);
  return actor != nullptr && actor->GetMapper() != nullptr && !actor->IsA("vtkLODActor") &&
         !actor->HasTranslucentPolygonalGeometry();
}

double totalTime(vtkProp** list, int count, int initialized) {
  if (!initialized) return count;
  double total = 0.0;
  for (int i = 0; i < count; ++i) total += list[i]->GetRenderTimeMultiplier();
  return total;
}

}  // namespace

struct StillLayer::State {
  vtkRenderer* renderer = nullptr;
  vtkProp* marker = nullptr;
  bool enabled = true;
  StillLayerStats stats;
  FrameKind kind = FrameKind::Whole;
  bool erase_switched_off = false;  // by a reuse frame, until its copy is drawn
  std::optional<ViewKey> previous_view;
  vtkTimeStamp previous_frame;  // when the previous frame was culled
  // Valid only while every frame since its capture had the capture's view: a frame with
  // another one forgets it.
  bool kept_valid = false;
  vtkTimeStamp kept_at;
  std::vector<vtkProp*> kept;                          // sorted; compared, never dereferenced
  std::unordered_map<vtkProp*, int> unchanged_frames;  // of keepable props drawn whole
  vtkSmartPointer<vtkOpenGLFramebufferObject> fbo;
  // Each frame's scratch, kept to spare the per-frame allocations.
  std::vector<char> roles;
  std::vector<vtkProp*> order;

  void forget() {
    kept_valid = false;
    kept.clear();
    unchanged_frames.clear();
    stats.kept_props = 0;
  }
  void restoreErase() {
    if (erase_switched_off && renderer) renderer->SetErase(1);
    erase_switched_off = false;
  }
  double cull(vtkRenderer* ren, vtkProp** list, int& count, int initialized);
  void draw(vtkRenderer* ren);
  void release(vtkWindow* window);
};

namespace {

// Sorts each frame's props into kept and drawn (AllocateTime calls it after the frustum
// culler, on the visible props).
class StillLayerCuller : public vtkCuller {
 public:
  static StillLayerCuller* New();
  vtkTypeMacro(StillLayerCuller, vtkCuller);
  double Cull(vtkRenderer* ren, vtkProp** list, int& count, int& initialized) override {
    if (auto state = state_.lock()) return state->cull(ren, list, count, initialized);
    return totalTime(list, count, initialized);
  }
  std::weak_ptr<StillLayer::State> state_;
};
vtkStandardNewMacro(StillLayerCuller);

// Stands in the opaque pass where the kept part is copied out (capture: after the still props)
// or in (reuse: first).
class StillLayerMarker : public vtkProp {
 public:
  static StillLayerMarker* New();
  vtkTypeMacro(StillLayerMarker, vtkProp);
  int RenderOpaqueGeometry(vtkViewport* viewport) override {
    if (auto state = state_.lock()) state->draw(vtkRenderer::SafeDownCast(viewport));
    return 0;
  }
  void ReleaseGraphicsResources(vtkWindow* window) override {
    if (auto state = state_.lock()) state->release(window);
  }
  std::weak_ptr<StillLayer::State> state_;
};
vtkStandardNewMacro(StillLayerMarker);

// The frame goes to the window's own render framebuffer, whose formats the kept one copies
// (a blit of depth needs equal formats): not during picking, stereo or tiled images.
bool copyable(vtkRenderer* ren) {
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  if (window == nullptr || ren->GetSelector() != nullptr || window->GetStereoRender()) return false;
  const int* tile_scale = window->GetTileScale();
  const double* tile = window->GetTileViewport();
  if (tile_scale[0] != 1 || tile_scale[1] != 1 || tile[0] != 0.0 || tile[1] != 0.0 ||
      tile[2] != 1.0 || tile[3] != 1.0) {
    return false;
  }
  vtkOpenGLFramebufferObject* target = window->GetRenderFramebuffer();
  int bound = -1;
  window->GetState()->vtkglGetIntegerv(kGlDrawFramebufferBinding, &bound);
  return target != nullptr && target->GetFBOIndex() != 0 &&
         static_cast<unsigned>(bound) == target->GetFBOIndex();
}

}  // namespace

double StillLayer::State::cull(vtkRenderer* ren, vtkProp** list, int& count, int initialized) {
  restoreErase();
  kind = FrameKind::Whole;
  const ViewKey view = viewKeyOf(ren);
  const bool camera_still = previous_view && *previous_view == view;
  previous_view = view;
  const vtkMTimeType previous_frame_time = previous_frame.GetMTime();
  previous_frame.Modified();
  const bool marker_culled = std::find(list, list + count, marker) == list + count;
  if (!enabled || !camera_still || marker_culled || !copyable(ren)) {
    forget();
    ++stats.whole_frames;
    return totalTime(list, count, initialized);
  }
  // What each prop is this frame: kept (in the copy), still (unchanged since the previous
  // frame) or drawn (changed, not keepable, or the marker).
  enum Role : char { kDrawn, kStill, kKept };
  bool reuse = kept_valid;
  bool join = false;
  std::size_t kept_seen = 0;
  roles.assign(static_cast<std::size_t>(count), kDrawn);
  for (int i = 0; i < count; ++i) {
    vtkProp* prop = list[i];
    if (prop == marker || !keepable(prop)) continue;
    const vtkMTimeType mtime = prop->GetRedrawMTime();
    const bool unchanged = mtime <= previous_frame_time;
    roles[i] = unchanged ? kStill : kDrawn;
    if (!reuse) continue;
    if (std::binary_search(kept.begin(), kept.end(), prop)) {
      // Unchanged since the capture is unchanged since the previous frame too: kept is still.
      if (mtime > kept_at.GetMTime())
        reuse = false;
      else
        roles[i] = kKept;
      ++kept_seen;
    } else {
      int& frames = unchanged_frames[prop];
      frames = unchanged ? frames + 1 : 0;
      join = join || frames >= kJoinAfterFrames;
    }
  }
  if (kept_seen != kept.size()) reuse = false;  // a kept prop was hidden or removed
  order.clear();
  if (reuse && !join) {
    // [marker, what is drawn]: the kept props are the copy.
    order.push_back(marker);
    for (int i = 0; i < count; ++i) {
      if (list[i] != marker && roles[i] != kKept) order.push_back(list[i]);
    }
    stats.drawn_3d_props = static_cast<std::size_t>(
        std::count_if(order.begin(), order.end(), [](vtkProp* p) { return p->IsA("vtkProp3D"); }));
    std::copy(order.begin(), order.end(), list);
    count = static_cast<int>(order.size());
    // The copy replaces the clear (and its gradient quad); draw() switches it back on.
    if (ren->GetErase()) {
      ren->SetErase(0);
      erase_switched_off = true;
    }
    kind = FrameKind::Reuse;
    ++stats.reuse_frames;
    return totalTime(list, count, initialized);
  }
  // [still props, marker, the rest], each in its own order, so the still part's pixels are
  // those a reuse frame copies in before drawing the rest. (A kept prop that did not change is
  // still.)
  forget();
  for (int i = 0; i < count; ++i) {
    if (list[i] != marker && roles[i] != kDrawn) order.push_back(list[i]);
  }
  if (order.empty()) {
    ++stats.whole_frames;
    return totalTime(list, count, initialized);
  }
  kept.assign(order.begin(), order.end());
  std::sort(kept.begin(), kept.end());
  order.push_back(marker);
  for (int i = 0; i < count; ++i) {
    if (list[i] != marker && roles[i] == kDrawn) order.push_back(list[i]);
  }
  std::copy(order.begin(), order.end(), list);
  kept_at.Modified();
  kind = FrameKind::Capture;
  ++stats.capture_frames;
  return totalTime(list, count, initialized);
}

void StillLayer::State::draw(vtkRenderer* ren) {
  if (kind == FrameKind::Whole || ren == nullptr || ren->GetSelector() != nullptr) return;
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(ren->GetRenderWindow());
  vtkOpenGLState* gl = window->GetState();
  int width = 0, height = 0, x = 0, y = 0;
  ren->GetTiledSizeAndOrigin(&width, &height, &x, &y);
  const int extent[4] = {x, x + width, y, y + height};
  vtkOpenGLFramebufferObject* target = window->GetRenderFramebuffer();
  gl->PushFramebufferBindings();
  gl->vtkglDepthMask(true);
  gl->vtkglColorMask(true, true, true, true);
  if (kind == FrameKind::Capture) {
    // The same size, samples and formats as the frame's own buffers (a blit of depth needs
    // equal formats).
    const int* size = target->GetLastSize();
    if (!fbo || fbo->GetContext() != window ||
        fbo->GetMultiSamples() != target->GetMultiSamples()) {
      if (fbo) fbo->ReleaseGraphicsResources(window);
      fbo = vtkSmartPointer<vtkOpenGLFramebufferObject>::New();
      fbo->SetContext(window);
      fbo->PopulateFramebuffer(size[0], size[1], true, 1, VTK_UNSIGNED_CHAR, true, 32,
                               target->GetMultiSamples(), window->GetStencilCapable() != 0);
    } else if (fbo->GetLastSize()[0] != size[0] || fbo->GetLastSize()[1] != size[1]) {
      fbo->Resize(size[0], size[1]);
    }
    gl->vtkBindFramebuffer(kGlReadFramebuffer, target);
    gl->vtkBindFramebuffer(kGlDrawFramebuffer, fbo);
    vtkOpenGLFramebufferObject::Blit(extent, extent, kGlColorBufferBit | kGlDepthBufferBit,
                                     kGlNearest);
    kept_valid = true;
    stats.kept_props = kept.size();
  } else {
    gl->vtkBindFramebuffer(kGlReadFramebuffer, fbo);
    gl->vtkBindFramebuffer(kGlDrawFramebuffer, target);
    vtkOpenGLFramebufferObject::Blit(extent, extent, kGlColorBufferBit | kGlDepthBufferBit,
                                     kGlNearest);
    restoreErase();
    // What the skipped clear leaves behind for the props after it (vtkOpenGLRenderer::Clear):
    // without it the depth test stays as the last frame's 2D overlays left it, off.
    gl->vtkglEnable(kGlDepthTest);
  }
  gl->PopFramebufferBindings();
}

void StillLayer::State::release(vtkWindow* window) {
  if (fbo) fbo->ReleaseGraphicsResources(window);
  fbo = nullptr;
  forget();
  previous_view.reset();
}

StillLayer::StillLayer() : state_(std::make_shared<State>()) {
  // A way round a driver whose blits misbehave, without a rebuild (docs/render.md).
  const char* setting = std::getenv("SHARKSIM_STILL_LAYER");
  state_->enabled = setting == nullptr || std::string(setting) != "0";
}

StillLayer::~StillLayer() {
  attach(nullptr);
}

void StillLayer::attach(vtkRenderer* renderer) {
  State& s = *state_;
  if (s.renderer == renderer) return;
  if (s.renderer) {
    s.restoreErase();
    vtkCullerCollection* cullers = s.renderer->GetCullers();
    for (int i = cullers->GetNumberOfItems() - 1; i >= 0; --i) {
      auto* culler = StillLayerCuller::SafeDownCast(cullers->GetItemAsObject(i));
      if (culler && culler->state_.lock() == state_) s.renderer->RemoveCuller(culler);
    }
    // Removing the prop releases its framebuffer (ReleaseGraphicsResources).
    s.renderer->RemoveViewProp(s.marker);
    s.marker = nullptr;
    s.forget();
    s.fbo = nullptr;
  }
  s.renderer = renderer;
  s.previous_view.reset();
  if (!renderer) return;
  vtkNew<StillLayerCuller> culler;
  culler->state_ = state_;
  renderer->AddCuller(culler);
  vtkNew<StillLayerMarker> marker;
  marker->state_ = state_;
  renderer->AddViewProp(marker);
  s.marker = marker;
}

void StillLayer::setEnabled(bool enabled) {
  state_->enabled = enabled;
  if (!enabled) state_->forget();
}

bool StillLayer::enabled() const {
  return state_->enabled;
}

void StillLayer::invalidate() {
  state_->forget();
  state_->previous_view.reset();
}

const StillLayerStats& StillLayer::stats() const {
  return state_->stats;
}

}  // namespace sharksim::render
