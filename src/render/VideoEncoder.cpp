#include "render/VideoEncoder.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "render/VideoBackend.h"

extern char** environ;

namespace sharksim::render {

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

bool isExecutableFile(const std::string& path) {
  struct stat info {};
  return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
         ::access(path.c_str(), X_OK) == 0;
}

// The shortest decimal that reads back as `fps`, so 29.97 reaches ffmpeg as "29.97".
std::string formatRate(double fps) {
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, fps);
  return std::string(text, result.ptr);
}

// The option, else $SHARKSIM_FFMPEG, else "ffmpeg".
std::string ffmpegName(const std::string& program) {
  const char* env = std::getenv("SHARKSIM_FFMPEG");
  if (!program.empty()) return program;
  return env != nullptr && *env != '\0' ? env : "ffmpeg";
}

std::string describeStatus(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("signal ") + ::strsignal(WTERMSIG(status));
  return "status " + std::to_string(status);
}

// SIGPIPE is blocked for this thread only while frames go down the pipe: a reader that died must
// show up as EPIPE (and an exception with its message), not kill the application. The SIGPIPE our
// write raised is consumed before the mask is restored; the process-wide disposition, which the
// application may have chosen, is never touched.
sigset_t blockSigpipe(bool& was_pending) {
  sigset_t pipe_only, pending, previous;
  sigemptyset(&pipe_only);
  sigaddset(&pipe_only, SIGPIPE);
  sigpending(&pending);
  was_pending = sigismember(&pending, SIGPIPE) == 1;
  pthread_sigmask(SIG_BLOCK, &pipe_only, &previous);
  return previous;
}

