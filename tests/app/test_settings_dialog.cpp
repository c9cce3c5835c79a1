// The preferences dialog (ui/SettingsDialog.ui): it shows the settings it was given, hands back
// what the user changed, lists core's QC presets, and names the size class of the body length.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>

#include "SettingsDialog.h"
#include "core/track/QcOptions.h"

namespace sharksim::app {
namespace {

AppSettings someSettings() {
  AppSettings s;
  s.body_length_m = 0.45;
  s.preset = "argos-marine-mammal";
  s.vmax_m_s = 3.5;
  s.speed_filter = "vmask";
  s.harmonics = "C";
  s.spline = "thesis";
  s.camera = "orbit";  // not in the dialog: kept as it came
  return s;
}

template <typename W>
W* field(const SettingsDialog& dialog, const char* name) {
  W* widget = dialog.findChild<W*>(name);
  if (!widget) ADD_FAILURE() << "no " << name << " in the dialog";
  return widget;
}

TEST(SettingsDialog, ShowsTheSettingsItWasGivenAndHandsThemBackUnchanged) {
  const SettingsDialog dialog(someSettings());
  EXPECT_DOUBLE_EQ(field<QDoubleSpinBox>(dialog, "bodyLength")->value(), 0.45);
  EXPECT_EQ(field<QComboBox>(dialog, "preset")->currentText(), "argos-marine-mammal");
  EXPECT_EQ(field<QComboBox>(dialog, "speedFilter")->currentText(), "vmask");
  EXPECT_EQ(field<QComboBox>(dialog, "harmonics")->currentText(), "C");
  EXPECT_EQ(field<QComboBox>(dialog, "spline")->currentText(), "thesis");
  const AppSettings back = dialog.settings();
  EXPECT_DOUBLE_EQ(back.body_length_m, 0.45);
  EXPECT_DOUBLE_EQ(back.vmax_m_s, 3.5);
  EXPECT_EQ(back.preset, "argos-marine-mammal");
  EXPECT_EQ(back.speed_filter, "vmask");
  EXPECT_EQ(back.harmonics, "C");
  EXPECT_EQ(back.spline, "thesis");
  EXPECT_EQ(back.camera, "orbit");
}

TEST(SettingsDialog, HandsBackWhatTheUserChanged) {
  SettingsDialog dialog(someSettings());
  field<QDoubleSpinBox>(dialog, "bodyLength")->setValue(1.1);
  field<QDoubleSpinBox>(dialog, "vmax")->setValue(0.0);  // 0 shows as "preset's"
  field<QComboBox>(dialog, "preset")->setCurrentText("auto");
  field<QComboBox>(dialog, "harmonics")->setCurrentText("A");
  EXPECT_EQ(field<QDoubleSpinBox>(dialog, "vmax")->text(), "preset's");
  const AppSettings back = dialog.settings();
  EXPECT_DOUBLE_EQ(back.body_length_m, 1.1);
  EXPECT_DOUBLE_EQ(back.vmax_m_s, 0.0);
  EXPECT_EQ(back.preset, "auto");
  EXPECT_EQ(back.harmonics, "A");
}

TEST(SettingsDialog, ListsAutoAndEveryCorePreset) {
  const SettingsDialog dialog(someSettings());
  auto* preset = field<QComboBox>(dialog, "preset");
  const std::vector<std::string> names = qcPresetNames();
  ASSERT_EQ(preset->count(), static_cast<int>(names.size()));
  for (int k = 0; k < preset->count(); ++k)
    EXPECT_EQ(preset->itemText(k).toStdString(), names[static_cast<std::size_t>(k)]);
  EXPECT_EQ(preset->itemText(0), "auto");
}

TEST(SettingsDialog, NamesTheSizeClassAndItsTailBeatRangeAsTheLengthChanges) {
  SettingsDialog dialog(someSettings());
  auto* size_class = field<QLabel>(dialog, "sizeClass");
  EXPECT_EQ(size_class->text(), "small (30-60 cm): tail beat 1.25-2.25 Hz");  // Table 4.1
  field<QDoubleSpinBox>(dialog, "bodyLength")->setValue(0.75);
  EXPECT_EQ(size_class->text(), "medium (61-90 cm): tail beat 1-1.75 Hz");
  field<QDoubleSpinBox>(dialog, "bodyLength")->setValue(1.2);
  EXPECT_EQ(size_class->text(), "large (91-121 cm): tail beat 0.75-1.2 Hz");
}

TEST(SettingsDialog, OkAcceptsAndCancelRejects) {
  SettingsDialog dialog(someSettings());
  auto* buttons = field<QDialogButtonBox>(dialog, "buttons");
  buttons->button(QDialogButtonBox::Ok)->click();
  EXPECT_EQ(dialog.result(), QDialog::Accepted);
  buttons->button(QDialogButtonBox::Cancel)->click();
  EXPECT_EQ(dialog.result(), QDialog::Rejected);
}

}  // namespace
}  // namespace sharksim::app
