// loadGltfShark against our own export (core GltfWriter): the round trip keeps the geometry, the
// skin and the rig, so posing both gives the same shark; damaged, foreign or incomplete files are
// errors that name the file and the problem, never crashes.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>

#include "TestFiles.h"
#include "core/shark/GltfWriter.h"
#include "core/shark/SharkRig.h"
#include "core/shark/SkinWeights.h"
#include "render/GltfSharkLoader.h"

namespace sharksim::render {
namespace {

using nlohmann::json;
using sharksim::testing::TempDir;

void putU32(std::string& out, std::uint32_t v) {
  out.append(reinterpret_cast<const char*>(&v), 4);
}

std::uint32_t jsonLength(const std::string& glb) {
  return std::uint32_t(std::uint8_t(glb[12])) | std::uint32_t(std::uint8_t(glb[13])) << 8 |
         std::uint32_t(std::uint8_t(glb[14])) << 16 | std::uint32_t(std::uint8_t(glb[15])) << 24;
}

json jsonChunk(const std::string& glb) {
  return json::parse(glb.substr(20, jsonLength(glb)));
}

// The .glb with its JSON chunk replaced by `doc` (padded again), the BIN chunk kept.
std::string withJson(const std::string& glb, const json& doc) {
  std::string text = doc.dump();
  while (text.size() % 4 != 0) text.push_back(' ');
  const std::string bin_chunk = glb.substr(20 + jsonLength(glb));
  std::string out = glb.substr(0, 8);
  putU32(out, static_cast<std::uint32_t>(20 + text.size() + bin_chunk.size()));
  putU32(out, static_cast<std::uint32_t>(text.size()));
  putU32(out, 0x4E4F534A);
  return out + text + bin_chunk;
}

std::string edited(const std::string& glb, const std::function<void(json&)>& edit) {
  json doc = jsonChunk(glb);
  edit(doc);
  return withJson(glb, doc);
}

// The same model with the skin's joints listed in reverse, JOINTS_0 and the inverse bind
// matrices rewritten to match: a Blender export lists the bones in an order of its own.
std::string reversedJoints(const std::string& glb) {
  json doc = jsonChunk(glb);
  std::string out = glb;
  const std::size_t bin_at = 20 + jsonLength(glb) + 8;
  const auto dataAt = [&](int accessor) {
    const json& a = doc["accessors"][accessor];
    return bin_at + doc["bufferViews"][a["bufferView"].get<int>()].value("byteOffset", 0u) +
           a.value("byteOffset", 0u);
  };
  json& skin = doc["skins"][0];
  const std::uint16_t n = static_cast<std::uint16_t>(skin["joints"].size());
  std::reverse(skin["joints"].begin(), skin["joints"].end());
  const std::size_t ibm = dataAt(skin["inverseBindMatrices"]);
  for (std::size_t k = 0; k < n; ++k)
    std::memcpy(&out[ibm + 64 * k], &glb[ibm + 64 * (n - 1 - k)], 64);
  const int joints = doc["meshes"][0]["primitives"][0]["attributes"]["JOINTS_0"];
  const std::size_t at = dataAt(joints),
                    count = 4 * doc["accessors"][joints]["count"].get<std::size_t>();
  for (std::size_t i = 0; i < count; ++i) {
    std::uint16_t j;
    std::memcpy(&j, &glb[at + 2 * i], 2);
    j = static_cast<std::uint16_t>(n - 1 - j);
    std::memcpy(&out[at + 2 * i], &j, 2);
  }
  return withJson(out, doc);
}

json& nodeNamed(json& doc, const std::string& name) {
  for (json& node : doc["nodes"])
    if (node.value("name", "") == name) return node;
  throw std::runtime_error("test: no node " + name);
}

// Bone name -> weight of vertex i.
std::map<std::string, double> influences(const SharkMesh& mesh, const Skeleton& rig,
                                         std::size_t i) {
  std::map<std::string, double> out;
  for (int k = 0; k < 4; ++k)
    if (mesh.skin.weights[4 * i + k] > 0)
      out[rig.bone(mesh.skin.joints[4 * i + k]).name] += mesh.skin.weights[4 * i + k];
  return out;
}

// A swimming pose: the tail chain bent into a wave, the head turned, fins at hedral angles.
SharkPose swimmingPose() {
  SharkPose pose;
  for (int i = 0; i < 10; ++i) {
    pose.lateral_deg[i] = 12.0 * std::sin(0.9 * i + 0.3);
    pose.axial_deg[i] = 3.0 * std::cos(0.7 * i);
  }
  pose.body_pitch_deg = 8.0;
  pose.pectoral = {10.0, -15.0, 20.0};
  pose.pelvic = {5.0, 12.0, -4.0};
  return pose;
}

SkinnedVertices skinned(const SharkMesh& mesh, const Skeleton& rig, const SharkPose& pose) {
  std::vector<glm::dquat> delta;
  poseDeltas(rig, pose, delta);
  std::vector<glm::mat4> matrices;
  rig.poseModelMatrices(delta, matrices);
  SkinnedVertices out;
  skinMesh(mesh, matrices, out);
  return out;
}

class GltfLoader : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    skeleton_ = new Skeleton(1.2);
    mesh_ = new SharkMesh(buildSkinnedSharkMesh(*skeleton_, 6000));
    glb_ = new std::string(encodeGlb(*mesh_, *skeleton_));
    dir_ = new TempDir;
    path_ = new std::string(dir_->file("shark.glb", *glb_));
  }
  static void TearDownTestSuite() {
    delete skeleton_, delete mesh_, delete glb_, delete path_, delete dir_;
  }

