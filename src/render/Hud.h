// The playback view's per-frame annotations: a scale bar, a north arrow, the data's time stamp,
// the speed read-out with an "implausible speed" tag, and an optional title for exported figures.
// Everything is in fixed pixels at the viewport's corners (Overlay2D), so it stays legible at any
// window size; what changes per frame is recomputed from the camera in `update`.
#pragma once

#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "core/track/Track.h"
#include "render/Overlay2D.h"

class vtkActor2D;
class vtkCamera;
class vtkRenderer;
class vtkTextActor;

namespace sharksim {
class QcTable;
struct SimFrame;
}  // namespace sharksim

namespace sharksim::render {

// World metres covered by one pixel at the camera's focal point: 2 d tan(angle / 2) / height in
// perspective, 2 parallel_scale / height in parallel projection. 0 for a non-positive height.
double metresPerPixel(vtkCamera* camera, int viewport_height_px);

// The longest 1, 2, 5 x 10^k metres that fits in `max_px`: the bar never outgrows the space kept
// for it, and is at least 0.4 of it (the gap from 5 down to 2).
double chooseScaleBar_m(double metres_per_px, double max_px = 160.0);

// Where the world's +y (north) points on screen at the focal point.
struct NorthOnScreen {
  double angle_deg = 0.0;  // counter-clockwise from screen up: the compass bearing of screen up
  // |projection| of the unit north vector, sin(angle between north and the view direction):
  // near 0 the arrow's direction is meaningless.
  double visible = 1.0;
};
NorthOnScreen northOnScreen(vtkCamera* camera);

// "0.62 m/s  (0.62 L/s)  tail beat 0.9 Hz"; the L/s part only with a positive body length, and
// "tail beat 1.0 Hz (shown slowed)" when the drawn beat is slower than the playback rate's
// (BeatDisplay.h): the number is always the true frequency.
std::string formatSpeedReadout(double speed_m_s, double body_length_m, double tail_beat_hz,
                               bool tail_beat_slowed = false);

struct HudOptions {
  std::string title;  // top-left, for exported figures; "" = none
  bool show_scale_bar = true;
  bool show_north_arrow = true;
  bool show_readout = true;  // time stamp, speed, warning
  // The bar's lower-left end, from the bottom-left corner: raise it above a time bar.
  double scale_bar_x_px = 16.0, scale_bar_y_px = 16.0;
  double scale_bar_max_px = 160.0;
  // The arrow's centre from `north_corner` (x right, y up): move it below a legend.
  Corner north_corner = Corner::TopRight;
  double north_x_px = -44.0, north_y_px = -44.0;
  // The top of the text block from the top-left corner: lower it below another title.
  double text_top_px = -10.0;
  // Every size and position above, and the HUD's own, times this (overlayScale()).
  double scale = 1.0;
};

// How far the HUD's top-left text block reaches down from the viewport's top, in pixels
// (title, time, speed and the warning tag), for a camera fit to keep the track clear of it.
double hudTextBlockBottomPx(const HudOptions& options);

// The per-frame text inputs, as plain values (see makeHudReadout for a simulation frame).
struct HudReadout {
  TimeKind time_kind = TimeKind::Seconds;
  double start_time_s = 0.0;  // QcSummary::start_time_s: the data's time at t = 0
  double t_s = 0.0;           // playback time since the first fix
  double speed_m_s = 0.0;
  double body_length_m = 0.0;
  double tail_beat_hz = 0.0;
  bool tail_beat_slowed = false;  // drawn slower than the playback rate would beat it
  bool illegal = false;           // speed above vmax: the path is implausible here
  double glyph_factor = 1.0;      // the animal is drawn this many times its size
  double grid_spacing_m = 0.0;    // the grid's cells; 0 without a grid
  std::string graticule;          // "graticule 1°" where one is drawn instead of the grid
  std::string note;               // bottom right, e.g. what the frame leaves out
};

// "shark drawn x2000" for a factor above 1, else "".
std::string formatGlyphNote(double glyph_factor);
// What goes above the scale bar: "grid 2 km", then the glyph note, either may be absent.
std::string formatScaleNotes(double grid_spacing_m, double glyph_factor);

HudReadout makeHudReadout(const SimFrame& frame, const QcTable& table, double body_length_m);

class Hud {
 public:
  Hud() = default;
  ~Hud();
  Hud(const Hud&) = delete;
  Hud& operator=(const Hud&) = delete;

  // Removes what an earlier build added and adds the HUD's props to `renderer`.
  void build(vtkRenderer* renderer, const HudOptions& options = {});
  void clear();
  // Recomputes the scale bar and the north arrow from the renderer's camera and size, and the
  // texts from `readout`. Call before every render; does nothing before build.
  void update(vtkRenderer* renderer, const HudReadout& readout);

  // What the last update showed.
  double scaleBarLength_m() const { return bar_m_; }
  double scaleBarLength_px() const { return bar_px_; }
  double northAngle_deg() const { return north_.angle_deg; }
  bool northReliable() const;

 private:
  void updateScaleBar(double metres_per_px);
  void updateNorthArrow();
  void add(vtkActor2D* prop);

  vtkSmartPointer<vtkRenderer> renderer_;
  HudOptions options_;
  std::vector<vtkSmartPointer<vtkActor2D>> props_;
  vtkSmartPointer<vtkActor2D> bar_;
  vtkSmartPointer<vtkTextActor> bar_label_;
  vtkSmartPointer<vtkActor2D> arrow_;
  vtkSmartPointer<vtkTextActor> arrow_label_;
  vtkSmartPointer<vtkTextActor> time_text_;
  vtkSmartPointer<vtkTextActor> speed_text_;
  vtkSmartPointer<vtkActor2D> warning_box_;
  vtkSmartPointer<vtkTextActor> warning_text_;
  vtkSmartPointer<vtkTextActor> glyph_text_;
  vtkSmartPointer<vtkTextActor> note_text_;
  double bar_m_ = 0.0;
  double bar_px_ = 0.0;
  NorthOnScreen north_;
  bool arrow_drawn_reliable_ = true;
  double arrow_drawn_deg_ = 1e300;  // the angle the arrow's shapes were built for
};

}  // namespace sharksim::render
