// RGB frames (as VTK reads them back from a render window) to a video file that appears whole or
// not at all.
//
// The output format follows the file name's extension, and each format has exactly one backend,
// so a given call produces the same kind of file on every machine:
//   .mp4  H.264 / yuv420p / +faststart, through the `ffmpeg` program (frames go down a pipe to its
//         stdin). Without ffmpeg this is an error that names the fix (install ffmpeg, point
//         SHARKSIM_FFMPEG at it, or ask for .ogv): silently writing another format than the one
//         asked for would only move the surprise to whoever opens the file.
//   .ogv  Theora 4:2:0 through VTK's vtkOggTheoraWriter: needs nothing beyond VTK, so it is the
//         format to use where ffmpeg cannot be installed. Its frame rate must be a whole number
//         (the VTK writer stores an integer rate).
//
// Odd sizes: libx264 with yuv420p needs an even width and height, so the MP4 is padded by one
// black column / row on the right / bottom (encodedWidth(), encodedHeight()); no pixel of the
// frames is lost or scaled. Theora stores the exact picture size, so an OGV is never padded.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "core/util/AtomicFile.h"

namespace sharksim::render {

struct VideoOptions {
  int width = 0;
  int height = 0;
  double fps = 30;
  // true: row 0 of a frame is the bottom row (vtkWindowToImageFilter, GetPixelData); false: the
  // top row (QImage, most image libraries).
  bool bottom_row_first = true;
  // The ffmpeg to run: a path, or a name searched on PATH. "" = $SHARKSIM_FFMPEG if set, else
  // "ffmpeg" on PATH.
  std::string ffmpeg_program;
  int crf = 20;  // x264 constant rate factor, 0 (lossless) .. 51; MP4 only
};

class VideoEncoder {
 public:
  // Checks everything that can be checked before the first frame: throws std::invalid_argument
  // for a bad size, rate, crf or extension; sharksim::OutputError (a std::runtime_error) naming
  // the path and the reason when the output cannot be created; std::runtime_error when ffmpeg is
  // missing or cannot be started.
  VideoEncoder(const std::string& out_path, const VideoOptions& options);
  // Without a successful finish(): stops the encoder and removes the temporary file.
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // `rgb` holds width * height * 3 bytes. Throws std::runtime_error with the encoder's own
  // message when it fails (ffmpeg exiting early included); the encoder is then unusable.
  void addFrame(const unsigned char* rgb);
  // Ends the stream, waits for the encoder, checks its exit status and renames the file into
  // place. Throws std::runtime_error when there were no frames or the encoder failed.
  void finish();

  std::string backend() const;  // "ffmpeg" or "vtk-ogg"
  std::size_t framesWritten() const { return frames_; }
  int encodedWidth() const { return encoded_width_; }
  int encodedHeight() const { return encoded_height_; }

  // The ffmpeg executable `program` resolves to (see VideoOptions::ffmpeg_program), "" if none.
  static std::string findFfmpeg(const std::string& program = "");

  class Backend;  // one per output format, in VideoEncoder.cpp

 private:
  void fail();

  std::string path_;
  VideoOptions options_;
  std::unique_ptr<AtomicFile> output_;  // destroyed after backend_: the encoder stops first
  std::unique_ptr<Backend> backend_;
  std::size_t frames_ = 0;
  int encoded_width_ = 0;
  int encoded_height_ = 0;
  enum class State { Open, Finished, Failed } state_ = State::Open;
};

}  // namespace sharksim::render
