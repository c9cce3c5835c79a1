// sharksim: the desktop application. Command line: sharksim [FILE] [--individual ID]
// [--screenshot PATH] [--version] [--help].
#include <QApplication>
#include <QBuffer>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QIcon>
#include <QImage>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "AtomicSave.h"
#include "DialogInput.h"
#include "GlSetup.h"
#include "MainWindow.h"
#include "PlaybackBar.h"
#include "core/Version.h"
#include "render/RenderDisplay.h"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitInternal = 1;
constexpr int kExitBadInput = 2;

struct Options {
  QCommandLineOption individual{{"i", "individual"},
                                "Individual (animal) to show in a multi-animal file; default: the "
                                "first.",
                                "ID"};
  QCommandLineOption time{"time", "Start at this clock time, s since the first fix.", "S"};
  QCommandLineOption screenshot{
      "screenshot",
      "Open FILE, save a PNG of the whole window to PATH once it is shown, and quit (exit status "
      "0 ok, 2 bad input, 1 cannot write).",
      "PATH"};
  QCommandLineOption window_size{
      "window-size", "Window size in pixels, WIDTHxHEIGHT (default 1440x900).", "WxH", "1440x900"};
};

// The window grabbed whole (3D view, dock, toolbar), written as every output is (AtomicSave.h):
// never over the track it shows, a device or a FIFO.
bool saveWindowPng(sharksim::app::MainWindow& window, const QString& path, QString* error) {
  const QImage image = window.grabWindow();
  QBuffer png;
  png.open(QIODevice::WriteOnly);
  if (image.isNull() || !image.save(&png, "PNG")) {
    *error = path + ": cannot encode the window as PNG";
    return false;
  }
  return sharksim::app::saveBytesAtomically(path, png.data(), error);
}

}  // namespace

int main(int argc, char** argv) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "SharkSim: animal tracks in 3D, with their data-quality problems flagged.");
  const QCommandLineOption help = parser.addHelpOption();
  const QCommandLineOption version = parser.addVersionOption();
  Options options;
  parser.addOption(options.individual);
  parser.addOption(options.screenshot);
  parser.addOption(options.time);
  parser.addOption(options.window_size);
  parser.addPositionalArgument("FILE", "Track file: CSV, Movebank CSV or MATLAB .mat.", "[FILE]");

  // Parsed before any QApplication exists, so --version and --help work without a display.
  QStringList arguments;
  for (int i = 0; i < argc; ++i) arguments << QString::fromLocal8Bit(argv[i]);
  if (!parser.parse(arguments)) {
    std::cerr << "sharksim: error: " << parser.errorText().toStdString()
              << "\nTry 'sharksim --help'.\n";
    return kExitBadInput;
  }
  if (parser.isSet(version)) {
    std::cout << "sharksim " << SHARKSIM_VERSION << "\n";
    return kExitOk;
  }
  if (parser.isSet(help) || parser.isSet("help-all")) {
    QCoreApplication core(argc, argv);  // helpText() names the program through the app object
    std::cout << parser.helpText().toStdString();
    return kExitOk;
  }
  const QStringList files = parser.positionalArguments();
  if (files.size() > 1) {
    std::cerr << "sharksim: error: one FILE at most, got " << files.size() << "\n";
    return kExitBadInput;
  }
  const QSize size = sharksim::app::parseSize(parser.value(options.window_size));
  const int width = size.width(), height = size.height();
  if (size.isEmpty()) {
    std::cerr << "sharksim: error: --window-size: expected WIDTHxHEIGHT, found '"
              << parser.value(options.window_size).toStdString() << "'\n";
    return kExitBadInput;
  }
  const QString screenshot = parser.value(options.screenshot);
  if (!screenshot.isEmpty() && files.isEmpty()) {
    std::cerr << "sharksim: error: --screenshot needs a FILE to show\n";
    return kExitBadInput;
  }
  // Debian's VTK renders through X11 only and aborts the process without a display.
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    std::cerr << "sharksim: error: no X display (DISPLAY is not set); run it in a desktop "
                 "session, or headless as xvfb-run -a -s \"-screen 0 1920x1080x24\" sharksim ...\n";
    return kExitInternal;
  }
  // Connects with retries and keeps the connection, so Qt's own connection, which aborts when
  // refused, never meets an X server resetting after its last client left.
  try {
    sharksim::render::requireRenderDisplay();
  } catch (const std::exception& error) {
    std::cerr << "sharksim: error: " << error.what() << "\n";
    return kExitInternal;
  }

  sharksim::app::setUpOpenGl();
  QApplication app(argc, argv);
  QApplication::setOrganizationName("SharkSim");
  QApplication::setApplicationName("sharksim");
  QApplication::setApplicationDisplayName("SharkSim");
  QApplication::setApplicationVersion(SHARKSIM_VERSION);

  sharksim::app::MainWindow window;
  QApplication::setWindowIcon(window.windowIcon());
  window.resize(width, height);
  if (!screenshot.isEmpty()) window.setDialogsEnabled(false);
  window.show();

  const QString file = files.isEmpty() ? QString() : files.first();
  const QString individual = parser.value(options.individual);
  // Once the view has drawn its first frame and compiled its shaders, so the view has its size,
  // the camera fits it and the load does not stall. A plain open goes ahead after 2 s if the view
  // is never exposed (the track is drawn when it is); a screenshot needs the view's OpenGL
  // context, so it waits for it and fails if it never comes.
  const int wait_ms = screenshot.isEmpty() ? 2000 : 60000;
  bool started = false;
  auto open_file = [&] {
    if (started) return;
    started = true;
    if (file.isEmpty()) return;
    if (!screenshot.isEmpty() && !window.rendererIsReady()) {
      std::cerr << "sharksim: error: the 3D view did not draw within " << wait_ms / 1000
                << " s; no screenshot\n";
      QApplication::exit(kExitInternal);
      return;
    }
    const bool opened = window.openFile(file, individual);
    if (opened && parser.isSet(options.time))
      window.playbackBar()->seek(parser.value(options.time).toDouble());
    if (screenshot.isEmpty()) return;
    if (!opened) {
      std::cerr << "sharksim: error: " << window.lastError().toStdString() << "\n";
      QApplication::exit(kExitBadInput);
      return;
    }
    // The widgets (plots, table) lay themselves out on posted events; the 3D view needs no
    // waiting: grabWindow draws its current frame and reads it back from VTK.
    QApplication::processEvents();
    QString error;
    if (!saveWindowPng(window, screenshot, &error)) {
      std::cerr << "sharksim: error: " << error.toStdString() << "\n";
      QApplication::exit(kExitInternal);
      return;
    }
    QApplication::exit(kExitOk);
  };
  QObject::connect(&window, &sharksim::app::MainWindow::rendererReady, &window,
                   [&] { QTimer::singleShot(0, &window, open_file); });
  QTimer::singleShot(window.rendererIsReady() ? 0 : wait_ms, &window, open_file);
  return QApplication::exec();
}
