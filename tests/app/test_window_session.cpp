// The window's three ways to a new track state run the same way (MainWindowSession.cpp): on a
// worker, behind a progress dialog that can cancel, the old track whole until the new is ready.
#include <QComboBox>
#include <QFile>
#include <QProgressDialog>
#include <QTemporaryDir>
#include <QTextStream>
#include <QTimer>
#include <cmath>
#include <functional>

#include "WindowTestSupport.h"
#include "render/PlaybackScene.h"

namespace sharksim::app::window_test {
namespace {

// Two animals of `fixes` fixes each, 2 s and about 1 m apart, a slow wander.
void writeTwoAnimals(const QString& path, int fixes) {
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::WriteOnly));
  QTextStream out(&file);
  out << "individual,t,x,y\n";
  for (const char* id : {"a", "b"}) {
    double x = 0.0, y = 0.0, heading = 0.0;
    for (int i = 0; i < fixes; ++i) {
      heading += 0.3 * std::sin(0.013 * i) + 0.1 * std::sin(0.17 * i);
      x += std::cos(heading);
      y += std::sin(heading);
      out << id << ',' << 2.0 * i << ',' << x << ',' << y << '\n';
    }
  }
}

// Cancels the progress dialog of the next background task as soon as it exists (it shows
// itself only after 0.4 s), as its Cancel button does.
void cancelTheNextProgressDialog(QWidget* window, bool& seen) {
  auto* timer = new QTimer(qApp);
  QObject::connect(timer, &QTimer::timeout, [window, timer, &seen] {
    auto* progress = window->findChild<QProgressDialog*>();
    if (progress == nullptr) return;
    timer->stop();
    timer->deleteLater();
    seen = true;
    emit progress->canceled();  // what its Cancel button sends
  });
  timer->start(10);
}

TEST_F(MainWindowTest, SwitchingIndividualRunsBehindACancellableProgressDialog) {
  QTemporaryDir dir;
  const QString path = dir.filePath("two_animals.csv");
  writeTwoAnimals(path, 300'000);  // a switch takes 0.7 s on 2 cores
  ASSERT_TRUE(window_->openFile(path, "a")) << window_->lastError().toStdString();
  auto* picker = window_->findChild<QComboBox*>("individualPicker");
  ASSERT_NE(picker, nullptr);

  bool seen = false;
  cancelTheNextProgressDialog(window_.get(), seen);
  EXPECT_FALSE(window_->selectIndividual(1));
  EXPECT_TRUE(seen) << "no progress dialog: the switch ran on the GUI thread";
  EXPECT_EQ(window_->table()->individual, "a");  // cancelled: the old animal stays whole
  EXPECT_EQ(picker->currentIndex(), 0);
  EXPECT_TRUE(window_->lastError().isEmpty()) << window_->lastError().toStdString();

  ASSERT_TRUE(window_->selectIndividual(1));
  EXPECT_EQ(window_->table()->individual, "b");
  EXPECT_EQ(window_->table()->size(), 300'000u);
  EXPECT_EQ(picker->currentIndex(), 1);
  ASSERT_NE(window_->scene(), nullptr);
  EXPECT_FALSE(window_->scene()->empty());
}

}  // namespace
}  // namespace sharksim::app::window_test
