// The .glb export checked against the glTF 2.0 specification by a small validator of our own
// (Debian has no glTF validator): container layout, JSON, accessors, skin and node tree.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <cstring>
#include <functional>
#include <sstream>

#include "core/shark/GltfWriter.h"
#include "core/shark/SharkMesh.h"
#include "core/shark/Skeleton.h"

namespace sharksim {
namespace {

using nlohmann::json;

std::uint32_t u32(const std::string& b, std::size_t at) {
  std::uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

struct Glb {
  json doc;
  std::string bin;
};

// Parses and checks the container (spec section 4.4): 12-byte header, a JSON chunk padded with
// spaces, a BIN chunk padded with zeros, every chunk 4-byte aligned.
Glb parseGlb(const std::string& file) {
  Glb g;
  EXPECT_GE(file.size(), 28u);
  EXPECT_EQ(u32(file, 0), 0x46546C67u) << "magic glTF";
  EXPECT_EQ(u32(file, 4), 2u) << "version";
  EXPECT_EQ(u32(file, 8), file.size()) << "length";
  const std::uint32_t json_length = u32(file, 12);
  EXPECT_EQ(u32(file, 16), 0x4E4F534Au) << "JSON chunk first";
  EXPECT_EQ(json_length % 4, 0u);
  const std::string text = file.substr(20, json_length);
  const std::size_t end = text.find_last_not_of(' ');
  EXPECT_GE(end + 4, text.size()) << "at most 3 padding spaces";
  g.doc = json::parse(text);
  const std::size_t bin_at = 20 + json_length;
  const std::uint32_t bin_length = u32(file, bin_at);
  EXPECT_EQ(u32(file, bin_at + 4), 0x004E4942u) << "BIN chunk second";
  EXPECT_EQ(bin_length % 4, 0u);
  EXPECT_EQ(bin_at + 8 + bin_length, file.size());
  g.bin = file.substr(bin_at + 8, bin_length);
  return g;
}

int componentSize(int type) {
  return type == 5126 || type == 5125 ? 4 : (type == 5123 ? 2 : 1);
}
int components(const std::string& t) {
  return t == "SCALAR" ? 1
         : t == "VEC2" ? 2
         : t == "VEC3" ? 3
         : t == "VEC4" ? 4
         : t == "MAT4" ? 16
                       : 0;
}

// Accessor data as doubles, after checking it lies inside its view and buffer, aligned.
std::vector<double> read(const Glb& g, int index, int want_type, const char* want_kind) {
  const json& a = g.doc["accessors"][index];
  EXPECT_EQ(a["componentType"].get<int>(), want_type);
  EXPECT_EQ(a["type"].get<std::string>(), want_kind);
  const json& view = g.doc["bufferViews"][a["bufferView"].get<int>()];
  const std::size_t view_offset = view.value("byteOffset", 0u), offset = a.value("byteOffset", 0u);
  const std::size_t size = componentSize(want_type), count = a["count"].get<std::size_t>();
  const std::size_t element = size * components(want_kind);
  EXPECT_EQ((view_offset + offset) % size, 0u) << "component alignment";
  EXPECT_FALSE(view.contains("byteStride")) << "one tightly packed accessor per view";
  EXPECT_LE(offset + count * element, view["byteLength"].get<std::size_t>());
  EXPECT_LE(view_offset + view["byteLength"].get<std::size_t>(),
            g.doc["buffers"][0]["byteLength"].get<std::size_t>());
  std::vector<double> out(count * components(want_kind));
  const char* p = g.bin.data() + view_offset + offset;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (want_type == 5126) {
      float f;
      std::memcpy(&f, p + 4 * i, 4);
      out[i] = f;
    } else if (want_type == 5125) {
      out[i] = u32(std::string(p + 4 * i, 4), 0);
    } else {
      std::uint16_t s;
      std::memcpy(&s, p + 2 * i, 2);
      out[i] = s;
    }
  }
  return out;
}

int target(const Glb& g, int accessor) {
  const json& view = g.doc["bufferViews"][g.doc["accessors"][accessor]["bufferView"].get<int>()];
  return view.value("target", 0);
}

glm::dmat4 localMatrix(const json& node) {
  glm::dmat4 m(1.0);
  if (node.contains("translation")) {
    const auto& t = node["translation"];
    m = glm::translate(m, glm::dvec3(t[0], t[1], t[2]));
  }
  if (node.contains("rotation")) {
    const auto& q = node["rotation"];
    m = m * glm::mat4_cast(glm::dquat(q[3], q[0], q[1], q[2]));
  }
  return m;
}

class GltfWriter : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    skeleton_ = new Skeleton(1.2);
    mesh_ = new SharkMesh(buildSkinnedSharkMesh(*skeleton_, 6000));
    file_ = new std::string(encodeGlb(*mesh_, *skeleton_));
  }
  static void TearDownTestSuite() { delete skeleton_, delete mesh_, delete file_; }
  static Skeleton* skeleton_;
  static SharkMesh* mesh_;
  static std::string* file_;
};
Skeleton* GltfWriter::skeleton_ = nullptr;
SharkMesh* GltfWriter::mesh_ = nullptr;
std::string* GltfWriter::file_ = nullptr;

