#include "core/shark/SharkAnatomy.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>

namespace sharksim::anatomy {
namespace {

// Body outline, fractions of L, before the rounding of the snout. Widest (11.4% L) at the
// pectoral fins, deepest (12.8% L) under the first dorsal fin, a depressed head, a slender caudal
// peduncle (3.5% L deep at 0.76 L) and an axis that tapers to the tip of the upper caudal lobe.
struct Row {
  double s, half_width, top, bottom;
};
constexpr std::array<Row, 17> kBody{{
    {0.00, 0.0210, 0.0165, 0.0095},  //
    {0.04, 0.0310, 0.0240, 0.0140},  // eyes
    {0.10, 0.0410, 0.0360, 0.0230},  // mouth corners behind
    {0.18, 0.0500, 0.0460, 0.0310},  // gill slits
    {0.25, 0.0550, 0.0545, 0.0400},  // pectoral fins
    {0.30, 0.0570, 0.0605, 0.0470},  // root
    {0.36, 0.0565, 0.0660, 0.0550},  // first dorsal fin
    {0.42, 0.0535, 0.0680, 0.0600},  //
    {0.50, 0.0470, 0.0620, 0.0560},  // pelvic fins
    {0.58, 0.0385, 0.0510, 0.0460},  //
    {0.66, 0.0275, 0.0370, 0.0330},  // second dorsal, anal fin
    {0.72, 0.0180, 0.0250, 0.0210},  //
    {0.76, 0.0125, 0.0190, 0.0160},  // caudal peduncle
    {0.82, 0.0095, 0.0140, 0.0120},  // upper caudal lobe
    {0.90, 0.0065, 0.0090, 0.0075},  //
    {0.96, 0.0033, 0.0045, 0.0038},  //
    {1.00, 0.0000, 0.0000, 0.0000},  // tip
}};

// Monotone piecewise cubic (Fritsch-Carlson): no overshoot, so the widest and deepest sections
// stay at the table's rows and the outline never dents.
double pchip(double s, double Row::*column) {
  const std::size_t n = kBody.size();
  s = std::clamp(s, 0.0, 1.0);
  std::size_t k = 0;
  while (k + 2 < n && s > kBody[k + 1].s) ++k;
  auto slope = [&](std::size_t i) {
    return (kBody[i + 1].*column - kBody[i].*column) / (kBody[i + 1].s - kBody[i].s);
  };
  auto tangent = [&](std::size_t i) {
    if (i == 0) return slope(0);
    if (i == n - 1) return slope(n - 2);
    const double a = slope(i - 1), b = slope(i);
    if (a * b <= 0) return 0.0;
    const double ha = kBody[i].s - kBody[i - 1].s, hb = kBody[i + 1].s - kBody[i].s;
    return (2 * hb + ha + hb + 2 * ha) / ((2 * hb + ha) / a + (hb + 2 * ha) / b);
  };
  const double h = kBody[k + 1].s - kBody[k].s, u = (s - kBody[k].s) / h;
  const double y0 = kBody[k].*column, y1 = kBody[k + 1].*column;
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * y0 + (u3 - 2 * u2 + u) * h * tangent(k) + (-2 * u3 + 3 * u2) * y1 +
         (u3 - u2) * h * tangent(k + 1);
}

// The heterocercal tail: the vertebral axis bends up into the upper caudal lobe, smoothly
// (zero slope at 0.70 L), reaching 5% L above the trunk's axis at the tip (about 17 degrees).
double axisHeight(double s) {
  if (s <= 0.70) return 0.0;
  return 0.05 * std::pow((std::min(s, 1.0) - 0.70) / 0.30, 1.7);
}

double top(double s) {
  return axisHeight(s) + bodySection(s).half_height_top;
}
double bottom(double s) {
  return axisHeight(s) - bodySection(s).half_height_bottom;
}

// Lateral distance of the body surface at height y (a horizontal fin's root).
double surfaceHalfWidth(double s, double y) {
  const BodySection b = bodySection(s);
  const double dy = (y - b.centre_y) / (y >= b.centre_y ? b.half_height_top : b.half_height_bottom);
  return b.half_width * std::sqrt(std::max(0.0, 1.0 - dy * dy));
}

// Pectoral and pelvic fins, in the horizontal plane y = height (fins at zero hedral: the rig's
// rest pose; the locomotion tilts them, SPEC 9). q is the lateral distance from the midline.
FinOutline pairedFin(bool pectoral, bool left) {
  FinOutline f;
  const double s_mid = pectoral ? 0.225 : 0.495;
  const BodySection mid = bodySection(s_mid);
  const double height = mid.centre_y - (pectoral ? 0.55 : 0.72) * mid.half_height_bottom;
  const double zs = surfaceHalfWidth(s_mid, height);
  const double qb = (pectoral ? 0.6 : 0.5) * mid.half_width;  // base buried in the body
  f.plane_origin = {0.0, height, 0.0};
  f.plane_q = {0.0, 0.0, left ? 1.0 : -1.0};
  glm::dvec2 origin, insertion, apex, outer_mid, rear_tip, before_apex, after_apex;
  if (pectoral) {  // broad, triangular, swept back; anterior margin about 15% L
    origin = {0.195, qb}, insertion = {0.255, qb};
    apex = {0.300, zs + 0.110}, outer_mid = {0.293, zs + 0.064}, rear_tip = {0.288, zs + 0.018};
    before_apex = {0.290, zs + 0.101}, after_apex = {0.302, zs + 0.100};
    f.leading = {origin, {0.205, zs}, {0.242, zs + 0.058}, before_apex};
    f.inner = {insertion, {0.268, zs - 0.001}, rear_tip};
    f.root_thickness = 0.010;
  } else {  // smaller, behind the first dorsal fin, in front of the anal fin
    origin = {0.465, qb}, insertion = {0.525, qb};
    apex = {0.530, zs + 0.050}, outer_mid = {0.549, zs + 0.024}, rear_tip = {0.566, zs + 0.004};
    before_apex = {0.523, zs + 0.045}, after_apex = {0.536, zs + 0.044};
    f.leading = {origin, {0.471, zs}, {0.500, zs + 0.030}, before_apex};
    f.inner = {insertion, {0.548, zs - 0.004}, rear_tip};
    f.root_thickness = 0.007;
  }
  f.base = {origin, insertion};
  f.outer = {before_apex, apex, after_apex, outer_mid, rear_tip};  // a rounded apex
  f.pivot = finPoint(f, {s_mid, zs});
  f.tip = finPoint(f, apex);
  const glm::dvec2 leaf_pivots[3] = {{origin.x + 0.01, zs}, {s_mid, zs}, {insertion.x - 0.005, zs}};
  const glm::dvec2 leaf_tips[3] = {apex, outer_mid, rear_tip};
  for (int i = 0; i < 3; ++i) {
    f.leaf_pivot[i] = finPoint(f, leaf_pivots[i]);
    f.leaf_tip[i] = finPoint(f, leaf_tips[i]);
  }
  return f;
}

// Dorsal and anal fins in the midline plane z = 0, (p, q) = (x, y). `up` false for the anal fin.
FinOutline medianFin(double s_origin, double s_insertion, double s_apex, double height,
                     double s_rear_tip, bool up) {
  FinOutline f;
  auto surface = [&](double s) { return up ? top(s) : bottom(s); };
  auto buried = [&](double s) {
    const BodySection b = bodySection(s);
    return b.centre_y + (up ? 0.75 * b.half_height_top : -0.75 * b.half_height_bottom);
  };
  const double sign = up ? 1.0 : -1.0;
  const double s_mid = 0.5 * (s_origin + s_insertion);
  const glm::dvec2 apex{s_apex, surface(s_mid) + sign * height};
  const glm::dvec2 rear_tip{s_rear_tip, surface(s_rear_tip) + sign * 0.006};
  for (int i = 0; i <= 4; ++i) {
    const double s = s_origin + (s_insertion - s_origin) * i / 4.0;
    f.base.emplace_back(s, buried(s));
  }
  // Convex leading edge, raked back about 55 degrees; posterior margin sloping back and down,
  // slightly concave, ending in a free rear tip just clear of the back.
  const double s_lead = s_origin + 0.4 * (s_apex - s_origin);
  // The apex is rounded: the leading side stops short of it and the outer side runs over it.
  const glm::dvec2 before_apex{s_apex - 0.09 * height, apex.y - sign * 0.11 * height};
  const glm::dvec2 after_apex{s_apex + 0.12 * height, apex.y - sign * 0.09 * height};
  f.leading = {f.base.front(),
               {s_origin + 0.002, surface(s_origin + 0.002)},
               {s_lead, surface(s_lead) + sign * 0.52 * height},
               before_apex};
  const double s_post = s_apex + 0.4 * (s_rear_tip - s_apex);
  f.outer = {
      before_apex, apex, after_apex, {s_post, surface(s_post) + sign * 0.58 * height}, rear_tip};
  f.inner = {f.base.back(),
             {s_insertion + 0.3 * (s_rear_tip - s_insertion), surface(s_insertion) + sign * 0.002},
             rear_tip};
  f.pivot = {s_mid, surface(s_mid), 0.0};
  f.tip = {apex.x, apex.y, 0.0};
  return f;
}

// Heterocercal caudal fin, midline plane: between the vertebral axis above and the ventral
// margin below, both single-valued in x, so the fin is meshed in vertical strips that never fold.
FinOutline caudalFin() {
  FinOutline f;
  for (int i = 0; i <= 16; ++i) {
    const double s = kCaudalFromS + (kCaudalToS - kCaudalFromS) * i / 16.0;
    f.base.emplace_back(s, axisHeight(s));
    f.outer.emplace_back(s, caudalVentralMargin(s));
  }
  f.leading = {f.base.front(), f.outer.front()};
  f.inner = {f.base.back(), f.outer.back()};
  f.root_thickness = 1.4 * bodySection(kCaudalFromS).half_width;
  f.pivot = {0.745, axisHeight(0.745) - 0.5 * bodySection(0.745).half_height_bottom, 0.0};
  f.tip = {kCaudalLowerTip.x, kCaudalLowerTip.y, 0.0};
  return f;
}

}  // namespace

double caudalVentralMargin(double s) {
  // The ventral outline, front to back: the lower lobe's convex leading edge down to its tip,
  // its posterior margin up to the upper lobe, the upper lobe's ventral margin, the
  // subterminal notch, the terminal lobe, the tip. Depths below the rising axis, fractions of L.
  struct Knot {
    double s, y;
  };
  auto below = [](double s, double depth) { return Knot{s, axisHeight(s) - depth}; };
  const std::array<Knot, 11> knots{{
      below(kCaudalFromS, 0.8 * pchip(kCaudalFromS, &Row::bottom)),  // inside the peduncle
      {0.780, -0.042},
      {kCaudalLowerTip.x, kCaudalLowerTip.y},
      {0.857, -0.036},
      below(0.878, 0.029),
      below(0.906, 0.025),
      below(0.932, 0.017),  // subterminal notch
      below(0.952, 0.029),  // terminal lobe
      below(0.972, 0.020),
      below(0.986, 0.009),
      below(kCaudalToS, 0.0025),
  }};
  s = std::clamp(s, kCaudalFromS, kCaudalToS);
  std::size_t k = 0;
  while (k + 2 < knots.size() && s > knots[k + 1].s) ++k;
  // Cubic Hermite with Catmull-Rom slopes, limited so the lobe's tip stays a rounded point.
  auto slope = [&](std::size_t i) {
    if (i == 0 || i + 1 == knots.size()) return 0.0;
    const double d0 = (knots[i].y - knots[i - 1].y) / (knots[i].s - knots[i - 1].s);
    const double d1 = (knots[i + 1].y - knots[i].y) / (knots[i + 1].s - knots[i].s);
    return d0 * d1 <= 0 ? 0.0 : 0.5 * (d0 + d1);
  };
  const double h = knots[k + 1].s - knots[k].s, u = (s - knots[k].s) / h;
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * knots[k].y + (u3 - 2 * u2 + u) * h * slope(k) +
         (-2 * u3 + 3 * u2) * knots[k + 1].y + (u3 - u2) * h * slope(k + 1);
}

BodySection bodySection(double s) {
  // Rounded snout: sections scale like sqrt(s) at the tip (a paraboloid of 1-2% L radius),
  // then the factor approaches 1 by 0.05 L.
  const double nose = std::sqrt(1.0 - std::exp(-std::max(s, 0.0) / 0.012));
  BodySection b;
  b.centre_y = axisHeight(s);
  b.half_width = nose * pchip(s, &Row::half_width);
  b.half_height_top = nose * pchip(s, &Row::top);
  b.half_height_bottom = nose * pchip(s, &Row::bottom);
  return b;
}

double bodyRadiusRatio(const glm::dvec3& p) {
  const BodySection b = bodySection(p.x);
  const double dy = p.y - b.centre_y;
  const double hy = std::max(dy >= 0 ? b.half_height_top : b.half_height_bottom, 1e-4);
  const double hz = std::max(b.half_width, 1e-4);
  return std::sqrt((p.z / hz) * (p.z / hz) + (dy / hy) * (dy / hy));
}

FinOutline finOutline(Fin fin) {
  switch (fin) {
    case Fin::PectoralLeft:
      return pairedFin(true, true);
    case Fin::PectoralRight:
      return pairedFin(true, false);
    case Fin::PelvicLeft:
      return pairedFin(false, true);
    case Fin::PelvicRight:
      return pairedFin(false, false);
    // First dorsal midway between pectoral and pelvic fins; second almost as large, over the
    // anal fin's origin; anal fin much smaller (leopard shark descriptions, docs/shark-model.md).
    case Fin::FirstDorsal:
      return medianFin(0.310, 0.390, 0.362, 0.075, 0.418, true);
    case Fin::SecondDorsal:
      return medianFin(0.585, 0.655, 0.630, 0.062, 0.684, true);
    case Fin::Anal: {
      FinOutline f = medianFin(0.620, 0.670, 0.660, 0.034, 0.700, false);
      f.root_thickness = 0.005;
      return f;
    }
    case Fin::Caudal:
      return caudalFin();
  }
  return {};
}

glm::dvec3 finPoint(const FinOutline& fin, const glm::dvec2& pq) {
  return fin.plane_origin + pq.x * fin.plane_p + pq.y * fin.plane_q;
}

}  // namespace sharksim::anatomy
