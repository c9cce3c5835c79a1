#include "core/shark/Skeleton.h"

#include <glm/gtc/matrix_transform.hpp>

#include <functional>
#include <stdexcept>

#include "core/shark/SharkAnatomy.h"

namespace sharksim {
namespace {

using anatomy::Fin;

constexpr double kSpineBoneLength = 0.1;  // of L: ten equal bones from nose to tail tip

glm::dvec3 axisPoint(double s) {
  return {s, anatomy::bodySection(s).centre_y, 0.0};
}

// The spine bone whose 0.1 L segment holds s: a fin hangs from the vertebrae it sits on.
int spineAt(double s) {
  const int k = static_cast<int>(s / kSpineBoneLength);
  return bones::kSpine[k < 0 ? 0 : (k > 9 ? 9 : k)];
}

struct Builder {
  std::vector<Bone> bones{bones::kCount};
  std::vector<glm::dvec3> pivot{bones::kCount};  // model space, fractions of L

  void set(int i, std::string name, int parent, glm::dvec3 pivot_s, glm::dvec3 tail_s) {
    bones[i].name = std::move(name);
    bones[i].parent = parent;
    pivot[i] = pivot_s;
    bones[i].tail_m = tail_s - pivot_s;  // in L for now; scaled below
  }
};

}  // namespace

Skeleton::Skeleton(double body_length_m) : body_length_m_(body_length_m) {
  if (!(body_length_m > 0.0)) throw std::invalid_argument("body length must be positive");
  Builder b;
  b.set(bones::kRoot, "root", -1, axisPoint(anatomy::kRootS),
        axisPoint(anatomy::kRootS + kSpineBoneLength));
  // Head chain: spine[2] pivots at the root and points at the nose; spine[0] ends at the snout.
  // Tail chain: spine[3] pivots at the root; spine[9] ends at the tip of the upper caudal lobe.
  for (int k = 0; k < bones::kSpineCount; ++k) {
    const bool head = k < bones::kHeadChainCount;
    const double from = kSpineBoneLength * (head ? k + 1 : k);
    const double to = kSpineBoneLength * (head ? k : k + 1);
    int parent = bones::kRoot;
    if (head && k + 1 < bones::kHeadChainCount) parent = bones::kSpine[k + 1];
    if (!head && k > bones::kHeadChainCount) parent = bones::kSpine[k - 1];
    b.set(bones::kSpine[k], "spine_" + std::to_string(k), parent, axisPoint(from), axisPoint(to));
  }
  const char* side_name[2] = {".L", ".R"};
  for (int side : {bones::kLeft, bones::kRight}) {
    const anatomy::FinOutline pec =
        anatomy::finOutline(side == bones::kLeft ? Fin::PectoralLeft : Fin::PectoralRight);
    const std::string sn = side_name[side];
    b.set(bones::kPectoralConnect[side], "pectoral_connect" + sn, spineAt(pec.pivot.x),
          axisPoint(pec.pivot.x), pec.pivot);
    const int leaves[3] = {bones::kPectoralAlpha[side], bones::kPectoralCentre[side],
                           bones::kPectoralBeta[side]};
    const char* leaf_name[3] = {"pectoral_alpha", "pectoral_centre", "pectoral_beta"};
    for (int i = 0; i < 3; ++i) {
      b.set(leaves[i], leaf_name[i] + sn, bones::kPectoralConnect[side], pec.leaf_pivot[i],
            pec.leaf_tip[i]);
    }
    const anatomy::FinOutline pel =
        anatomy::finOutline(side == bones::kLeft ? Fin::PelvicLeft : Fin::PelvicRight);
    b.set(bones::kPelvic[side], "pelvic" + sn, spineAt(pel.pivot.x), pel.pivot, pel.tip);
  }
  const std::pair<int, Fin> median[4] = {{bones::kFirstDorsal, Fin::FirstDorsal},
                                         {bones::kSecondDorsal, Fin::SecondDorsal},
                                         {bones::kCaudalLower, Fin::Caudal},
                                         {bones::kAnal, Fin::Anal}};
  const char* median_name[4] = {"dorsal_1", "dorsal_2", "caudal_lower", "anal"};
  for (int i = 0; i < 4; ++i) {
    const anatomy::FinOutline f = anatomy::finOutline(median[i].second);
    b.set(median[i].first, median_name[i], spineAt(f.pivot.x), f.pivot, f.tip);
  }

  bones_ = std::move(b.bones);
  for (std::size_t i = 0; i < bones_.size(); ++i) {
    const int parent = bones_[i].parent;
    const glm::dvec3 parent_pivot = parent < 0 ? glm::dvec3(0.0) : b.pivot[parent];
    bones_[i].rest_translation_m = (b.pivot[i] - parent_pivot) * body_length_m;
    bones_[i].tail_m *= body_length_m;
  }
  finish();
}

void Skeleton::finish() {
  order_.clear();
  // Depth-first order, as the thesis's matrix stack traverses the hierarchy.
  std::function<void(int)> visit = [&](int i) {
    order_.push_back(i);
    for (int c = 0; c < boneCount(); ++c)
      if (bones_[c].parent == i) visit(c);
  };
  visit(bones::kRoot);
  rest_model_.assign(bones_.size(), glm::dmat4(1.0));
  for (int i : order_) {
    const Bone& bone = bones_[i];
    const glm::dmat4 local = glm::translate(glm::dmat4(1.0), bone.rest_translation_m) *
                             glm::mat4_cast(bone.rest_rotation);
    rest_model_[i] = bone.parent < 0 ? local : rest_model_[bone.parent] * local;
  }
  inverse_bind_.resize(bones_.size());
  for (std::size_t i = 0; i < bones_.size(); ++i) inverse_bind_[i] = glm::inverse(rest_model_[i]);
}

Skeleton Skeleton::fromBones(std::vector<Bone> bones, double body_length_m) {
  if (!(body_length_m > 0.0)) throw std::invalid_argument("body length must be positive");
  const Skeleton generated(body_length_m);
  if (bones.size() != generated.bones_.size()) {
    throw std::invalid_argument("rig has " + std::to_string(bones.size()) + " bones; expected " +
                                std::to_string(generated.bones_.size()) +
                                " named as in docs/shark-model.md");
  }
  // Put every bone at the index the generated rig gives its name, so bones:: constants,
  // locomotion and skin joints mean the same bones whatever order the file listed them in.
  std::vector<int> index_of(bones.size(), -1);  // file index -> our index
  for (std::size_t f = 0; f < bones.size(); ++f) {
    const int ours = generated.findBone(bones[f].name);
    if (ours < 0)
      throw std::invalid_argument("rig bone '" + bones[f].name + "' is not one SharkSim knows");
    index_of[f] = ours;
  }
  Skeleton rig = generated;
  for (std::size_t f = 0; f < bones.size(); ++f) {
    Bone bone = bones[f];
    if (bone.parent >= static_cast<int>(bones.size()))
      throw std::invalid_argument("rig bone '" + bone.name + "' has no parent " +
                                  std::to_string(bone.parent));
    bone.parent = bone.parent < 0 ? -1 : index_of[static_cast<std::size_t>(bone.parent)];
    rig.bones_[static_cast<std::size_t>(index_of[f])] = std::move(bone);
  }
  for (const Bone& bone : rig.bones_) {
    if (bone.name.empty()) throw std::invalid_argument("rig names a bone twice");
  }
  if (rig.bones_[bones::kRoot].parent != -1)
    throw std::invalid_argument("rig's root must have no parent");
  rig.finish();
  if (rig.order_.size() != rig.bones_.size()) {
    throw std::invalid_argument("rig bones do not form one tree under 'root'");
  }
  return rig;
}

double Skeleton::rootToNose_m() const {
  return restPivot_m(bones::kRoot).x;
}

int Skeleton::findBone(std::string_view name) const {
  for (int i = 0; i < boneCount(); ++i)
    if (bones_[i].name == name) return i;
  return -1;
}

void Skeleton::poseModelMatrices(const std::vector<glm::dquat>& delta,
                                 std::vector<glm::mat4>& out) const {
  if (delta.size() != bones_.size())
    throw std::invalid_argument("poseModelMatrices: one rotation per bone expected");
  thread_local std::vector<glm::dmat4> model;
  model.resize(bones_.size());
  for (int i : order_) {
    const Bone& bone = bones_[i];
    const glm::dmat4 local = glm::translate(glm::dmat4(1.0), bone.rest_translation_m) *
                             glm::mat4_cast(bone.rest_rotation * delta[i]);
    model[i] = bone.parent < 0 ? local : model[bone.parent] * local;
  }
  out.resize(bones_.size());
  for (std::size_t i = 0; i < bones_.size(); ++i) out[i] = glm::mat4(model[i]);
}

std::vector<glm::mat4> Skeleton::restPose() const {
  std::vector<glm::mat4> out;
  poseModelMatrices(std::vector<glm::dquat>(bones_.size(), glm::dquat(1.0, 0.0, 0.0, 0.0)), out);
  return out;
}

}  // namespace sharksim
