// The rigged shark as binary glTF 2.0 (.glb): one mesh primitive (POSITION, NORMAL, COLOR_0,
// JOINTS_0, WEIGHTS_0, indices), a skin with the skeleton's joints and inverse bind matrices,
// and the bone hierarchy as nodes, so Blender and other tools open it as a rigged model.
#pragma once

#include <iosfwd>
#include <string>

namespace sharksim {

class Skeleton;
struct SharkMesh;

// The whole .glb file in memory. Throws std::invalid_argument when the mesh has no skin or its
// skin does not match the skeleton.
std::string encodeGlb(const SharkMesh& mesh, const Skeleton& skeleton);

// Writes encodeGlb(...) to `out` (open it in binary mode, e.g. AtomicFile's stream).
void writeGlb(std::ostream& out, const SharkMesh& mesh, const Skeleton& skeleton);

}  // namespace sharksim
