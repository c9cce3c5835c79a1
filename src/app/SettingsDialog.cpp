#include "SettingsDialog.h"

#include "core/shark/Locomotion.h"
#include "ui_SettingsDialog.h"

namespace sharksim::app {

SettingsDialog::SettingsDialog(const AppSettings& settings, QWidget* parent)
    : QDialog(parent), settings_(settings), ui_(std::make_unique<Ui::SettingsDialog>()) {
  ui_->setupUi(this);
  ui_->preset->addItems(AppSettings::presetNames());  // core's list, not a copy in the .ui
  ui_->bodyLength->setValue(settings.body_length_m);
  ui_->vmax->setValue(settings.vmax_m_s);
  ui_->preset->setCurrentText(settings.preset);
  ui_->speedFilter->setCurrentText(settings.speed_filter);
  ui_->harmonics->setCurrentText(settings.harmonics);
  ui_->spline->setCurrentText(settings.spline);
  connect(ui_->bodyLength, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this] { showSizeClass(); });
  showSizeClass();
}

SettingsDialog::~SettingsDialog() = default;

void SettingsDialog::showSizeClass() {
  static const char* const names[] = {"small (30-60 cm)", "medium (61-90 cm)", "large (91-121 cm)"};
  const SizeClass size = sizeClassForLength(ui_->bodyLength->value());
  const TailBeatRange range = tailBeatRange(size);
  ui_->sizeClass->setText(tr("%1: tail beat %2-%3 Hz")
                              .arg(names[static_cast<int>(size)])
                              .arg(range.f_min_hz)
                              .arg(range.f_max_hz));
}

AppSettings SettingsDialog::settings() const {
  AppSettings s = settings_;
  s.body_length_m = ui_->bodyLength->value();
  s.preset = ui_->preset->currentText();
  s.vmax_m_s = ui_->vmax->value();
  s.speed_filter = ui_->speedFilter->currentText();
  s.harmonics = ui_->harmonics->currentText();
  s.spline = ui_->spline->currentText();
  return s;
}

}  // namespace sharksim::app
