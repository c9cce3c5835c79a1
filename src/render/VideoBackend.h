// The two ways VideoEncoder writes frames (internal to the render library): ffmpeg on a pipe
// (VideoEncoder.cpp) and VTK's Theora writer (OggVideoBackend.cpp).
#pragma once

#include <memory>
#include <string>

#include "render/VideoEncoder.h"

namespace sharksim::render {

class VideoEncoder::Backend {
 public:
  virtual ~Backend() = default;
  virtual void write(const unsigned char* rgb) = 0;
  virtual void finish() = 0;  // throws when the file is not a complete video
  virtual void abort() noexcept = 0;
  virtual const char* name() const = 0;
};

// Theora into `temporary`; messages name `target`. Throws std::runtime_error.
std::unique_ptr<VideoEncoder::Backend> makeOggBackend(const VideoOptions& options,
                                                      const std::string& temporary,
                                                      std::string target);

}  // namespace sharksim::render
