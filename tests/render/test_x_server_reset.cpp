// An X server resets when its last client leaves and refuses connections while it does; VTK
// aborts the process on a refused connection. Views made one after another must therefore never
// leave the server without a client from this process. A private Xvfb started with -terminate
// exits at its first reset, so a gap between two views kills it and the next view aborts.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "render/OffscreenView.h"

namespace sharksim::render {
namespace {

// Xvfb on a display it picks itself (-displayfd), without TCP, exiting at its first reset.
class TerminatingXvfb {
 public:
  TerminatingXvfb() {
    int pipe_fds[2];
    if (pipe(pipe_fds) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      close(pipe_fds[0]);
      const std::string fd = std::to_string(pipe_fds[1]);
      execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "640x480x24", "-nolisten",
             "tcp", "-terminate", static_cast<char*>(nullptr));
      _exit(127);
    }
    close(pipe_fds[1]);
    char digits[16] = {};
    std::size_t read_so_far = 0;
    while (read_so_far < sizeof digits - 1) {
      const ssize_t got = read(pipe_fds[0], digits + read_so_far, 1);
      if (got <= 0 || digits[read_so_far] == '\n') break;
      ++read_so_far;
    }
    close(pipe_fds[0]);
    digits[read_so_far] = '\0';
    if (read_so_far > 0) display_ = std::string(":") + digits;
  }
  ~TerminatingXvfb() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
  TerminatingXvfb(const TerminatingXvfb&) = delete;
  TerminatingXvfb& operator=(const TerminatingXvfb&) = delete;

  const std::string& display() const { return display_; }
  bool running() const { return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

TEST(XServerReset, ViewsOneAfterAnotherNeverLeaveTheServerWithoutAClient) {
  TerminatingXvfb server;
  ASSERT_FALSE(server.display().empty()) << "could not start Xvfb (scripts/setup.sh installs it)";
  ASSERT_EQ(setenv("DISPLAY", server.display().c_str(), 1), 0);
  for (int view_index = 0; view_index < 3; ++view_index) {
    {
      OffscreenView view(64, 48);
      view.render();
      std::vector<std::uint8_t> rgb;
      view.readRgb(rgb);
      EXPECT_EQ(rgb.size(), 64u * 48u * 3u);
    }
    EXPECT_TRUE(server.running()) << "the X server reset after view " << view_index;
  }
}

}  // namespace
}  // namespace sharksim::render
