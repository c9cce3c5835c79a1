#include "KinematicsStepDialog.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <cmath>

#include "core/sim/KinematicsTimes.h"
#include "render/TimeColours.h"

namespace sharksim::app {
namespace {

// Seconds as typed on the command line: "0.1", "200", "1e-3"; no thousands separators.
QString secondsText(double s) {
  return QString::number(s, 'g', 12);
}

// "20.0 min", "290.1 days": in the unit the time axes use for this length.
QString durationText(double s) {
  const render::TimeAxis axis = render::chooseTimeAxis(s);
  return QString("%1 %2")
      .arg(s / axis.seconds_per_unit, 0, 'f', 1)
      .arg(QString::fromStdString(axis.unit));
}

}  // namespace

KinematicsStepDialog::KinematicsStepDialog(double from_s, double to_s, double median_interval_s,
                                           double default_dt_s, QWidget* parent)
    : QDialog(parent), from_s_(from_s), to_s_(to_s) {
  setWindowTitle(tr("Export kinematics"));
  auto* form = new QFormLayout(this);
  step_ = new QLineEdit(secondsText(default_dt_s), this);
  step_->setObjectName("kinematicsStep");
  const QLocale locale;
  step_->setToolTip(
      tr("Seconds between rows, as sharksim-cli kinematics --dt. The default is a tenth of the "
         "median fix interval rounded down to 1, 2 or 5 x 10^k s, raised so the track has at "
         "most %1 rows.")
          .arg(locale.toString(static_cast<qulonglong>(kDefaultKinematicsMaxRows))));
  form->addRow(tr("Time step (s)"), step_);
  // The rule in words; "raised" only when the row bound, not the interval, set the step.
  QString rule = tr("The track lasts %1; its fixes are a median %2 apart. Offered: a tenth of "
                    "that, rounded down to 1, 2 or 5 times a power of ten")
                     .arg(durationText(to_s - from_s), durationText(median_interval_s));
  if (default_dt_s > median_interval_s / 10.0 * (1.0 + 1e-9)) {
    rule += tr(", raised to keep within %1 rows")
                .arg(locale.toString(static_cast<qulonglong>(kDefaultKinematicsMaxRows)));
  }
  auto* note = new QLabel(rule + ".", this);
  note->setWordWrap(true);
  form->addRow(note);
  rows_ = new QLabel(this);
  rows_->setObjectName("kinematicsRows");
  form->addRow(rows_);
  buttons_ = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  form->addRow(buttons_);
  connect(buttons_, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(step_, &QLineEdit::textChanged, this, [this] { update(); });
  setMinimumWidth(440);
  update();
}

std::optional<double> KinematicsStepDialog::step_s() const {
  bool ok = false;
  const double s = step_->text().trimmed().toDouble(&ok);  // C locale, as the command line
  if (!ok || !std::isfinite(s) || !(s > 0.0)) return std::nullopt;
  return s;
}

std::size_t KinematicsStepDialog::rows() const {
  const std::optional<double> s = step_s();
  return s ? regularRowCount(from_s_, to_s_, *s) : 0;
}

bool KinematicsStepDialog::acceptable() const {
  return buttons_->button(QDialogButtonBox::Ok)->isEnabled();
}

QString KinematicsStepDialog::rowsText() const {
  return rows_->text();
}

void KinematicsStepDialog::update() {
  const QLocale locale;
  const std::size_t n = rows();
  bool ok = false;
  if (!step_s()) {
    rows_->setText(tr("The step must be a positive number of seconds."));
  } else if (n > kMaxKinematicsRows) {
    rows_->setText(tr("%1 rows: over 50 million; choose a larger step.")
                       .arg(locale.toString(static_cast<qulonglong>(n))));
  } else {
    rows_->setText(tr("Writes %1 rows.").arg(locale.toString(static_cast<qulonglong>(n))));
    ok = true;
  }
  buttons_->button(QDialogButtonBox::Ok)->setEnabled(ok);
}

}  // namespace sharksim::app