  // loadGltfShark(file with `bytes`) must throw a runtime_error naming the file and `what`.
  static void expectError(const std::string& name, const std::string& bytes,
                          const std::string& what) {
    const std::string path = dir_->file(name, bytes);
    try {
      loadGltfShark(path, 1.2);
      ADD_FAILURE() << name << ": loaded without an error";
    } catch (const std::runtime_error& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;
      EXPECT_NE(message.find(what), std::string::npos) << message;
    }
  }

  static Skeleton* skeleton_;
  static SharkMesh* mesh_;
  static std::string* glb_;
  static std::string* path_;
  static TempDir* dir_;
};
Skeleton* GltfLoader::skeleton_ = nullptr;
SharkMesh* GltfLoader::mesh_ = nullptr;
std::string* GltfLoader::glb_ = nullptr;
std::string* GltfLoader::path_ = nullptr;
TempDir* GltfLoader::dir_ = nullptr;

TEST_F(GltfLoader, RoundTripKeepsTheGeometry) {
  const LoadedShark s = loadGltfShark(*path_, 1.2);
  const SharkMesh& m = s.mesh;
  ASSERT_EQ(m.vertexCount(), mesh_->vertexCount());
  ASSERT_EQ(m.triangleCount(), mesh_->triangleCount());
  EXPECT_EQ(m.triangles, mesh_->triangles);
  EXPECT_EQ(m.body_length_m, 1.2);
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    ASSERT_NEAR(m.x_m[i], mesh_->x_m[i], 1e-5) << i;
    ASSERT_NEAR(m.y_m[i], mesh_->y_m[i], 1e-5) << i;
    ASSERT_NEAR(m.z_m[i], mesh_->z_m[i], 1e-5) << i;
    const double dot = m.normal_x[i] * mesh_->normal_x[i] + m.normal_y[i] * mesh_->normal_y[i] +
                       m.normal_z[i] * mesh_->normal_z[i];
    ASSERT_GT(dot, 1.0 - 1e-6) << i;
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(m.rgb[3 * i + c], mesh_->rgb[3 * i + c], 1) << i;
    ASSERT_EQ(m.part[i], MeshPart::body());
    ASSERT_FLOAT_EQ(m.u[i], m.x_m[i] / 1.2f);
    ASSERT_EQ(m.t[i], 0.0f);
  }
}

