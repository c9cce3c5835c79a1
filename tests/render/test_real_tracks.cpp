// Every camera mode on the bundled real tracks (three Argos seals, two Atlantic storms) and the
// AUV sample, at the first fix, mid-track, inside a gap and at the last fix: the animal is drawn
// where the path puts it, the track is drawn, nothing is blank. (The default view once showed
// nothing at all on the seal file, and no test noticed: every visual test used the sample.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include <vtkActor.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include "RenderTestSupport.h"
#include "core/track/QcFlags.h"
#include "render/OffscreenView.h"
#include "render/PlaybackScene.h"
#include "render/SharkActor.h"

namespace sharksim::render {
namespace {

constexpr int kWidth = 400, kHeight = 240;
// The position mark's ring and pointer lie within this of the animal at this size.
constexpr double kMarkClearancePx = 45.0;

struct RealTrack {
  const char* file;
  const char* individual;
};

const RealTrack kTracks[] = {
    {"bearded_seal_argos_alaska.csv", "EB2011_3000"},
    {"bearded_seal_argos_alaska.csv", "EB2011_3001"},
    {"bearded_seal_argos_alaska.csv", "EB2011_3002"},
    {"atlantic_storm_tracks_hurdat2.csv", "Kyle_2002"},    // 20 days, 19 used fixes
    {"atlantic_storm_tracks_hurdat2.csv", "Bonnie_1992"},  // with a gap
    {"sample_leopard_shark_auv.csv", ""},
};

// The times to look at: first fix, middle, the middle of the longest gap (if any), last fix.
std::vector<std::pair<std::string, double>> timesOf(const Simulation& sim, const QcTable& table) {
  std::vector<std::pair<std::string, double>> times{
      {"first fix", sim.startTime_s()},
      {"middle", 0.5 * (sim.startTime_s() + sim.endTime_s())},
      {"last fix", sim.endTime_s()}};
  const auto& rows = sim.path().knotRows();
  double longest = 0.0, gap_t = 0.0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (!(table.fixes[rows[k]].flags & kGapBefore)) continue;
    const double t0 = table.t_s(rows[k - 1]), t1 = table.t_s(rows[k]);
    if (t1 - t0 > longest) longest = t1 - t0, gap_t = 0.5 * (t0 + t1);
  }
  if (longest > 0.0) times.insert(times.begin() + 2, {"inside a gap", gap_t});
  return times;
}

struct Picture {
  std::vector<std::uint8_t> rgb;
  std::uint8_t at(int x, int y, int c) const {
    return rgb[3 * (static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x)) + c];
  }
};

Picture grab(OffscreenView& view) {
  view.render();
  Picture p;
  view.readRgb(p.rgb);
  return p;
}

// The background is a vertical gradient between two pale blue-greys; the grid is a pale grey.
// Anything darker or more saturated is drawn geometry.
bool isTrackPixel(const Picture& p, int x, int y) {
  const int r = p.at(x, y, 0), g = p.at(x, y, 1), b = p.at(x, y, 2);
  const int brightness = (r + g + b) / 3;
  const int saturation = std::max({r, g, b}) - std::min({r, g, b});
  return brightness < 175 || saturation > 60;
}

TEST(RealTracks, EveryViewShowsTheAnimalAndItsTrackAtEveryTime) {
  if (!test::haveDisplay()) return;
  const CameraMode modes[] = {CameraMode::Follow, CameraMode::Orbit, CameraMode::Top,
                              CameraMode::Overview, CameraMode::Free};
  for (const RealTrack& track : kTracks) {
    const QcTable table = test::loadDataTable(track.file, track.individual);
    SimulationOptions model;
    model.mesh_vertices = 4000;
    Simulation sim(table, model);
    // One window per track: each holds an X connection, and Xvfb has a few hundred to share
    // with the tests running beside this one.
    OffscreenView view(kWidth, kHeight);
    for (CameraMode mode : modes) {
      PlaybackScene scene;
      PlaybackOptions options;
      options.show_legend = false;
      options.show_hud = false;
      options.colouring = PathColouring::Qc;  // a path colour far from the background
      // Free: the user's camera where the whole-track view left it.
      options.camera = mode == CameraMode::Free ? CameraMode::Overview : mode;
      scene.build(sim, table, view.renderer(), options);
      if (mode == CameraMode::Free) {
        scene.setTime(sim.startTime_s());
        scene.setCameraMode(CameraMode::Free);
      }
      for (const auto& [when, t_s] : timesOf(sim, table)) {
        const std::string what = std::string(track.file) + " " + track.individual + " " +
                                 cameraModeName(mode) + " at the " + when;
        scene.setTime(t_s);
        const Picture with = grab(view);
        vtkActor* shark = scene.shark()->actor();
        shark->SetVisibility(false);
        const Picture without = grab(view);
        shark->SetVisibility(true);
        // The animal: the pixels it changes, near where the path puts it on screen.
        vtkNew<vtkCoordinate> c;
        c->SetCoordinateSystemToWorld();
        const glm::dvec3 root =
            scene.frame().state.root + glm::dvec3(0, 0, scene.frame().display_lift_m);
        c->SetValue(root.x, root.y, root.z);
        const double* at = c->GetComputedDoubleDisplayValue(view.renderer());
        EXPECT_GT(at[0], 0.0) << what;
        EXPECT_LT(at[0], kWidth) << what;
        EXPECT_GT(at[1], 0.0) << what;
        EXPECT_LT(at[1], kHeight) << what;
        std::size_t animal = 0, track_px = 0;
        double sx = 0.0, sy = 0.0;
        for (int y = 0; y < kHeight; ++y) {
          for (int x = 0; x < kWidth; ++x) {
            bool changed = false;
            for (int k = 0; k < 3; ++k)
              changed = changed || with.at(x, y, k) != without.at(x, y, k);
            if (changed) {
              ++animal;
              sx += x;
              sy += y;
            } else if (std::hypot(x - at[0], y - at[1]) > kMarkClearancePx &&
                       isTrackPixel(without, x, y)) {
              ++track_px;
            }
          }
        }
        EXPECT_GE(animal, 15u) << what;
        if (animal > 0) {
          // A slender body of N pixels is about 2.2 sqrt(N) long: its centre of area is
          // within half that of the root, mid-body.
          const double half_length_px = std::max(12.0, 1.5 * std::sqrt(double(animal)));
          EXPECT_LT(std::hypot(sx / animal - at[0], sy / animal - at[1]), half_length_px) << what;
        }
        // The track beyond the position mark (which frames the animal and is dark itself).
        EXPECT_GT(track_px, 40u) << what;
      }
    }
  }
}

}  // namespace
}  // namespace sharksim::render
