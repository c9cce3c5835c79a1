// The thesis's display-only lift of knots for data without depth (thesis 4.1.2, SPEC 10): fixes
// on top of each other become distinguishable. Never used for tangents, speeds or kinematics.
#pragma once

namespace sharksim {

// Amplitude of the lift: well under the 1 m SPEC 10 allows, and under a leopard shark's body
// depth, so the path still reads as level swimming.
constexpr double kDisplayLiftAmplitude_m = 0.3;

// Lift at a location marker: a sine of the knot index, continuous between knots so the shark
// glides between lifted knots instead of stepping. lift(i) = 0.3 sin(i) at knot i.
double displayLift_m(double marker);

}  // namespace sharksim
