// A rigged, skinned shark from a glTF 2.0 file (.glb or .gltf, e.g. made in Blender) in place of
// the generated one (SPEC 8; docs/shark-model.md, "Bringing a Blender model back"). Read with
// VTK's vtkGLTFDocumentLoader; the result is the same Skeleton + SharkMesh pair the generated
// model gives, so locomotion, skinning and drawing take it unchanged.
#pragma once

#include <string>

#include "core/shark/SharkMesh.h"
#include "core/shark/Skeleton.h"

namespace sharksim::render {

struct LoadedShark {
  Skeleton skeleton;  // the file's rig, re-indexed to bones:: order
  SharkMesh mesh;     // skin joints in the skeleton's bone order
};

// Reads the first node that has both a mesh and a skin; all of that mesh's primitives (Blender
// writes one per material) are merged. The skin must hold exactly the 25 bones of
// docs/shark-model.md, named as there.
//
// - Bones: each joint's rest transform is its node's transform relative to the nearest ancestor
//   joint (the root joint's includes any non-joint ancestors, e.g. Blender's armature object),
//   so bone frames are the skin's model space. When the nodes are not at the bind pose (the
//   file was saved posed: the inverse bind matrices do not invert the nodes' transforms), the
//   rest pose is taken from the inverse bind matrices instead, so the rest pose reproduces the
//   mesh as it was bound. Bones may not be scaled or mirrored.
// - Scale: when the mesh's x extent (max - min) differs from body_length_m by more than 1e-6
//   of it, positions and bone translations are scaled about the origin so the extent is
//   body_length_m. Nothing is translated: the file should have the snout near x = 0.
// - Colours: COLOR_0 times the material's base colour factor, else the factor alone, else a
//   neutral grey-bronze; stored as sRGB bytes.
// - Normals: NORMAL, or area-weighted vertex normals when the file has none.
// - Skin: up to 4 influences per vertex remapped to bone order, weights normalised to sum 1 and
//   sorted largest first, unused slots joint 0 weight 0; inverse bind matrices recomputed from
//   the skeleton (they agree with the file's, or the skeleton was built from them).
// - part = Body, u = x / L, t = 0 (a file has no per-vertex part).
//
// Throws std::runtime_error starting with `path` and saying what is wrong: not a glTF file,
// truncated, no mesh, no skin, no triangles, a bone missing, unknown or doubled, data out of
// range. Checks every accessor's range before VTK reads the buffers, so a damaged file is an
// error, not a crash.
LoadedShark loadGltfShark(const std::string& path, double body_length_m);

}  // namespace sharksim::render
