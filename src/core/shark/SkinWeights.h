// Linear blend skinning (thesis eq. 2.9, SPEC 8): v' = sum_b w_b M_b B_b^-1 v.
#pragma once

#include <glm/mat4x4.hpp>

#include <vector>

#include "core/shark/SharkMesh.h"
#include "core/util/BigVector.h"

namespace sharksim {

class Skeleton;

// Weights of the generated mesh (docs/shark-model.md): along the body a smooth partition of
// unity over the spine bones (quadratic B-splines centred on the bones, at most 3 per vertex);
// fins bound to their fin bones, blended with the body's weights where they leave the body.
// Fills mesh.skin, inverse bind matrices included.
void bindSkin(SharkMesh& mesh, const Skeleton& skeleton);

// Skinned positions and normals, structure of arrays like SharkMesh. Reuse one across frames:
// skinMesh allocates only when the vertex or bone count changes.
struct SkinnedVertices {
  BigVector<float> x_m, y_m, z_m;
  BigVector<float> normal_x, normal_y, normal_z;  // renormalised
  std::vector<float> skinning_matrices;           // scratch: M_b B_b^-1, 16 floats per bone
};

// `bone_model_matrices`: M_b for every bone of the mesh's skin (Skeleton::poseModelMatrices).
// Normals go through the same blended matrix's linear part. Throws std::invalid_argument when
// the bone count does not match the skin.
void skinMesh(const SharkMesh& mesh, const std::vector<glm::mat4>& bone_model_matrices,
              SkinnedVertices& out);

}  // namespace sharksim
