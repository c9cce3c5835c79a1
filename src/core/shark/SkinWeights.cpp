#include "core/shark/SkinWeights.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "core/shark/SharkAnatomy.h"
#include "core/shark/Skeleton.h"

namespace sharksim {
namespace {

struct Influence {
  int bone;
  double weight;
};

class Influences {
 public:
  void add(int bone, double weight) {
    if (weight <= 0.0) return;
    for (int i = 0; i < n_; ++i) {
      if (list_[i].bone == bone) {
        list_[i].weight += weight;
        return;
      }
    }
    if (n_ == static_cast<int>(list_.size())) throw std::logic_error("more than 8 influences");
    list_[n_++] = {bone, weight};
  }
  // The 4 largest, normalised so the float weights sum to 1 as closely as floats allow.
  void store(std::uint16_t* joints, float* weights) {
    std::sort(list_.begin(), list_.begin() + n_,
              [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
    int kept = 0;
    double sum = 0.0;
    for (int i = 0; i < n_ && kept < 4; ++i) {
      if (list_[i].weight < 1e-6) break;  // numerically nothing: keep the data clean
      sum += list_[i].weight;
      ++kept;
    }
    if (kept == 0) throw std::logic_error("a vertex without any bone");
    float rest = 1.0f;
    for (int i = 0; i < 4; ++i) {
      joints[i] = 0;
      weights[i] = 0.0f;
    }
    for (int i = kept - 1; i >= 1; --i) {
      joints[i] = static_cast<std::uint16_t>(list_[i].bone);
      weights[i] = static_cast<float>(list_[i].weight / sum);
      rest -= weights[i];
    }
    joints[0] = static_cast<std::uint16_t>(list_[0].bone);
    weights[0] = rest;
  }

 private:
  std::array<Influence, 8> list_{};
  int n_ = 0;
};

double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// Quadratic B-splines centred on the ten 0.1 L spine bones: C1-smooth, each vertex on at most
// three bones, weight 1/2-1/2 at a joint and 3/4 at a bone's middle. Splines past either end
// fold into the end bones, so the weights still sum to one at the snout and the tail tip.
void addSpine(Influences& w, double s, double scale) {
  constexpr double h = 0.1;
  const int centre = static_cast<int>(std::floor(s / h));
  for (int k = centre - 2; k <= centre + 2; ++k) {
    const double r = std::fabs(s - (k + 0.5) * h) / h;
    const double b = r < 0.5 ? 0.75 - r * r : (r < 1.5 ? 0.5 * (1.5 - r) * (1.5 - r) : 0.0);
    w.add(bones::kSpine[std::clamp(k, 0, bones::kSpineCount - 1)], scale * b);
  }
}

void finWeights(Influences& w, Fin part, double s, double y, double u, double outside) {
  using namespace bones;
  switch (part) {
    case Fin::PectoralLeft:
    case Fin::PectoralRight: {
      // The root follows the connecting bone; beyond the body the alpha, centre and beta bones
      // share the chord, so the alpha plane (front) and beta plane (back) can tilt apart.
      const int side = part == Fin::PectoralLeft ? kLeft : kRight;
      const double fin = smoothstep(0.95, 1.45, outside);
      w.add(kPectoralConnect[side], 1.0 - fin);
      w.add(kPectoralAlpha[side], fin * std::max(0.0, 1.0 - 2.0 * u));
      w.add(kPectoralCentre[side], fin * (1.0 - std::fabs(2.0 * u - 1.0)));
      w.add(kPectoralBeta[side], fin * std::max(0.0, 2.0 * u - 1.0));
      return;
    }
    case Fin::Caudal: {
      // The upper lobe holds the end of the vertebral column: spine bones. The lower lobe, the
      // only part reaching more than 3% L below the axis, has its own bone (thesis 4.3.1).
      const double depth = anatomy::bodySection(s).centre_y - y;
      const double lobe = smoothstep(0.03, 0.06, depth) * smoothstep(0.95, 1.5, outside);
      addSpine(w, s, 1.0 - lobe);
      w.add(kCaudalLower, lobe);
      return;
    }
    default:
      break;
  }
  int bone = kAnal;
  double from = 0.95, to = 1.6;  // the fin bone takes over within 0.6 body radii of the wall
  if (part == Fin::PelvicLeft) bone = kPelvic[kLeft], to = 1.45;
  if (part == Fin::PelvicRight) bone = kPelvic[kRight], to = 1.45;
  if (part == Fin::FirstDorsal) bone = kFirstDorsal;
  if (part == Fin::SecondDorsal) bone = kSecondDorsal;
  const double fin = smoothstep(from, to, outside);
  addSpine(w, s, 1.0 - fin);
  w.add(bone, fin);
}

}  // namespace

void bindSkin(SharkMesh& mesh, const Skeleton& skeleton) {
  if (skeleton.boneCount() != bones::kCount)
    throw std::invalid_argument("bindSkin: the generated mesh needs the generated skeleton");
  if (std::fabs(skeleton.bodyLength_m() - mesh.body_length_m) > 1e-9 * mesh.body_length_m)
    throw std::invalid_argument("bindSkin: the skeleton and the mesh differ in body length");
  const std::size_t n = mesh.vertexCount();
  const double L = mesh.body_length_m;
  mesh.skin.joints.assign(4 * n, 0);
  mesh.skin.weights.assign(4 * n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3 p = glm::dvec3(mesh.x_m[i], mesh.y_m[i], mesh.z_m[i]) / L;
    Influences w;
    if (mesh.part[i].isBody()) {
      addSpine(w, p.x, 1.0);
    } else {
      finWeights(w, mesh.part[i].fin(), p.x, p.y, mesh.u[i], anatomy::bodyRadiusRatio(p));
    }
    w.store(&mesh.skin.joints[4 * i], &mesh.skin.weights[4 * i]);
  }
  mesh.skin.inverse_bind_matrices = skeleton.inverseBindMatrices();
}

}  // namespace sharksim
