// Preferences: the animal (body length and the size class it gives), QC preset and vmax, the
// tail-beat harmonics and the spline. Edits a copy of AppSettings; the window applies it. The
// form itself is ui/SettingsDialog.ui.
#pragma once

#include <QDialog>
#include <memory>

#include "AppSettings.h"

namespace Ui {
class SettingsDialog;
}

namespace sharksim::app {

class SettingsDialog : public QDialog {
  Q_OBJECT

 public:
  SettingsDialog(const AppSettings& settings, QWidget* parent = nullptr);
  ~SettingsDialog() override;
  AppSettings settings() const;

 private:
  void showSizeClass();

  AppSettings settings_;
  std::unique_ptr<Ui::SettingsDialog> ui_;
};

}  // namespace sharksim::app