TEST_F(GltfWriter, ContainerAndAsset) {
  const Glb g = parseGlb(*file_);
  EXPECT_EQ(g.doc["asset"]["version"], "2.0");
  ASSERT_EQ(g.doc["buffers"].size(), 1u);
  EXPECT_FALSE(g.doc["buffers"][0].contains("uri")) << "GLB-stored buffer";
  const std::size_t declared = g.doc["buffers"][0]["byteLength"];
  EXPECT_LE(declared, g.bin.size());
  EXPECT_GE(declared + 3, g.bin.size());
  for (const json& view : g.doc["bufferViews"])
    EXPECT_EQ(view["byteOffset"].get<std::size_t>() % 4, 0u);
  std::ostringstream out;
  writeGlb(out, *mesh_, *skeleton_);
  EXPECT_EQ(out.str(), *file_);
}

TEST_F(GltfWriter, MeshPrimitive) {
  const Glb g = parseGlb(*file_);
  ASSERT_EQ(g.doc["meshes"].size(), 1u);
  const json& prim = g.doc["meshes"][0]["primitives"][0];
  EXPECT_EQ(prim.value("mode", 4), 4);
  const json& at = prim["attributes"];
  const std::size_t n = mesh_->vertexCount();
  const auto pos = read(g, at["POSITION"], 5126, "VEC3");
  const auto nrm = read(g, at["NORMAL"], 5126, "VEC3");
  const auto col = read(g, at["COLOR_0"], 5126, "VEC3");
  const auto joints = read(g, at["JOINTS_0"], 5123, "VEC4");
  const auto weights = read(g, at["WEIGHTS_0"], 5126, "VEC4");
  const auto idx = read(g, prim["indices"], 5125, "SCALAR");
  for (const char* name : {"POSITION", "NORMAL", "COLOR_0", "JOINTS_0", "WEIGHTS_0"}) {
    EXPECT_EQ(g.doc["accessors"][at[name].get<int>()]["count"].get<std::size_t>(), n) << name;
    EXPECT_EQ(target(g, at[name]), 34962) << name << ": ARRAY_BUFFER";
  }
  EXPECT_EQ(target(g, prim["indices"]), 34963);
  ASSERT_EQ(idx.size(), mesh_->triangles.size());
  EXPECT_EQ(idx.size() % 3, 0u);
  for (double i : idx) ASSERT_LT(i, n);
  // POSITION's min and max are required and must be the data's exactly.
  const json& pa = g.doc["accessors"][at["POSITION"].get<int>()];
  for (int c = 0; c < 3; ++c) {
    double lo = pos[c], hi = pos[c];
    for (std::size_t i = 0; i < n; ++i)
      lo = std::min(lo, pos[3 * i + c]), hi = std::max(hi, pos[3 * i + c]);
    EXPECT_EQ(pa["min"][c].get<double>(), lo);
    EXPECT_EQ(pa["max"][c].get<double>(), hi);
  }
  EXPECT_NEAR(pa["max"][0].get<double>(), 1.2, 0.012) << "body length 1.2 m";
  const std::size_t joint_count = g.doc["skins"][0]["joints"].size();
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(pos[3 * i + 1], mesh_->y_m[i]);
    const double len = std::sqrt(nrm[3 * i] * nrm[3 * i] + nrm[3 * i + 1] * nrm[3 * i + 1] +
                                 nrm[3 * i + 2] * nrm[3 * i + 2]);
    ASSERT_NEAR(len, 1.0, 1e-5) << "unit normals";
    for (int c = 0; c < 3; ++c) ASSERT_TRUE(col[3 * i + c] >= 0 && col[3 * i + c] <= 1);
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      ASSERT_LT(joints[4 * i + k], joint_count);
      ASSERT_GE(weights[4 * i + k], 0.0);
      if (weights[4 * i + k] == 0) {
        EXPECT_EQ(joints[4 * i + k], 0) << "unused joints are 0";
      }
      sum += weights[4 * i + k];
    }
    ASSERT_NEAR(sum, 1.0, 1e-6);
  }
  // COLOR_0 is linear: sRGB 128 becomes about 0.216.
  EXPECT_NEAR(col[0], std::pow((mesh_->rgb[0] / 255.0 + 0.055) / 1.055, 2.4), 1e-6);
}

