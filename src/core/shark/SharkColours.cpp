// Leopard shark colours: "grey or bronzy-grey above, white below, with bold, large, broad black
// saddle-marks ... and scattered large black spots" (Compagno, FAO species catalogue). The
// pattern is fixed (a seeded generator of our own), so every build draws the same shark.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/shark/MeshDraft.h"
#include "core/util/Angles.h"

namespace sharksim::detail {
namespace {

struct Colour {
  double r, g, b;
};
constexpr Colour kBack{124, 117, 102};   // grey-bronze
constexpr Colour kFlank{166, 163, 156};  // silvery lower flank
constexpr Colour kBelly{236, 233, 226};  // whitish, plain
constexpr Colour kSaddle{38, 34, 31};    // black saddles
constexpr Colour kSpot{46, 41, 37};      // black spots

Colour mix(const Colour& a, const Colour& b, double w) {
  return {a.r + (b.r - a.r) * w, a.g + (b.g - a.g) * w, a.b + (b.b - a.b) * w};
}

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

Rgb toRgb(const Colour& c) {
  auto q = [](double v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
  };
  return {q(c.r), q(c.g), q(c.b)};
}

// Saddles across the back from behind the eyes to the caudal fin, narrowing toward the tail.
constexpr std::array<double, 14> kSaddleS{0.075, 0.140, 0.205, 0.270, 0.335, 0.405, 0.475,
                                          0.540, 0.605, 0.670, 0.735, 0.800, 0.870, 0.935};
double saddleHalfWidth(double s) {
  return 0.0210 - 0.0095 * s;
}

// How dark the saddle pattern is at s, at height h = sin(theta) on the section (1 = midline):
// broad across the back, tapering down the upper flank, gone above the lateral midline. (Adults'
// saddles have lighter centres; at this mesh resolution that detail would only alias.)
double saddle(double s, double h, double theta) {
  constexpr double h_min = 0.12;
  if (h <= h_min) return 0.0;
  const double reach = std::pow((h - h_min) / (1.0 - h_min), 0.8);
  double dark = 0.0;
  for (std::size_t k = 0; k < kSaddleS.size(); ++k) {
    const double kk = static_cast<double>(k);
    const double wobble = 0.0015 * std::sin(4.0 * theta + 1.7 * kk);
    const double hw =
        saddleHalfWidth(kSaddleS[k]) * (0.9 + 0.2 * std::sin(2.3 * kk)) * (0.55 + 0.45 * reach);
    const double d = std::fabs(s - kSaddleS[k] - wobble);
    dark = std::max(dark, 1.0 - smoothstep(0.55 * hw, 1.2 * hw, d));
  }
  return dark * smoothstep(h_min, h_min + 0.25, h);
}

struct Spot {
  double s, theta, radius;
};

// splitmix64: the same numbers on every platform, unlike std:: distributions.
struct Generator {
  std::uint64_t state;
  double next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
};

// Spots on the flanks: one or two per side in each gap between saddles, and sometimes one
// under a saddle's end, as if the saddle broke up.
const std::vector<Spot>& spots() {
  static const std::vector<Spot> list = [] {
    std::vector<Spot> out;
    Generator g{20130601};
    auto add = [&](int side, double s, double h, double radius) {
      const double theta = side == 0 ? std::asin(h) : kPi - std::asin(h);
      out.push_back({s, theta, radius * (1.0 - 0.45 * s)});
    };
    for (std::size_t k = 0; k + 1 < kSaddleS.size(); ++k) {
      const double gap_from = kSaddleS[k] + saddleHalfWidth(kSaddleS[k]);
      const double gap_to = kSaddleS[k + 1] - saddleHalfWidth(kSaddleS[k + 1]);
      for (int side = 0; side < 2; ++side) {
        const int count = 1 + (g.next() < 0.4 ? 1 : 0);
        for (int n = 0; n < count; ++n) {
          const double s = gap_from + (0.25 + 0.5 * g.next()) * (gap_to - gap_from);
          add(side, s, -0.35 + 0.65 * g.next(), 0.014 + 0.006 * g.next());
        }
        if (g.next() < 0.5)
          add(side, kSaddleS[k + 1], -0.2 + 0.2 * g.next(), 0.013 + 0.004 * g.next());
      }
    }
    return out;
  }();
  return list;
}

double spotted(double s, double theta, double radius_of_section) {
  double dark = 0.0;
  for (const Spot& spot : spots()) {
    const double ds = s - spot.s;
    if (std::fabs(ds) > 2 * spot.radius) continue;
    double dtheta = std::remainder(theta - spot.theta, 2 * kPi);
    const double d = std::hypot(ds, dtheta * radius_of_section);
    dark = std::max(dark, 1.0 - smoothstep(0.3 * spot.radius, 1.2 * spot.radius, d));
  }
  return dark;
}

Colour countershaded(double h) {
  const Colour upper = mix(kFlank, kBack, smoothstep(-0.1, 0.55, h));
  return mix(kBelly, upper, smoothstep(-0.55, -0.15, h));
}

}  // namespace

Rgb bodyColour(double s, double theta) {
  const double h = std::sin(theta);
  Colour c = countershaded(h);
  const anatomy::BodySection b = anatomy::bodySection(s);
  const double r = 0.5 * (b.half_width + (h >= 0 ? b.half_height_top : b.half_height_bottom));
  const double dark = std::max(saddle(s, h, theta), spotted(s, theta, r));
  c = mix(c, h > 0.2 ? kSaddle : kSpot, 0.92 * dark);
  return toRgb(c);
}

Rgb finColour(anatomy::Fin fin, const glm::dvec3& p, bool upper) {
  using anatomy::Fin;
  const anatomy::BodySection b = anatomy::bodySection(p.x);
  switch (fin) {
    case Fin::PectoralLeft:
    case Fin::PectoralRight:
    case Fin::PelvicLeft:
    case Fin::PelvicRight: {
      if (!upper) return toRgb(mix(kBelly, kFlank, 0.15));
      // Darker toward the free edges, as the fins of many houndsharks are.
      const double out = std::fabs(p.z) - b.half_width;
      return toRgb(mix(kBack, kSaddle, 0.25 * smoothstep(0.02, 0.12, out)));
    }
    case Fin::FirstDorsal:
    case Fin::SecondDorsal: {
      // The saddles reach up onto the fin's base; the fin itself a little darker than the back.
      const double above = p.y - (b.centre_y + b.half_height_top);
      const double dark = saddle(p.x, 1.0, kPi / 2) * (1.0 - smoothstep(0.0, 0.03, above));
      return toRgb(mix(mix(kBack, kSaddle, 0.12), kSaddle, 0.9 * dark));
    }
    case Fin::Anal:
      return toRgb(mix(kFlank, kBack, 0.35));
    case Fin::Caudal: {
      // Dark bars continue across the upper lobe; the lower lobe is paler.
      const double below = b.centre_y - p.y;
      const Colour base = mix(kBack, kFlank, smoothstep(0.01, 0.06, below));
      const double bar = saddle(p.x, 1.0, kPi / 2) * (1.0 - smoothstep(0.012, 0.03, below));
      return toRgb(mix(base, kSaddle, 0.85 * bar));
    }
  }
  return toRgb(kBack);
}

}  // namespace sharksim::detail
