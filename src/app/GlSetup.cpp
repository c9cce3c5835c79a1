#include "GlSetup.h"

#include <QVTKOpenGLStereoWidget.h>
#include <QSurfaceFormat>

#include "render/RenderWindowSetup.h"

namespace sharksim::app {

void setUpOpenGl() {
  render::setUpRenderingDefaults();
  QSurfaceFormat format = QVTKOpenGLStereoWidget::defaultFormat();
  format.setOption(QSurfaceFormat::DeprecatedFunctions);  // no forward-compatible context
  QSurfaceFormat::setDefaultFormat(format);
}

}  // namespace sharksim::app