TEST_F(GltfWriter, SkinAndNodeTree) {
  const Glb g = parseGlb(*file_);
  const json& nodes = g.doc["nodes"];
  const json& skin = g.doc["skins"][0];
  ASSERT_EQ(skin["joints"].size(), static_cast<std::size_t>(skeleton_->boneCount()));
  // Every node has at most one parent and no cycles.
  std::vector<int> parent(nodes.size(), -1);
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (int c : nodes[i].value("children", std::vector<int>{})) {
      ASSERT_LT(static_cast<std::size_t>(c), nodes.size());
      EXPECT_EQ(parent[c], -1) << "node " << c << " has two parents";
      parent[c] = static_cast<int>(i);
    }
  for (int root : g.doc["scenes"][g.doc.value("scene", 0)]["nodes"]) EXPECT_EQ(parent[root], -1);
  const int mesh_node = [&] {
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (nodes[i].contains("mesh")) return static_cast<int>(i);
    return -1;
  }();
  ASSERT_GE(mesh_node, 0);
  EXPECT_EQ(nodes[mesh_node]["skin"], 0);
  EXPECT_EQ(parent[mesh_node], -1) << "the skinned mesh's node sits at the scene root";
  EXPECT_EQ(skin["skeleton"].get<int>(), bones::kRoot);
  // Inverse bind matrices invert each joint's global rest transform.
  const auto ibm = read(g, skin["inverseBindMatrices"], 5126, "MAT4");
  EXPECT_EQ(target(g, skin["inverseBindMatrices"]), 0) << "no target for non-vertex data";
  std::function<glm::dmat4(int)> global = [&](int i) {
    return parent[i] < 0 ? localMatrix(nodes[i]) : global(parent[i]) * localMatrix(nodes[i]);
  };
  for (std::size_t k = 0; k < skin["joints"].size(); ++k) {
    const int joint = skin["joints"][k];
    EXPECT_EQ(nodes[joint]["name"], skeleton_->bone(static_cast<int>(k)).name);
    const glm::dmat4 product = global(joint);
    glm::dmat4 inverse;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) inverse[c][r] = ibm[16 * k + 4 * c + r];
    const glm::dmat4 id = inverse * product;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(id[c][r], c == r ? 1.0 : 0.0, 1e-6) << k;
  }
}

TEST_F(GltfWriter, RefusesAMeshWithoutSkin) {
  const SharkMesh bare = buildSharkMesh({1.0, 3000});
  EXPECT_THROW(encodeGlb(bare, Skeleton(1.0)), std::invalid_argument);
}

}  // namespace
}  // namespace sharksim