void restoreSigpipe(const sigset_t& previous, bool consume) {
  if (consume) {
    sigset_t pipe_only;
    sigemptyset(&pipe_only);
    sigaddset(&pipe_only, SIGPIPE);
    const timespec no_wait{0, 0};
    while (sigtimedwait(&pipe_only, nullptr, &no_wait) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
}

// ffmpeg as a child process: frames to its stdin, its stderr kept for the error message. No shell
// is involved, so paths with spaces or quotes reach it unchanged.
class FfmpegBackend : public VideoEncoder::Backend {
 public:
  FfmpegBackend(const std::string& program, const std::vector<std::string>& args,
                std::size_t frame_bytes, std::string target)
      : frame_bytes_(frame_bytes), target_(std::move(target)), program_(program) {
    int in[2] = {-1, -1};
    int err[2] = {-1, -1};
    if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(err, O_CLOEXEC) != 0) {
      for (const int fd : {in[0], in[1]}) ::close(fd);  // close(-1) is harmless
      throw std::runtime_error(target_ + ": cannot create a pipe: " + std::strerror(errno));
    }
    stdin_ = in[1];
    stderr_ = err[0];
    // dup2 clears close-on-exec on the child's copies; every other descriptor (ours, and those
    // of other threads that spawn at the same time) stays out of ffmpeg.
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
    // ffmpeg gets default signal handling whatever the application set up for itself.
    posix_spawnattr_t attributes;
    posix_spawnattr_init(&attributes);
    sigset_t signals;
    sigemptyset(&signals);
    posix_spawnattr_setsigmask(&attributes, &signals);
    sigaddset(&signals, SIGPIPE);
    posix_spawnattr_setsigdefault(&attributes, &signals);
    posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const std::string& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
    argv.push_back(nullptr);
    const int spawned =
        ::posix_spawn(&pid_, program.c_str(), &actions, &attributes, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    posix_spawnattr_destroy(&attributes);
    ::close(in[0]);
    ::close(err[1]);
    if (spawned != 0) {
      pid_ = -1;
      closeAll();
      throw std::runtime_error(target_ + ": cannot start " + program + ": " +
                               std::strerror(spawned));
    }
    ::fcntl(stdin_, F_SETFL, ::fcntl(stdin_, F_GETFL) | O_NONBLOCK);
    ::fcntl(stderr_, F_SETFL, ::fcntl(stderr_, F_GETFL) | O_NONBLOCK);
  }

  ~FfmpegBackend() override { abort(); }

  const char* name() const override { return "ffmpeg"; }

  void write(const unsigned char* rgb) override {
    bool was_pending = false;
    const sigset_t previous = blockSigpipe(was_pending);
    std::string error;
    int error_number = 0;
    // Poll both pipes: ffmpeg blocked on a full stderr would never read the next frame.
    for (std::size_t done = 0; done < frame_bytes_ && error.empty();) {
      pollfd fds[2] = {{stdin_, POLLOUT, 0}, {stderr_, POLLIN, 0}};
      const int ready = ::poll(fds, 2, -1);
      if (ready > 0 && fds[1].revents != 0) readStderr();
      const ssize_t n = ready > 0 && fds[0].revents != 0
                            ? ::write(stdin_, rgb + done, frame_bytes_ - done)
                            : (ready < 0 ? -1 : 0);
      if (n >= 0) {
        done += static_cast<std::size_t>(n);
      } else if (errno == EPIPE) {
        error = "stopped reading frames";
        error_number = EPIPE;
      } else if (errno != EAGAIN && errno != EINTR) {
        error = std::string("writing frames failed: ") + std::strerror(errno);
      }
    }
    restoreSigpipe(previous, error_number == EPIPE && !was_pending);
    if (error.empty()) return;
    ::close(stdin_);
    stdin_ = -1;
    throw failure(waitForExit(), error);
  }

  void finish() override {
    ::close(stdin_);  // end of stream: ffmpeg flushes the encoder and writes the moov atom
    stdin_ = -1;
    const int status = waitForExit();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw failure(status, "failed");
  }

  void abort() noexcept override {
    // Killed, not just cut off: on EOF ffmpeg would finish a file we are about to delete, and
    // faststart's second pass could recreate it after the removal.
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR) {
      }
      pid_ = -1;
    }
    closeAll();
  }

 private:
  // Drains stderr to EOF (ffmpeg closes it when it exits), then reaps the process.
  int waitForExit() {
    ::fcntl(stderr_, F_SETFL, ::fcntl(stderr_, F_GETFL) & ~O_NONBLOCK);
    while (readStderr()) {
    }
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    closeAll();
    return status;
  }

  std::runtime_error failure(int status, const std::string& what) const {
    std::string message = messages_.substr(0, messages_.find_last_not_of(" \t\r\n") + 1);
    if (message.empty()) message = "(no message)";
    return std::runtime_error(target_ + ": " + program_ + " " + what + " (" +
                              describeStatus(status) + "): " + message);
  }

  // Returns false at EOF (then closes the pipe) or when nothing is available right now.
  bool readStderr() {
    if (stderr_ < 0) return false;
    char buffer[4096];
    const ssize_t n = ::read(stderr_, buffer, sizeof buffer);
    if (n < 0) return errno == EINTR;
    if (n == 0) {
      ::close(stderr_);
      stderr_ = -1;
      return false;
    }
    // The first lines name the cause; a runaway stream must not grow without bound.
    messages_.append(buffer, std::min<std::size_t>(n, kMaxMessage - messages_.size()));
    return true;
  }

  void closeAll() {
    if (stdin_ >= 0) ::close(stdin_);
    if (stderr_ >= 0) ::close(stderr_);
    stdin_ = stderr_ = -1;
  }

  static constexpr std::size_t kMaxMessage = 8192;
  std::size_t frame_bytes_;
  std::string target_;
  std::string program_;
  pid_t pid_ = -1;
  int stdin_ = -1;
  int stderr_ = -1;
  std::string messages_;
};

// Words of a fixed part of the command line (none of them contains a space).
void append(std::vector<std::string>& args, const std::string& words) {
  std::istringstream in(words);
  for (std::string word; in >> word;) args.push_back(word);
}

std::vector<std::string> ffmpegArguments(const VideoOptions& options, const std::string& output) {
  std::vector<std::string> args;
  append(args, "-hide_banner -nostats -loglevel error -y -f rawvideo -pix_fmt rgb24");
  args.insert(args.end(),
              {"-s", std::to_string(options.width) + "x" + std::to_string(options.height), "-r",
               formatRate(options.fps), "-i", "-"});
  std::string filters = options.bottom_row_first ? "vflip" : "";
  if (options.width % 2 != 0 || options.height % 2 != 0) {
    filters += std::string(filters.empty() ? "" : ",") + "pad=ceil(iw/2)*2:ceil(ih/2)*2";
  }
  if (!filters.empty()) args.insert(args.end(), {"-vf", filters});
  append(args, "-an -c:v libx264 -pix_fmt yuv420p -movflags +faststart -f mp4 -crf");
  // "file:" keeps a name that starts with '-' or contains ':' from being read as an option or a
  // protocol; -f mp4 above because the temporary name does not end in .mp4.
  args.insert(args.end(), {std::to_string(options.crf), "file:" + output});
  return args;
}

}  // namespace

