#include "GlSetup.h"

#include <QVTKOpenGLStereoWidget.h>
#include <vtkOpenGLRenderWindow.h>
#include <QSurfaceFormat>

namespace sharksim::app {

void setUpOpenGl() {
  vtkOpenGLRenderWindow::SetGlobalMaximumNumberOfMultiSamples(0);
  QSurfaceFormat format = QVTKOpenGLStereoWidget::defaultFormat();
  format.setOption(QSurfaceFormat::DeprecatedFunctions);  // no forward-compatible context
  QSurfaceFormat::setDefaultFormat(format);
}

}  // namespace sharksim::app
