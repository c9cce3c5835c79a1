// How fast the tail is drawn beating when the track plays faster than real time. At x1000 a
// 1 Hz tail beat would be 1000 Hz on screen: far above what 60 frames/s can show, so the tail
// would flicker to random poses. The drawn beat is capped at kShownTailBeatCap_hz of wall
// clock; the plotted and exported frequencies stay the true ones (docs/locomotion.md).
#pragma once

namespace sharksim {

// Wall-clock beats per second the screen shows at most. At least the fastest true beat
// (2.25 Hz, a small shark at full speed), so real time is never slowed; at most a rate whose
// 4th harmonic (mode B's tail, 12 Hz here) stays below the 15 Hz a 30 frames/s window can show.
constexpr double kShownTailBeatCap_hz = 3.0;

// The factor the drawn tail-beat phase is scaled by at a playback rate, for a shark whose
// fastest beat is `f_max_hz` (its size class's, Table 4.1): 1 while rate x f_max stays within
// the cap, else cap / (rate x f_max). One factor for the whole track and rate, so the drawn
// phase is a function of clock time and rate alone: seeking shows what playing shows, and the
// beat still quickens with speed, in proportion.
double shownPhaseScale(double playback_rate, double f_max_hz, double cap_hz = kShownTailBeatCap_hz);

// What the frame call is told about the viewer (Simulation::frameAt).
struct FrameDisplay {
  double playback_rate = 1.0;  // clock seconds per wall second; 1 for stills and exports
};

}  // namespace sharksim
