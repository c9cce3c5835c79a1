// Follows the glTF 2.0 specification (Khronos, 2.0.1): GLB header and chunks 4-byte aligned,
// the JSON chunk padded with spaces and the BIN chunk with zeros; one tightly packed buffer view
// per accessor (so no byteStride is needed), vertex attribute views targeted at ARRAY_BUFFER,
// the index view at ELEMENT_ARRAY_BUFFER, the inverse bind matrices' view without a target.
#include "core/shark/GltfWriter.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <vector>

#include "core/Version.h"
#include "core/shark/SharkMesh.h"
#include "core/shark/Skeleton.h"

namespace sharksim {
namespace {

using nlohmann::json;

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;
constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A, kChunkBin = 0x004E4942;
// The BIN chunk is little endian; vertex arrays are copied as they lie in memory.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "GLB export assumes a little-endian host");

class GltfBuilder {
 public:
  // Appends a buffer view holding `bytes` and an accessor over all of it; returns the accessor.
  int addAccessor(const void* data, std::size_t bytes, int component_type, std::size_t count,
                  const char* type, int target) {
    while (bin_.size() % 4 != 0) bin_.push_back('\0');  // every view starts 4-byte aligned
    json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", bytes}};
    if (target != 0) view["target"] = target;
    bin_.append(static_cast<const char*>(data), bytes);
    views_.push_back(view);
    accessors_.push_back({{"bufferView", views_.size() - 1},
                          {"byteOffset", 0},
                          {"componentType", component_type},
                          {"count", count},
                          {"type", type}});
    return static_cast<int>(accessors_.size() - 1);
  }
  json& accessor(int i) { return accessors_[static_cast<std::size_t>(i)]; }
  std::string& bin() { return bin_; }
  json views() const { return views_; }
  json accessors() const { return accessors_; }

 private:
  std::string bin_;
  json views_ = json::array(), accessors_ = json::array();
};

// glTF's COLOR_0 is linear; the mesh keeps sRGB bytes.
float srgbToLinear(std::uint8_t c) {
  const double v = c / 255.0;
  return static_cast<float>(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
}

template <class T>
void putLittleEndian(std::string& out, T value) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<char>((static_cast<std::uint64_t>(value) >> (8 * i)) & 0xFF));
}

json boneNodes(const Skeleton& skeleton) {
  json nodes = json::array();
  for (int i = 0; i < skeleton.boneCount(); ++i) {
    const Bone& b = skeleton.bone(i);
    json node = {
        {"name", b.name},
        {"translation", {b.rest_translation_m.x, b.rest_translation_m.y, b.rest_translation_m.z}}};
    const glm::dquat q = b.rest_rotation;
    if (q != glm::dquat(1.0, 0.0, 0.0, 0.0)) node["rotation"] = {q.x, q.y, q.z, q.w};
    json children = json::array();
    for (int c = 0; c < skeleton.boneCount(); ++c)
      if (skeleton.bone(c).parent == i) children.push_back(c);
    if (!children.empty()) node["children"] = children;
    nodes.push_back(node);
  }
  return nodes;
}

}  // namespace

