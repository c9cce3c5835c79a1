// The view a track opens in, from its scale (docs/render.md, "Defaults from the track's scale").
//
// An AUV-followed shark's fixes are a body length or two apart: the thesis's chase camera shows
// it swimming among them. An Argos seal's are hundreds of body lengths apart: behind it one
// sees a single straight line to the horizon, so such tracks open in the map view, wide enough
// for about ten fixes, with the animal drawn enlarged as a symbol.
#pragma once

#include "core/track/QcTable.h"
#include "render/CameraRig.h"

namespace sharksim::render {

// Fixes further apart than this many body lengths (median step) open in the map view.
inline constexpr double kMapViewSpacing_bl = 20.0;

struct ViewDefaults {
  CameraMode mode = CameraMode::Follow;
  CameraView view;  // the map view's span scaled to the track
};

ViewDefaults chooseViewDefaults(const QcTable& table, double body_length_m);

}  // namespace sharksim::render