TEST_F(GltfLoader, RoundTripKeepsTheSkinByBoneName) {
  const LoadedShark s = loadGltfShark(*path_, 1.2);
  const SharkMesh& m = s.mesh;
  ASSERT_EQ(m.skin.joints.size(), 4 * m.vertexCount());
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    double sum = 0;
    for (int k = 0; k < 4; ++k) {
      sum += m.skin.weights[4 * i + k];
      if (k > 0) {
        ASSERT_LE(m.skin.weights[4 * i + k], m.skin.weights[4 * i + k - 1]) << "sorted";
      }
      if (m.skin.weights[4 * i + k] == 0) {
        ASSERT_EQ(m.skin.joints[4 * i + k], 0) << "unused slot";
      }
    }
    ASSERT_NEAR(sum, 1.0, 1e-6) << i;
    ASSERT_EQ(s.skeleton.bone(m.skin.joints[4 * i]).name,
              skeleton_->bone(mesh_->skin.joints[4 * i]).name)
        << "largest influence of vertex " << i;
    const auto loaded = influences(m, s.skeleton, i), original = influences(*mesh_, *skeleton_, i);
    ASSERT_EQ(loaded.size(), original.size()) << i;
    for (const auto& [name, w] : original)
      ASSERT_NEAR(loaded.at(name), w, 1e-6) << i << " " << name;
  }
}

TEST_F(GltfLoader, RoundTripKeepsTheRig) {
  const Skeleton& rig = loadGltfShark(*path_, 1.2).skeleton;
  ASSERT_EQ(rig.boneCount(), bones::kCount);
  EXPECT_DOUBLE_EQ(rig.bodyLength_m(), 1.2);
  for (int b = 0; b < bones::kCount; ++b) {
    EXPECT_EQ(rig.bone(b).name, skeleton_->bone(b).name) << "bones:: order";
    EXPECT_EQ(rig.bone(b).parent, skeleton_->bone(b).parent) << rig.bone(b).name;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(rig.restPivot_m(b)[c], skeleton_->restPivot_m(b)[c], 1e-6) << rig.bone(b).name;
  }
}

TEST_F(GltfLoader, PosedSkinningMatchesTheGeneratedShark) {
  const LoadedShark s = loadGltfShark(*path_, 1.2);
  const SkinnedVertices a = skinned(s.mesh, s.skeleton, swimmingPose());
  const SkinnedVertices b = skinned(*mesh_, *skeleton_, swimmingPose());
  double moved = 0;
  for (std::size_t i = 0; i < mesh_->vertexCount(); ++i) {
    ASSERT_NEAR(a.x_m[i], b.x_m[i], 1e-4) << i;
    ASSERT_NEAR(a.y_m[i], b.y_m[i], 1e-4) << i;
    ASSERT_NEAR(a.z_m[i], b.z_m[i], 1e-4) << i;
    moved = std::max(moved, std::abs(double(b.z_m[i]) - mesh_->z_m[i]));
  }
  EXPECT_GT(moved, 0.05) << "the pose must bend the shark, or the test shows nothing";
}

TEST_F(GltfLoader, JointsInAnotherOrderAreRemappedToTheRig) {
  const LoadedShark s = loadGltfShark(dir_->file("reversed.glb", reversedJoints(*glb_)), 1.2);
  for (int b = 0; b < bones::kCount; ++b)
    ASSERT_EQ(s.skeleton.bone(b).name, skeleton_->bone(b).name);
  for (std::size_t i = 0; i < s.mesh.vertexCount(); ++i)
    ASSERT_EQ(s.mesh.skin.joints[4 * i], mesh_->skin.joints[4 * i]) << "largest influence of " << i;
  const SkinnedVertices a = skinned(s.mesh, s.skeleton, swimmingPose());
  const SkinnedVertices b = skinned(*mesh_, *skeleton_, swimmingPose());
  for (std::size_t i = 0; i < mesh_->vertexCount(); ++i) ASSERT_NEAR(a.z_m[i], b.z_m[i], 1e-4) << i;
}

