// The 3D view of the window: a QVTKOpenGLStereoWidget that owns the render window, the
// PlaybackScene drawn in it and the message shown in its place, compiles the scene's shaders
// before the first file (warmUp), turns the user's mouse into the scene's camera moves and reads
// its own frame back. The window decides what the scene shows and when; the view only draws
// and reports what the user did (the signals).
#pragma once

#include <QVTKOpenGLStereoWidget.h>
#include <QImage>
#include <QPoint>
#include <QString>
#include <memory>

class QMimeData;
class QTimer;
class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace sharksim::render {
class PlaybackScene;
struct PlaybackOptions;
class TrackScene;
}  // namespace sharksim::render

namespace sharksim::app {

// The local file a drag carries (its first URL), or empty: what the window and the view accept.
QString droppedLocalFile(const QMimeData* mime);

class PlaybackView : public QVTKOpenGLStereoWidget {
  Q_OBJECT

 public:
  explicit PlaybackView(QWidget* parent = nullptr);
  ~PlaybackView() override;

  render::PlaybackScene& scene() { return *scene_; }
  vtkRenderer* renderer() const { return renderer_; }
  // Draws the current frame now.
  void render();
  // A line of text in place of the scene ("Open a track file ..."), until clearMessage.
  void showMessage(const QString& text);
  void clearMessage();
  // Compiles every shader the scene uses by drawing a tiny track once, out of sight: llvmpipe
  // compiles each on its first use (70 ms for the sample), which would otherwise fall into the
  // first file's load. Skipped when a track is shown or `track_coming` (its first frame compiles
  // them). Either way rendererReady follows.
  void warmUp(const render::PlaybackOptions& options, bool track_coming);
  bool rendererIsReady() const { return warmed_up_; }
  // The current frame, drawn and read back from VTK's framebuffer; null before the view has an
  // OpenGL context. The embedded window's own framebuffer holds what Qt last painted, which lags.
  QImage renderedFrame();
  // The view's size in device pixels, as VTK counts them.
  QSize pixelSize() const;

 signals:
  // The view's OpenGL context exists (its first frame was shown): time to warmUp.
  void contextCreated();
  void rendererReady();
  void fileDropped(const QString& path);
  // The user took the camera (a drag or a map zoom in a view that follows the animal): the
  // window switches to the free camera before VTK moves it.
  void cameraTakenOver();
  // Orbit, zoom or a resize changed the picture: draw the current time again.
  void redrawWanted();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  bool handleDrop(QEvent* event);
  void trackHover(QEvent* event);
  bool moveCamera(QEvent* event);
  void showToolTip();

  std::unique_ptr<render::PlaybackScene> scene_;
  std::unique_ptr<render::TrackScene> placeholder_;
  QString message_;
  vtkGenericOpenGLRenderWindow* render_window_ = nullptr;  // owned by the widget
  vtkRenderer* renderer_ = nullptr;                        // owned by the render window
  bool warmed_up_ = false;
  bool context_announced_ = false;
  QTimer* hover_timer_ = nullptr;
  QPoint hover_pos_;
  QPoint drag_from_;
  bool dragging_ = false;
};

}  // namespace sharksim::app
