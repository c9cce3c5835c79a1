// File > Export kinematics asks for the time step here: prefilled with the command line's
// default for the track (defaultKinematicsStep_s), editable, and showing how many rows the step
// gives before anything is written; a step over the row limit cannot be accepted.
#pragma once

#include <QDialog>
#include <cstddef>
#include <optional>

class QDialogButtonBox;
class QLabel;
class QLineEdit;

namespace sharksim::app {

class KinematicsStepDialog : public QDialog {
  Q_OBJECT

 public:
  // The path's time range, the table's median fix interval (for the explanation) and the step
  // to offer.
  KinematicsStepDialog(double from_s, double to_s, double median_interval_s, double default_dt_s,
                       QWidget* parent = nullptr);

  // The step typed, when it is a positive number of seconds.
  std::optional<double> step_s() const;
  // Rows the typed step gives (0 when it is not a step), and the sentence that says so.
  std::size_t rows() const;
  QString rowsText() const;
  QLineEdit* stepEdit() const { return step_; }
  bool acceptable() const;  // the OK button is enabled

 private:
  void update();

  double from_s_ = 0.0, to_s_ = 0.0;
  QLineEdit* step_ = nullptr;
  QLabel* rows_ = nullptr;
  QDialogButtonBox* buttons_ = nullptr;
};

}  // namespace sharksim::app
