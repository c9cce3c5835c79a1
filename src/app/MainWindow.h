// The main window: the 3D view of one track, its QC table in a dock, the individual picker.
// Thin: loading and analysis are the core's, drawing is the render library's.
#pragma once

#include <QMainWindow>
#include <QSize>
#include <QString>
#include <QStringList>
#include <memory>

#include "core/track/QcTable.h"

class QComboBox;
class QVTKOpenGLNativeWidget;
class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace Ui {
class MainWindow;
}

namespace sharksim::render {
class TrackScene;
}

namespace sharksim::app {

class QcTableModel;
class RecentFiles;
struct TrackSession;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // What File > Open, Open Recent, drag and drop and the command line all call. On failure the
  // window keeps the track it had, reports the error and returns false.
  bool openFile(const QString& path, const QString& individual = QString());
  // Re-analyses the file for another individual (index into individuals()).
  bool selectIndividual(int index);
  // The `sharksim-cli qc` CSV of the shown individual, written atomically.
  bool exportQcCsv(const QString& path);
  // The 3D scene rendered offscreen to PNG; an empty size means the view's size in pixels.
  bool saveScreenshot(const QString& path, QSize size = QSize());

  // Off in tests and batch screenshots: errors go to lastError() and errorOccurred() only.
  void setDialogsEnabled(bool enabled) { dialogs_enabled_ = enabled; }
  QString lastError() const { return last_error_; }

  const QcTableModel* qcModel() const { return model_; }
  QcTableModel* qcModel() { return model_; }
  const QcTable* table() const;  // nullptr before the first successful open
  QStringList individuals() const;
  QVTKOpenGLNativeWidget* trackView() const;
  vtkRenderer* renderer() const;

 signals:
  void trackLoaded(const QString& path);
  void errorOccurred(const QString& message);

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void connectActions();
  void reportError(const QString& action, const QString& message);
  void showSession();  // model, scene, picker and title from session_
  void showTable();    // model and scene only (after picking another individual)
  void focusSelectedFix();
  void rebuildRecentMenu();
  void render();

  std::unique_ptr<Ui::MainWindow> ui_;
  std::unique_ptr<TrackSession> session_;
  std::unique_ptr<render::TrackScene> scene_;
  std::unique_ptr<RecentFiles> recent_;
  QcTableModel* model_ = nullptr;
  QComboBox* individual_picker_ = nullptr;
  vtkGenericOpenGLRenderWindow* render_window_ = nullptr;  // owned by the view
  vtkRenderer* renderer_ = nullptr;                        // owned by the render window
  bool dialogs_enabled_ = true;
  bool camera_fitted_ = false;  // the camera is still where resetCamera() put it
  QString last_error_;
};

}  // namespace sharksim::app
