#include "RenderTestSupport.h"

#include "render/OffscreenView.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <set>
#include <stdexcept>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include "core/sim/TrackLoader.h"

namespace sharksim::render::test {

QcTable loadDataTable(const std::string& file_name, const std::string& individual) {
  const AnalysisOptions options;
  const TrackFile file = loadTrackFile(std::string(SHARKSIM_DATA_DIR) + "/" + file_name, options);
  return analyseIndividual(file, selectIndividual(file, individual), options);
}

// A correlated random walk, every fix used, 1-5 s and 1-2 m apart, level (so the display
// lifts it); speeds are the chords' as QC computes them.
QcTable randomWalk(std::size_t n, unsigned seed) {
  QcTable table;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> interval(1.0, 5.0), step(1.0, 2.0);
  std::normal_distribution<double> turn(0.0, 0.3);
  table.fixes.resize(n);
  table.speed_m_s.assign(n, std::nan(""));
  double t = 0, x = 0, y = 0, heading = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Fix& f = table.fixes[i];
    f.time_s = t;
    f.x_m = x;
    f.y_m = y;
    f.row = static_cast<std::uint32_t>(i + 2);
    const double dt = interval(rng), s = step(rng);
    heading += turn(rng);
    x += s * std::cos(heading);
    y += s * std::sin(heading);
    t += dt;
  }
  for (std::size_t i = 1; i < n; ++i) {
    const Fix &a = table.fixes[i - 1], &b = table.fixes[i];
    table.speed_m_s[i] = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) / (b.time_s - a.time_s);
  }
  table.overrides.assign(n, UseOverride::Automatic);
  table.used.assign(n, 1);
  table.summary.fixes = table.summary.used = n;
  table.summary.end_time_s = table.summary.duration_s = table.fixes[n - 1].time_s;
  return table;
}

std::size_t RgbImage::countNear(const Rgb8& colour, int tolerance) const {
  std::size_t n = 0;
  for (const Rgb8& p : pixels) {
    bool near = true;
    for (int c = 0; c < 3; ++c) near = near && std::abs(int(p[c]) - int(colour[c])) <= tolerance;
    n += near;
  }
  return n;
}

std::size_t RgbImage::distinctColours() const {
  std::set<std::uint32_t> colours;
  for (const Rgb8& p : pixels) colours.insert((p[0] << 16) | (p[1] << 8) | p[2]);
  return colours.size();
}

RgbImage readPng(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": no such file");
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  RgbImage out;
  int* dims = image->GetDimensions();
  out.width = dims[0];
  out.height = dims[1];
  const int components = image->GetNumberOfScalarComponents();
  if (components < 3) throw std::runtime_error(path + ": not an RGB image");
  const auto* data = static_cast<const std::uint8_t*>(image->GetScalarPointer());
  out.pixels.resize(static_cast<std::size_t>(out.width) * out.height);
  for (std::size_t i = 0; i < out.pixels.size(); ++i) {
    out.pixels[i] = {data[i * components], data[i * components + 1], data[i * components + 2]};
  }
  return out;
}

std::string renderOutputPath(const std::string& file_name) {
  std::filesystem::create_directories(SHARKSIM_RENDER_OUTPUT_DIR);
  return std::string(SHARKSIM_RENDER_OUTPUT_DIR) + "/" + file_name;
}

bool haveDisplay() {
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0') {
    ADD_FAILURE() << "DISPLAY is not set: render tests need an X server. Run them as "
                     "xvfb-run -a -s \"-screen 0 1920x1080x24\" ctest";
    return false;
  }
  return true;
}

RgbImage renderAndRead(OffscreenView& view) {
  view.render();
  std::vector<std::uint8_t> rgb;
  view.readRgb(rgb);
  RgbImage image;
  image.width = view.width();
  image.height = view.height();
  image.pixels.resize(rgb.size() / 3);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = {rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]};
  return image;
}

SimulationOptions smallShark() {
  SimulationOptions options;
  options.mesh_vertices = 4000;
  return options;
}

}  // namespace sharksim::render::test