std::string encodeGlb(const SharkMesh& mesh, const Skeleton& skeleton) {
  const std::size_t n = mesh.vertexCount();
  const std::size_t bones = static_cast<std::size_t>(skeleton.boneCount());
  if (mesh.skin.joints.size() != 4 * n || mesh.skin.weights.size() != 4 * n ||
      mesh.skin.inverse_bind_matrices.size() != bones)
    throw std::invalid_argument("encodeGlb: the mesh's skin does not match the skeleton");
  if (n == 0 || n >= std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("encodeGlb: vertex count out of range");

  GltfBuilder g;
  std::vector<float> v3(3 * n);
  auto interleave = [&](const BigVector<float>& a, const BigVector<float>& b,
                        const BigVector<float>& c) {
    for (std::size_t i = 0; i < n; ++i)
      v3[3 * i] = a[i], v3[3 * i + 1] = b[i], v3[3 * i + 2] = c[i];
  };
  interleave(mesh.x_m, mesh.y_m, mesh.z_m);
  const int position = g.addAccessor(v3.data(), v3.size() * 4, kFloat, n, "VEC3", kArrayBuffer);
  json lo = json::array(), hi = json::array();
  for (int c = 0; c < 3; ++c) {  // min/max are required for POSITION, and must be exact
    float mn = v3[c], mx = v3[c];
    for (std::size_t i = 0; i < n; ++i)
      mn = std::min(mn, v3[3 * i + c]), mx = std::max(mx, v3[3 * i + c]);
    lo.push_back(mn);
    hi.push_back(mx);
  }
  g.accessor(position)["min"] = lo;
  g.accessor(position)["max"] = hi;
  interleave(mesh.normal_x, mesh.normal_y, mesh.normal_z);
  const int normal = g.addAccessor(v3.data(), v3.size() * 4, kFloat, n, "VEC3", kArrayBuffer);
  for (std::size_t i = 0; i < 3 * n; ++i) v3[i] = srgbToLinear(mesh.rgb[i]);
  const int colour = g.addAccessor(v3.data(), v3.size() * 4, kFloat, n, "VEC3", kArrayBuffer);
  const int joints =
      g.addAccessor(mesh.skin.joints.data(), 8 * n, kUnsignedShort, n, "VEC4", kArrayBuffer);
  const int weights =
      g.addAccessor(mesh.skin.weights.data(), 16 * n, kFloat, n, "VEC4", kArrayBuffer);
  const int indices = g.addAccessor(mesh.triangles.data(), 4 * mesh.triangles.size(), kUnsignedInt,
                                    mesh.triangles.size(), "SCALAR", kElementArrayBuffer);
  std::vector<float> ibm(16 * bones);
  for (std::size_t b = 0; b < bones; ++b)
    for (int c = 0; c < 4; ++c)  // column-major, as glTF and GLM both store matrices
      for (int r = 0; r < 4; ++r)
        ibm[16 * b + 4 * c + r] = static_cast<float>(mesh.skin.inverse_bind_matrices[b][c][r]);
  const int inverse_bind = g.addAccessor(ibm.data(), ibm.size() * 4, kFloat, bones, "MAT4", 0);

  json nodes = boneNodes(skeleton);
  const std::size_t mesh_node = nodes.size();
  nodes.push_back(
      {{"name", "leopard_shark"},
       {"mesh", 0},
       {"skin", 0},
       {"extras",
        {{"body_length_m", mesh.body_length_m}, {"root_to_nose_m", skeleton.rootToNose_m()}}}});
  json joint_list = json::array();
  for (std::size_t b = 0; b < bones; ++b) joint_list.push_back(b);
  while (g.bin().size() % 4 != 0) g.bin().push_back('\0');

  const json doc = {
      {"asset", {{"version", "2.0"}, {"generator", std::string("SharkSim ") + SHARKSIM_VERSION}}},
      {"scene", 0},
      {"scenes", {{{"name", "shark"}, {"nodes", {bones::kRoot, mesh_node}}}}},
      {"nodes", nodes},
      {"skins",
       {{{"name", "shark_rig"},
         {"inverseBindMatrices", inverse_bind},
         {"skeleton", bones::kRoot},
         {"joints", joint_list}}}},
      {"meshes",
       {{{"name", "leopard_shark"},
         {"primitives",
          {{{"attributes",
             {{"POSITION", position},
              {"NORMAL", normal},
              {"COLOR_0", colour},
              {"JOINTS_0", joints},
              {"WEIGHTS_0", weights}}},
            {"indices", indices},
            {"material", 0},
            {"mode", 4}}}}}}},
      {"materials",
       {{{"name", "leopard_shark_skin"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {1.0, 1.0, 1.0, 1.0}},
           {"metallicFactor", 0.0},
           {"roughnessFactor", 0.6}}}}}},
      {"buffers", {{{"byteLength", g.bin().size()}}}},
      {"bufferViews", g.views()},
      {"accessors", g.accessors()},
  };
  std::string text = doc.dump();
  while (text.size() % 4 != 0) text.push_back(' ');

  std::string out;
  const std::size_t total = 12 + 8 + text.size() + 8 + g.bin().size();
  if (total > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("encodeGlb: model larger than a GLB file can hold (4 GiB)");
  out.reserve(total);
  putLittleEndian<std::uint32_t>(out, kGlbMagic);
  putLittleEndian<std::uint32_t>(out, 2);
  putLittleEndian<std::uint32_t>(out, static_cast<std::uint32_t>(total));
  putLittleEndian<std::uint32_t>(out, static_cast<std::uint32_t>(text.size()));
  putLittleEndian<std::uint32_t>(out, kChunkJson);
  out += text;
  putLittleEndian<std::uint32_t>(out, static_cast<std::uint32_t>(g.bin().size()));
  putLittleEndian<std::uint32_t>(out, kChunkBin);
  out += g.bin();
  return out;
}

void writeGlb(std::ostream& out, const SharkMesh& mesh, const Skeleton& skeleton) {
  const std::string bytes = encodeGlb(mesh, skeleton);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace sharksim
