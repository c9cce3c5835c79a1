#include <cstring>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>

#include "render/VideoBackend.h"

namespace sharksim::render {
namespace {

// vtkOggTheoraWriter prints its reasons itself (vtkGenericWarningMacro); we learn of a failure
// from its error flag and code.
class VtkOggBackend : public VideoEncoder::Backend {
 public:
  VtkOggBackend(const VideoOptions& options, const std::string& temporary, std::string target)
      : options_(options), target_(std::move(target)) {
    image_->SetDimensions(options.width, options.height, 1);
    image_->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
    writer_->SetInputData(image_);
    writer_->SetFileName(temporary.c_str());
    writer_->SetRate(static_cast<int>(options.fps));
    writer_->SetQuality(2);    // VTK's default, the best; the tracks are small on screen
    writer_->SubsamplingOn();  // 4:2:0: what every Theora player decodes
    writer_->Start();
    check("cannot start the Theora writer");
    started_ = true;
  }

  ~VtkOggBackend() override { abort(); }

  const char* name() const override { return "vtk-ogg"; }

  void write(const unsigned char* rgb) override {
    // vtkImageData is bottom row first, like the VTK read-back.
    auto* pixels = static_cast<unsigned char*>(image_->GetScalarPointer());
    const std::size_t row = static_cast<std::size_t>(options_.width) * 3;
    const std::size_t rows = static_cast<std::size_t>(options_.height);
    if (options_.bottom_row_first) {
      std::memcpy(pixels, rgb, row * rows);
    } else {
      for (std::size_t y = 0; y < rows; ++y) {
        std::memcpy(pixels + y * row, rgb + (rows - 1 - y) * row, row);
      }
    }
    image_->Modified();
    writer_->Write();
    ++frames_;
    check("cannot encode a frame");
  }

  void finish() override {
    started_ = false;
    writer_->End();
    check("cannot finish the file");
  }

  void abort() noexcept override {
    if (started_) {
      // VTK 9.1's writer frees streams it only sets up at the first frame: End() (and its
      // destructor) after Start() without a frame reads freed memory (found by ASan). One
      // blank frame first; the caller removes the file anyway.
      if (frames_ == 0) {
        std::memset(image_->GetScalarPointer(), 0,
                    static_cast<std::size_t>(options_.width) * options_.height * 3);
        image_->Modified();
        writer_->Write();
      }
      writer_->End();  // closes the file, which the caller then removes
    }
    started_ = false;
  }

 private:
  void check(const std::string& what) {
    if (writer_->GetError() == 0) return;
    throw std::runtime_error(
        target_ + ": " + what + " (vtkOggTheoraWriter: " +
        vtkGenericMovieWriter::GetStringFromErrorCode(writer_->GetErrorCode()) + ")");
  }

  VideoOptions options_;
  std::string target_;
  vtkNew<vtkImageData> image_;
  vtkNew<vtkOggTheoraWriter> writer_;
  bool started_ = false;
  std::size_t frames_ = 0;
};

}  // namespace

std::unique_ptr<VideoEncoder::Backend> makeOggBackend(const VideoOptions& options,
                                                      const std::string& temporary,
                                                      std::string target) {
  return std::make_unique<VtkOggBackend>(options, temporary, std::move(target));
}

}  // namespace sharksim::render