std::string VideoEncoder::findFfmpeg(const std::string& program) {
  const std::string name = ffmpegName(program);
  if (name.find('/') != std::string::npos) return isExecutableFile(name) ? name : "";
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    std::string candidate = (dir.empty() ? "." : dir) + "/" + name;  // "" is the cwd
    if (isExecutableFile(candidate)) return candidate;
  }
  return "";
}

VideoEncoder::VideoEncoder(const std::string& out_path, const VideoOptions& options)
    : path_(out_path), options_(options) {
  if (options.width <= 0 || options.height <= 0) {
    throw std::invalid_argument("video size must be positive, got " +
                                std::to_string(options.width) + "x" +
                                std::to_string(options.height));
  }
  if (!(options.fps > 0) || !std::isfinite(options.fps)) {
    throw std::invalid_argument("video frame rate must be positive, got " +
                                formatRate(options.fps));
  }
  const std::string ext = lowerExtension(out_path);
  if (ext == ".mp4") {
    if (options.crf < 0 || options.crf > 51) {
      throw std::invalid_argument("crf must be in 0..51, got " + std::to_string(options.crf));
    }
    const std::string ffmpeg = findFfmpeg(options.ffmpeg_program);
    if (ffmpeg.empty()) {
      throw std::runtime_error(out_path + ": writing MP4 needs the ffmpeg program and '" +
                               ffmpegName(options.ffmpeg_program) +
                               "' was not found: install it (apt install ffmpeg) or set "
                               "SHARKSIM_FFMPEG, or write an .ogv file, which needs no ffmpeg");
    }
    encoded_width_ = options.width + options.width % 2;
    encoded_height_ = options.height + options.height % 2;
    output_ = std::make_unique<AtomicFile>(out_path);
    const std::size_t frame_bytes =
        static_cast<std::size_t>(options.width) * static_cast<std::size_t>(options.height) * 3;
    backend_ = std::make_unique<FfmpegBackend>(
        ffmpeg, ffmpegArguments(options, output_->temporaryPath()), frame_bytes, out_path);
  } else if (ext == ".ogv") {
    if (options.fps != std::floor(options.fps) || options.fps > 5000) {
      throw std::invalid_argument(
          "an .ogv frame rate must be a whole number of frames per "
          "second (1..5000), got " +
          formatRate(options.fps) + "; use .mp4 for other rates");
    }
    encoded_width_ = options.width;
    encoded_height_ = options.height;
    output_ = std::make_unique<AtomicFile>(out_path);
    backend_ = makeOggBackend(options, output_->temporaryPath(), out_path);
  } else {
    throw std::invalid_argument(out_path + ": unknown video type '" + ext +
                                "'; expected .mp4 (H.264, needs ffmpeg) or .ogv (Theora)");
  }
}

VideoEncoder::~VideoEncoder() {
  // The encoder stops before AtomicFile's destructor removes the temporary file.
  if (backend_) backend_->abort();
}

// A failed video is gone at once, not only when the encoder is destroyed.
void VideoEncoder::fail() {
  state_ = State::Failed;
  backend_->abort();
  output_.reset();
}

void VideoEncoder::addFrame(const unsigned char* rgb) {
  if (state_ == State::Finished) throw std::logic_error(path_ + ": video already finished");
  if (state_ == State::Failed) throw std::runtime_error(path_ + ": video encoder failed earlier");
  if (rgb == nullptr) throw std::invalid_argument(path_ + ": null frame");
  try {
    backend_->write(rgb);
  } catch (...) {
    fail();
    throw;
  }
  ++frames_;
}

void VideoEncoder::finish() {
  if (state_ == State::Finished) return;
  if (state_ == State::Failed) throw std::runtime_error(path_ + ": video encoder failed earlier");
  try {
    if (frames_ == 0) throw std::runtime_error(path_ + ": no frames to write");
    backend_->finish();
    std::error_code ec;
    if (std::filesystem::file_size(output_->temporaryPath(), ec) == 0 || ec) {
      throw std::runtime_error(path_ + ": the " + backend() + " encoder wrote an empty file");
    }
    output_->commit();
  } catch (...) {
    fail();
    throw;
  }
  state_ = State::Finished;
}

std::string VideoEncoder::backend() const {
  return backend_->name();
}

}  // namespace sharksim::render