TEST_F(GltfLoader, ScalesToTheBodyLength) {
  const Skeleton rig(1.0);
  const SharkMesh one = buildSkinnedSharkMesh(rig, 3000);
  const std::string path = dir_->file("one_metre.glb", encodeGlb(one, rig));
  const LoadedShark s = loadGltfShark(path, 2.0);
  const auto extent = [](const BigVector<float>& v) {
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return double(*hi) - *lo;
  };
  EXPECT_NEAR(extent(s.mesh.x_m), 2.0, 1e-5);
  EXPECT_NEAR(extent(s.mesh.x_m), 2 * extent(one.x_m), 1e-5);
  EXPECT_NEAR(extent(s.mesh.y_m), 2 * extent(one.y_m), 1e-5);
  EXPECT_NEAR(extent(s.mesh.z_m), 2 * extent(one.z_m), 1e-5);
  EXPECT_NEAR(s.skeleton.rootToNose_m(), 2 * rig.rootToNose_m(), 1e-5);
  EXPECT_NEAR(s.skeleton.restPivot_m(bones::kSpine[9]).x, 2 * rig.restPivot_m(bones::kSpine[9]).x,
              1e-5);
  // Bones and vertices scaled alike: the rest pose reproduces the scaled mesh.
  const SkinnedVertices rest = skinned(s.mesh, s.skeleton, SharkPose{});
  for (std::size_t i = 0; i < s.mesh.vertexCount(); ++i)
    ASSERT_NEAR(rest.x_m[i], s.mesh.x_m[i], 1e-5);
}

TEST_F(GltfLoader, AFileSavedInAPoseLoadsItsBindPose) {
  // Nodes moved off the bind pose: the inverse bind matrices still say where the bones were.
  const std::string posed = edited(*glb_, [](json& doc) {
    nodeNamed(doc, "spine_5")["translation"][1] = 0.05;
    nodeNamed(doc, "dorsal_1")["rotation"] = {0.0, 0.0, 0.3826834, 0.9238795};
  });
  const LoadedShark s = loadGltfShark(dir_->file("posed.glb", posed), 1.2);
  for (int b = 0; b < bones::kCount; ++b)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(s.skeleton.restPivot_m(b)[c], skeleton_->restPivot_m(b)[c], 1e-5)
          << s.skeleton.bone(b).name;
  const SkinnedVertices rest = skinned(s.mesh, s.skeleton, SharkPose{});
  for (std::size_t i = 0; i < s.mesh.vertexCount(); ++i)
    ASSERT_NEAR(rest.y_m[i], mesh_->y_m[i], 1e-5) << i;
}

