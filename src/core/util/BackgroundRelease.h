// Frees large data off the calling thread. A ten-million-fix track's scene geometry and path
// levels are about 1.5 GB of arrays, its table and path gigabytes more; handing them back to
// the system took the window's thread 145 ms, during which it drew nothing and took no input
// (docs/performance.md, "Ten million fixes"). Only plain data may be given: VTK actors and
// mappers hold OpenGL resources, released on the thread that renders when they leave the
// renderer (PlaybackScene::clear drops them there first).
#pragma once

#include <future>
#include <memory>
#include <vector>

namespace sharksim {

class BackgroundRelease {
 public:
  BackgroundRelease() = default;
  ~BackgroundRelease();  // waits for whatever is still being freed
  BackgroundRelease(const BackgroundRelease&) = delete;
  BackgroundRelease& operator=(const BackgroundRelease&) = delete;

  // Drops `data` on a worker thread when this holds its last reference; otherwise just lets
  // go of it (whoever holds the rest frees it). Freed here, inline, if no thread can start.
  void release(std::shared_ptr<const void> data);
  // Waits until everything given so far is freed (tests; the destructor).
  void wait();

 private:
  std::vector<std::future<void>> pending_;
};

}  // namespace sharksim
