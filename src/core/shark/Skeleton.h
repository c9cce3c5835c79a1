// The shark's rig (thesis 2.1.3, 4.3, 4.3.1; SPEC 8): a tree of bones, each a pivot with a rest
// translation and rotation relative to its parent. Model space: x from the nose (0) to the tail
// tip (L), y up, z toward the shark's left. Every rest rotation is the identity, so each bone's
// local axes are the model's: a lateral bend of a spine bone is a rotation about its local y, a
// fin's hedral angle a rotation about its local x (docs/shark-model.md gives the signs).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <string>
#include <string_view>
#include <vector>

namespace sharksim {

// Bone indices. The 10 spine bones run head -> tail; spine[0..2] form the head chain (root
// toward the nose) and spine[3..9] the tail chain (root toward the tail), all 0.1 L long.
namespace bones {
constexpr int kLeft = 0, kRight = 1;
constexpr int kRoot = 0;
constexpr int kSpineCount = 10;
constexpr int kHeadChainCount = 3;
inline constexpr int kSpine[kSpineCount] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
inline constexpr int kPectoralConnect[2] = {11, 15};  // spine -> fin base
inline constexpr int kPectoralAlpha[2] = {12, 16};    // leading edge (the alpha plane's front)
inline constexpr int kPectoralCentre[2] = {13, 17};   // between the alpha and beta planes
inline constexpr int kPectoralBeta[2] = {14, 18};     // rear (the beta plane's back)
inline constexpr int kPelvic[2] = {19, 20};
constexpr int kFirstDorsal = 21, kSecondDorsal = 22, kCaudalLower = 23, kAnal = 24;
constexpr int kCount = 25;
}  // namespace bones

struct Bone {
  std::string name;  // "root", "spine_0".."spine_9", "pectoral_alpha.L", ... (bones::)
  int parent = -1;
  glm::dvec3 rest_translation_m{0.0};  // pivot, in the parent's frame
  glm::dquat rest_rotation{1.0, 0.0, 0.0, 0.0};
  glm::dvec3 tail_m{0.0};  // the point the bone reaches to, in its own frame (for display)
};

class Skeleton {
 public:
  explicit Skeleton(double body_length_m = 1.0);  // throws std::invalid_argument if <= 0

  // A rig brought from elsewhere (a glTF model exported from Blender: loading it is the render
  // library's): the same 25 bone names as the generated rig, in any order, parents as indices
  // into `bones`, rest transforms in the parent's frame. Bones are re-indexed to bones:: order.
  // Locomotion's angles are about each bone's local axes, so the rig's rest axes should follow
  // the generated one's (x nose -> tail, y up, z left). Throws std::invalid_argument naming
  // the first problem.
  static Skeleton fromBones(std::vector<Bone> bones, double body_length_m);

  double bodyLength_m() const { return body_length_m_; }
  double rootToNose_m() const;  // distance from the snout tip to the root pivot along x
  int boneCount() const { return static_cast<int>(bones_.size()); }
  const Bone& bone(int i) const { return bones_[static_cast<std::size_t>(i)]; }
  const std::vector<Bone>& bones() const { return bones_; }
  int findBone(std::string_view name) const;  // -1 when absent

  // Depth first from the root, parents before children (the thesis's matrix stack order).
  const std::vector<int>& depthFirstOrder() const { return order_; }
  const std::vector<glm::dmat4>& restModelMatrices() const { return rest_model_; }
  const std::vector<glm::dmat4>& inverseBindMatrices() const { return inverse_bind_; }
  glm::dvec3 restPivot_m(int i) const { return glm::dvec3(rest_model_[i][3]); }

  // Model matrices of all bones when bone b's local rotation is rest_rotation * delta[b] (a
  // rotation about the bone's own pivot). `delta` has boneCount() entries; `out` is resized.
  void poseModelMatrices(const std::vector<glm::dquat>& delta, std::vector<glm::mat4>& out) const;
  std::vector<glm::mat4> restPose() const;

 private:
  void finish();  // depth-first order, rest and inverse bind matrices from bones_

  double body_length_m_;
  std::vector<Bone> bones_;
  std::vector<int> order_;
  std::vector<glm::dmat4> rest_model_, inverse_bind_;
};

}  // namespace sharksim