TEST_F(GltfLoader, MissingNormalsAndColoursAreFilledIn) {
  const auto strip = [](json& doc) {
    doc["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
    doc["meshes"][0]["primitives"][0]["attributes"].erase("COLOR_0");
  };
  const LoadedShark grey = loadGltfShark(
      dir_->file("grey.glb",
                 edited(*glb_,
                        [&](json& doc) {
                          strip(doc);
                          doc["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"] = {
                              0.5, 0.5, 0.5, 1.0};
                        })),
      1.2);
  double dot_sum = 0;
  for (std::size_t i = 0; i < grey.mesh.vertexCount(); ++i) {
    const double len =
        std::hypot(grey.mesh.normal_x[i], grey.mesh.normal_y[i], grey.mesh.normal_z[i]);
    ASSERT_NEAR(len, 1.0, 1e-5);
    dot_sum += grey.mesh.normal_x[i] * mesh_->normal_x[i] +
               grey.mesh.normal_y[i] * mesh_->normal_y[i] +
               grey.mesh.normal_z[i] * mesh_->normal_z[i];
    ASSERT_EQ(grey.mesh.rgb[3 * i], 188) << "linear 0.5 is sRGB 188";
  }
  EXPECT_GT(dot_sum / grey.mesh.vertexCount(), 0.95) << "computed normals point outward";
  const LoadedShark plain = loadGltfShark(
      dir_->file("plain.glb", edited(*glb_,
                                     [&](json& doc) {
                                       strip(doc);
                                       doc["meshes"][0]["primitives"][0].erase("material");
                                     })),
      1.2);
  EXPECT_EQ(plain.mesh.rgb[0], 124);
  EXPECT_EQ(plain.mesh.rgb[1], 117);
  EXPECT_EQ(plain.mesh.rgb[2], 102);
}

TEST_F(GltfLoader, ReadsATextGltfWithAnExternalBuffer) {
  json doc = jsonChunk(*glb_);
  const std::string bin = glb_->substr(20 + jsonLength(*glb_) + 8);
  doc["buffers"][0]["uri"] = "shark_data.bin";
  dir_->file("shark_data.bin", bin);
  const LoadedShark s = loadGltfShark(dir_->file("shark.gltf", doc.dump()), 1.2);
  EXPECT_EQ(s.mesh.vertexCount(), mesh_->vertexCount());
  dir_->file("shark_data.bin", bin.substr(0, bin.size() / 2));
  expectError("shark.gltf", doc.dump(), "truncated");
}

TEST_F(GltfLoader, TruncatedOrDamagedFilesAreErrors) {
  expectError("cut_header.glb", glb_->substr(0, 10), "truncated");
  expectError("cut_json.glb", glb_->substr(0, 200), "truncated");
  expectError("cut_bin.glb", glb_->substr(0, glb_->size() / 2), "truncated");
  // Header lengths intact, but the JSON promises more data than the BIN chunk has.
  expectError("long_buffer.glb",
              edited(*glb_,
                     [](json& doc) {
                       doc["buffers"][0]["byteLength"] =
                           doc["buffers"][0]["byteLength"].get<std::size_t>() + 4096;
                     }),
              "truncated");
  expectError("long_accessor.glb",
              edited(*glb_,
                     [](json& doc) {
                       doc["accessors"][0]["count"] =
                           doc["accessors"][0]["count"].get<std::size_t>() * 2;
                     }),
              "accessor 0");
}

TEST_F(GltfLoader, OtherFilesAreErrors) {
  expectError("notes.glb", "These are my field notes, not a model.\n", "not a binary glTF");
  expectError("notes.gltf", "These are my field notes, not a model.\n", "not a glTF file");
  expectError("broken.gltf", "{\"asset\": {\"version\": ", "not a valid glTF");
  EXPECT_THROW(loadGltfShark(dir_->path() + "/absent.glb", 1.2), std::runtime_error);
}

TEST_F(GltfLoader, IncompleteRigsAndMeshesAreErrors) {
  expectError("renamed.glb",
              edited(*glb_, [](json& doc) { nodeNamed(doc, "spine_4")["name"] = "spine_four"; }),
              "no bone named 'spine_4'");
  expectError("unknown.glb",
              edited(*glb_,
                     [](json& doc) {
                       doc["nodes"].push_back({{"name", "jaw"}, {"translation", {0.01, 0, 0}}});
                       doc["skins"][0]["joints"].push_back(doc["nodes"].size() - 1);
                       doc["skins"][0].erase(
                           "inverseBindMatrices");  // optional; 25 matrices would not fit 26 joints
                     }),
              "'jaw' is not one of the 25");
  expectError("twice.glb",
              edited(*glb_, [](json& doc) { nodeNamed(doc, "anal")["name"] = "dorsal_2"; }),
              "no bone named 'anal'");
  expectError("no_skin.glb",
              edited(*glb_, [](json& doc) { nodeNamed(doc, "leopard_shark").erase("skin"); }),
              "the mesh has no skin");
  expectError(
      "no_weights.glb",
      edited(*glb_,
             [](json& doc) { doc["meshes"][0]["primitives"][0]["attributes"].erase("WEIGHTS_0"); }),
      "no skin weights");
  expectError("points.glb",
              edited(*glb_, [](json& doc) { doc["meshes"][0]["primitives"][0]["mode"] = 0; }),
              "not a triangle list");
  expectError(
      "no_triangles.glb",
      edited(*glb_,
             [](json& doc) {
               doc["accessors"][doc["meshes"][0]["primitives"][0]["indices"].get<int>()]["count"] =
                   2;
             }),
      "no triangles");
}

}  // namespace
}  // namespace sharksim::render
