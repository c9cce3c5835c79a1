// File > Export kinematics: the step dialog offers the command line's default for the track and
// counts its rows; the file is what sharksim-cli kinematics writes; a large export shows a
// progress bar and Cancel leaves nothing behind.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QLineEdit>
#include <QLocale>
#include <QProcess>
#include <QProgressDialog>
#include <QPushButton>
#include <QTemporaryDir>
#include <QTimer>
#include <functional>

#include "Exports.h"
#include "KinematicsStepDialog.h"
#include "TrackSession.h"
#include "WindowTestSupport.h"

namespace sharksim::app {
namespace {

using namespace window_test;

QString rowsText(qulonglong rows) {
  return QString("Writes %1 rows.").arg(QLocale().toString(rows));
}

// Runs `check` on the first visible widget of type W once it appears (a modal dialog's exec or
// a progress dialog), polling the event loop the widget runs in.
template <class W>
void whenShown(const std::function<void(W*)>& check, int period_ms = 50) {
  auto* timer = new QTimer(qApp);
  QObject::connect(timer, &QTimer::timeout, [timer, check] {
    for (QWidget* w : QApplication::topLevelWidgets()) {
      if (auto* found = qobject_cast<W*>(w); found && found->isVisible()) {
        timer->stop();
        timer->deleteLater();
        check(found);
        return;
      }
    }
  });
  timer->start(period_ms);
}

TEST_F(MainWindowTest, TheStepDialogOffersTheTracksDefaultAndCountsRows) {
  ASSERT_TRUE(window_->openFile(kSeals, "EB2011_3000"));
  auto* action = window_->findChild<QAction*>("actionExportKinematics");
  ASSERT_NE(action, nullptr);
  bool seen = false;
  whenShown<KinematicsStepDialog>([&](KinematicsStepDialog* dialog) {
    seen = true;
    // The median fix interval is 1199 s: 100 s, 250,631 rows, as sharksim-cli by default.
    EXPECT_EQ(dialog->stepEdit()->text(), "100");
    EXPECT_EQ(dialog->rows(), 250'631u);
    EXPECT_EQ(dialog->rowsText(), rowsText(250'631));
    EXPECT_TRUE(dialog->acceptable());
    dialog->stepEdit()->setText("3600");
    EXPECT_EQ(dialog->rowsText(), rowsText(6'962));
    EXPECT_TRUE(dialog->acceptable());
    dialog->stepEdit()->setText("0.1");  // the old fixed step: 2.5e8 rows
    EXPECT_FALSE(dialog->acceptable());
    EXPECT_TRUE(dialog->rowsText().contains("over 50 million")) << dialog->rowsText().toStdString();
    dialog->stepEdit()->setText("-1");
    EXPECT_FALSE(dialog->acceptable());
    EXPECT_FALSE(dialog->step_s().has_value());
    dialog->reject();  // no file dialog, nothing written
  });
  action->trigger();
  EXPECT_TRUE(seen) << "no step dialog";
}

TEST_F(MainWindowTest, ExportedKinematicsIsWhatTheCommandLineWrites) {
  ASSERT_TRUE(window_->openFile(kSeals, "EB2011_3002"));
  for (const auto& [step, args] :
       {std::pair{std::optional<double>{}, QStringList{}},
        std::pair{std::optional<double>{3600.0}, QStringList{"--dt", "3600"}}}) {
    const QString gui = outputPath("seal3002_gui_kinematics.csv");
    const QString cli = outputPath("seal3002_cli_kinematics.csv");
    QFile::remove(gui);
    QFile::remove(cli);
    ASSERT_TRUE(window_->exportKinematicsCsv(gui, step)) << window_->lastError().toStdString();
    const int status = QProcess::execute(
        SHARKSIM_CLI,
        QStringList{"kinematics", kSeals, "--individual", "EB2011_3002", "--out", cli} + args);
    ASSERT_EQ(status, 0);
    const QByteArray expected = readAll(cli);
    EXPECT_GT(expected.size(), 500000);
    EXPECT_TRUE(readAll(gui) == expected)
        << "GUI export differs from sharksim-cli " << args.join(' ').toStdString();
    EXPECT_TRUE(expected.startsWith("t_s,marker,"));
    EXPECT_TRUE(expected.left(expected.indexOf('\n')).endsWith(",timestamp,lon,lat"));
  }
  // A step too small is refused in the window's words (it has no --dt), and nothing is written.
  const QString tiny = outputPath("seal3002_tiny.csv");
  QFile::remove(tiny);
  EXPECT_FALSE(window_->exportKinematicsCsv(tiny, 0.1));
  EXPECT_TRUE(window_->lastError().contains("time step of 0.1 s"))
      << window_->lastError().toStdString();
  EXPECT_FALSE(window_->lastError().contains("--dt"));
  EXPECT_FALSE(QFileInfo::exists(tiny));
}

TEST_F(MainWindowTest, ALargeExportShowsProgressAndCancelLeavesNothing) {
  ASSERT_TRUE(window_->openFile(kSeals, "EB2011_3000"));
  QTemporaryDir dir;
  const QString path = dir.filePath("big.csv");
  int value_at_cancel = -1;
  // Every 10 s: 2.5 million rows, about 20 s to write; cancel once the bar has moved.
  whenShown<QProgressDialog>([&](QProgressDialog* progress) {
    QElapsedTimer waited;
    waited.start();
    while (progress->value() <= 0 && waited.elapsed() < 10000) QApplication::processEvents();
    value_at_cancel = progress->value();
    EXPECT_EQ(progress->maximum(), 1000);
    QPushButton* cancel = progress->findChild<QPushButton*>();
    ASSERT_NE(cancel, nullptr);
    cancel->click();  // as the user does
  });
  QElapsedTimer timer;
  timer.start();
  EXPECT_FALSE(window_->exportKinematicsCsv(path, 10.0));
  EXPECT_LT(timer.elapsed(), 15000);  // stopped, not run to the end
  EXPECT_GT(value_at_cancel, 0);
  EXPECT_LT(value_at_cancel, 1000);
  EXPECT_TRUE(window_->lastError().isEmpty()) << window_->lastError().toStdString();
  EXPECT_TRUE(QDir(dir.path()).entryList(QDir::Files).isEmpty());  // no file, no temporary
  // The window is usable again: the next export runs.
  EXPECT_TRUE(window_->exportKinematicsCsv(path, 3600.0));
  EXPECT_TRUE(QFileInfo::exists(path));
}

TEST(KinematicsExport, AStoppedWriterCommitsNothing) {
  const std::unique_ptr<TrackSession> session =
      TrackSession::open((kDataDir + "/sample_leopard_shark_auv.csv").toStdString(), "",
                         AnalysisOptions{}, SimulationOptions{});
  EXPECT_EQ(defaultKinematicsStep_s(*session), 0.2);  // median fix interval 2.7 s
  QTemporaryDir dir;
  const std::string path = dir.filePath("kin.csv").toStdString();
  std::size_t calls = 0;
  EXPECT_FALSE(exportKinematicsCsv(*session, 0.01, path,
                                   [&](std::size_t, std::size_t) { return ++calls < 3; }));
  EXPECT_EQ(calls, 3u);
  EXPECT_TRUE(QDir(dir.path()).entryList(QDir::Files).isEmpty());
  EXPECT_TRUE(exportKinematicsCsv(*session, 0.2, path));
  EXPECT_TRUE(QFileInfo::exists(dir.filePath("kin.csv")));
}

}  // namespace
}  // namespace sharksim::app
