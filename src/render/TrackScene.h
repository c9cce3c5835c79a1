// One animal's track in a vtkRenderer: the used path coloured by time, every fix as a glyph,
// flagged fixes in their flag family's colour, gaps dashed, a metric grid underneath, a legend,
// a time colour bar and a title. Owns nothing but the props it added.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include <vtkSmartPointer.h>

#include "core/track/QcTable.h"
#include "render/FlagStyle.h"
#include "render/SceneLegend.h"
#include "render/TimeColours.h"

class vtkActor;
class vtkRenderer;

namespace sharksim::render {

// Sizes the scene derived from the track's own scale, so that a 1 m AUV track and a 1000 km
// Argos track both look right.
struct SceneMetrics {
  double bounds[6] = {0, 0, 0, 0, 0, 0};  // of the fixes with a position
  // Of the used fixes (all fixes when none is used): what the whole-track view frames, so one
  // rejected fix 300 km out does not shrink the track to a corner.
  double used_bounds[6] = {0, 0, 0, 0, 0, 0};
  double diagonal_m = 0.0;
  double glyph_radius_m = 0.0;  // plain used fixes; flagged ones are drawn larger
  double grid_spacing_m = 1.0;
  TimeAxis time_axis;
};

// Glyph radius: 0.4 of the median step (neighbours just apart), but kept between 1/500 and 1/110
// of the track's diagonal so glyphs neither vanish on a long Argos track nor merge on a dense AUV
// one.
double chooseGlyphRadius_m(double median_step_m, double diagonal_m);

// What to draw besides the track itself. Everything on by default; the image tests turn the
// overlays off to look at the 3D geometry alone, and a user may want a bare figure.
struct SceneOptions {
  bool show_title = true;
  bool show_legend = true;
  bool show_time_bar = true;
  // A fixed grid under the whole track, its spacing in the subtitle. The playback scene plans
  // its own for each view (ViewGrid) and prints its spacing in the HUD.
  bool show_grid = true;
  // The time-coloured path through the fixes (and the thin line through all fixes). The
  // playback scene turns it off: it draws the swum spline itself, coloured per frame.
  bool show_path = true;
  // Gaps as straight dashes between the fixes. The playback scene draws the swum spline
  // across gaps instead (thin and grey), which its legend explains.
  bool show_gaps = true;
  // Plain (unflagged, used) fix glyphs beyond this count are thinned to about this many;
  // 0 keeps all. Flagged and excluded fixes are never thinned.
  std::size_t max_plain_glyphs = 0;
  // Legend rows that explain the path, in place of the time-coloured path's row.
  std::vector<LegendEntry> path_legend;
  // Rows after the path's: the map's user layers (PlaybackScene), each in its colour.
  std::vector<LegendEntry> map_legend;
  // Text and overlay sizes times this (overlayScale()); a compact scene (a small video) keeps
  // only the legend's flag rows and leaves the subtitle out.
  double overlay_scale = 1.0;
  bool compact = false;
  // Pixels at the top left (below the title) and at the bottom that other overlays take (the
  // HUD's read-outs, the scale bar): the whole-track fit keeps the track out of them.
  double reserved_top_px = 0.0;
  double reserved_bottom_px = 0.0;
};

// Flagged fixes stand out: larger than the plain ones, and at least 1/170 of the diagonal.
double chooseFlaggedGlyphRadius_m(double glyph_radius_m, double diagonal_m);

// The heavy half of building a scene, with no renderer, no text and no rendering: extent,
// metrics, the geometry of every fix and gap. Safe to compute on a loading thread, so a
// million-fix scene does not stall the window; build() then only makes actors.
struct TrackScenePrep;
std::shared_ptr<const TrackScenePrep> prepareTrackScene(const QcTable& table,
                                                        const SceneOptions& options);

class TrackScene {
 public:
  TrackScene();
  ~TrackScene();
  TrackScene(const TrackScene&) = delete;
  TrackScene& operator=(const TrackScene&) = delete;

  // Removes what an earlier build added and fills `renderer` with `table`; fits the camera.
  void build(const QcTable& table, vtkRenderer* renderer, const std::string& title,
             const SceneOptions& options = {});
  // The same from a preparation of this table with the same max_plain_glyphs.
  void build(const QcTable& table, vtkRenderer* renderer, const std::string& title,
             const SceneOptions& options, const std::shared_ptr<const TrackScenePrep>& prepared);
  void clear();
  bool empty() const;
  // No track: the scene's background with one centred line of text (what to do next).
  void showMessage(vtkRenderer* renderer, const std::string& message);

  // Fit the used fixes, looking north and down at 60 degrees, clear of the title and legend.
  void resetCamera();
  // Excluded fixes with a position that a camera with this composite projection (VTK's, for
  // the renderer's aspect) does not show.
  std::size_t excludedOutside(const double composite_projection[16]) const;
  // Moves the camera focal point (and the camera with it) onto a fix; false without a position.
  bool focusOnFix(std::size_t fix_index);
  // A halo around one fix (the selection in the QC table), or none.
  void highlightFix(std::optional<std::size_t> fix_index);

  const SceneMetrics& metrics() const;
  // The plain fixes' glyphs coloured by time (kTimeArray, as the static path), or flat in
  // `rgb` (0..1), near ones included.
  void setPlainGlyphStyle(bool by_time, const std::array<double, 3>& rgb);
  // Close views: glyphs of just these fixes (table indices), placed relative to `anchor` so
  // they stay exact far from the track's centre, instead of every fix's.
  void showNearFixes(const std::vector<std::size_t>& fixes, const glm::dvec3& anchor);
  void hideNearFixes();
  bool nearFixesShown() const;
  // How far float rounding can move the farthest of all glyphs (the far set), metres.
  double floatError_m() const;
  // Every glyph's radius as built, times `factor`: a close-up view shrinks glyphs sized for
  // the whole track so they do not hide the animal.
  void setGlyphScale(double factor);
  // The plain fixes' glyph radius as built times `factor`, separately (0 hides them).
  void setPlainGlyphScale(double factor);
  // Size of the legend box in pixels (0 without a legend), for overlays placed beside it.
  int legendHeightPx() const;
  int legendWidthPx() const;
  // Cuts the title and the summary line in the middle ("bearded_seal_a...- EB2011_3000") where
  // the legend would cover them in a view this wide (a 1024 px window's); again only when the
  // width changes. What the title shows now, for tests.
  void fitTitle(int viewport_width_px);
  std::string shownTitle() const;
  // The legend row under a point in viewport pixels (origin bottom-left), for tool tips.
  std::optional<FlagFamily> legendFamilyAt(int x_px, int y_px) const;

 private:
  struct Parts;
  std::unique_ptr<Parts> parts_;
};

}  // namespace sharksim::render
