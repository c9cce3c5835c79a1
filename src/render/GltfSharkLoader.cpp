// VTK 9.1's vtkGLTFDocumentLoader reads glTF 2.0 but trusts the file: it copies accessors out of
// buffers without bounds checks. So the GLB container, every buffer's real size and every
// accessor's byte range are checked here first, and VTK's error messages are caught (not
// printed) to go into the exception.
#include "render/GltfSharkLoader.h"

#include "render/GltfChecks.h"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkGLTFDocumentLoader.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

namespace sharksim::render {
namespace {

using Model = vtkGLTFDocumentLoader::Model;
namespace fs = std::filesystem;
using std::to_string;

constexpr std::uint8_t kNeutralRgb[3] = {124, 117, 102};  // the generated shark's back
constexpr int kModeTriangles = 4;

using gltf::Container;
using gltf::fail;

glm::dmat4 toGlm(const vtkMatrix4x4* m) {
  glm::dmat4 g(1.0);
  if (m)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) g[c][r] = m->GetElement(r, c);
  return g;
}

// Model-space (scene root) transform of every node. VTK fills Node::Transform with the local
// transform (TRS or matrix) when it reads the metadata.
std::vector<glm::dmat4> nodeGlobals(const std::string& path, const Model& m,
                                    std::vector<int>& parent) {
  const std::size_t n = m.Nodes.size();
  parent.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i)
    for (int c : m.Nodes[i].Children) {
      if (parent[c] >= 0) fail(path, "damaged glTF: node " + to_string(c) + " has two parents");
      parent[c] = static_cast<int>(i);
    }
  std::vector<glm::dmat4> global(n);
  for (std::size_t i = 0; i < n; ++i) {
    glm::dmat4 g = toGlm(m.Nodes[i].Transform);
    std::size_t steps = 0;
    for (int p = parent[i]; p >= 0; p = parent[p]) {
      if (++steps > n) fail(path, "damaged glTF: the node tree has a cycle");
      g = toGlm(m.Nodes[p].Transform) * g;
    }
    global[i] = g;
  }
  return global;
}

// The 25 names of docs/shark-model.md, each once.
void checkBoneNames(const std::string& path, const std::vector<std::string>& names) {
  const Skeleton generated;
  std::string unknown;
  for (const std::string& name : names)
    if (generated.findBone(name) < 0 && unknown.empty()) unknown = name;
  for (const Bone& b : generated.bones()) {
    if (std::find(names.begin(), names.end(), b.name) != names.end()) continue;
    fail(path,
         "the skin has no bone named '" + b.name + "' (needs the 25 bones of docs/shark-model.md" +
             (unknown.empty() ? "" : "; it has '" + unknown + "', which is not one of them") + ")");
  }
  if (!unknown.empty())
    fail(path, "the skin's bone '" + unknown + "' is not one of the 25 of docs/shark-model.md");
  for (const std::string& name : names)
    if (std::count(names.begin(), names.end(), name) > 1)
      fail(path, "the skin has two bones named '" + name + "'");
}

// A bone's rest transform from its local matrix: a rotation and a translation only.
Bone boneFrom(const std::string& path, const std::string& name, int parent,
              const glm::dmat4& local) {
  glm::dmat3 r(local);
  for (int c = 0; c < 3; ++c)
    if (std::abs(glm::length(r[c]) - 1.0) > 1e-3)
      fail(path, "bone '" + name + "' is scaled (apply scale in Blender before exporting)");
  if (glm::determinant(r) < 0) fail(path, "bone '" + name + "' is mirrored");
  Bone b;
  b.name = name;
  b.parent = parent;
  b.rest_translation_m = glm::dvec3(local[3]);
  b.rest_rotation = glm::normalize(glm::quat_cast(r));
  return b;
}

std::uint8_t linearToSrgb(double v) {
  v = std::clamp(v, 0.0, 1.0);
  const double s = v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
  return static_cast<std::uint8_t>(std::lround(255.0 * s));
}

// Geometry, colours and the skin in the file's joint order, appended primitive by primitive.
void appendPrimitive(const std::string& path, const Model& model,
                     const vtkGLTFDocumentLoader::Primitive& prim, SharkMesh& mesh,
                     std::vector<float>& normals, std::vector<double>& joints_file) {
  if (prim.Mode != kModeTriangles)
    fail(path, "a primitive is not a triangle list (mode " + to_string(prim.Mode) + ")");
  const auto array = [&](const char* name, int lo, int hi) -> vtkDataArray* {
    const auto it = prim.AttributeValues.find(name);
    if (it == prim.AttributeValues.end() || !it->second) return nullptr;
    const int nc = it->second->GetNumberOfComponents();
    if (nc < lo || nc > hi) fail(path, std::string(name) + " has " + to_string(nc) + " components");
    return it->second;
  };
  vtkDataArray* position = array("POSITION", 3, 3);
  vtkDataArray* joints = array("JOINTS_0", 4, 4);
  vtkDataArray* weights = array("WEIGHTS_0", 4, 4);
  vtkDataArray* normal = array("NORMAL", 3, 3);
  vtkDataArray* colour = array("COLOR_0", 3, 4);
  if (!position) fail(path, "a mesh primitive has no POSITION");
  if (!joints || !weights)
    fail(path, "the mesh has no skin weights (JOINTS_0, WEIGHTS_0): export with skinning on");
  const vtkIdType n = position->GetNumberOfTuples();
  for (vtkDataArray* a : {joints, weights, normal, colour})
    if (a && a->GetNumberOfTuples() != n) fail(path, "vertex attributes differ in length");
  std::array<double, 3> factor{1.0, 1.0, 1.0};
  bool has_factor = false;
  if (prim.Material >= 0 && prim.Material < static_cast<int>(model.Materials.size())) {
    const auto& pbr = model.Materials[prim.Material].PbrMetallicRoughness;
    if (pbr.BaseColorFactor.size() >= 3 && pbr.BaseColorTexture.Index < 0) {
      factor = {pbr.BaseColorFactor[0], pbr.BaseColorFactor[1], pbr.BaseColorFactor[2]};
      has_factor = true;  // a textured material's colour is in its texture, which we do not draw
    }
  }
  const auto base = static_cast<std::uint32_t>(mesh.vertexCount());
  double t[4];
  for (vtkIdType i = 0; i < n; ++i) {
    position->GetTuple(i, t);
    mesh.x_m.push_back(float(t[0])), mesh.y_m.push_back(float(t[1])),
        mesh.z_m.push_back(float(t[2]));
    if (normal) normal->GetTuple(i, t);
    for (int c = 0; c < 3; ++c) normals.push_back(normal ? float(t[c]) : 0.0f);
    if (colour) colour->GetTuple(i, t);
    for (int c = 0; c < 3; ++c) {
      mesh.rgb.push_back(colour || has_factor ? linearToSrgb((colour ? t[c] : 1.0) * factor[c])
                                              : kNeutralRgb[c]);
    }
    joints->GetTuple(i, t);
    joints_file.insert(joints_file.end(), t, t + 4);
    weights->GetTuple(i, t);
    mesh.skin.weights.insert(mesh.skin.weights.end(), t, t + 4);
  }
  for (vtkIdType i = 0; !prim.Indices && i < n - n % 3; ++i)  // non-indexed: every 3 vertices
    mesh.triangles.push_back(base + static_cast<std::uint32_t>(i));
  if (!prim.Indices) return;
  vtkIdType npts = 0;
  const vtkIdType* pts = nullptr;
  for (prim.Indices->InitTraversal(); prim.Indices->GetNextCell(npts, pts);) {
    if (npts != 3) fail(path, "a triangle has " + to_string(npts) + " corners");
    for (int k = 0; k < 3; ++k) {
      if (pts[k] < 0 || pts[k] >= n) fail(path, "damaged glTF: a triangle index is out of range");
      mesh.triangles.push_back(base + static_cast<std::uint32_t>(pts[k]));
    }
  }
}

void computeNormals(SharkMesh& mesh, std::vector<float>& normals) {
  std::fill(normals.begin(), normals.end(), 0.0f);
  const auto p = [&](std::uint32_t v) { return glm::vec3(mesh.x_m[v], mesh.y_m[v], mesh.z_m[v]); };
  for (std::size_t i = 0; i + 2 < mesh.triangles.size(); i += 3) {
    const std::uint32_t* v = &mesh.triangles[i];
    const glm::vec3 area = glm::cross(p(v[1]) - p(v[0]), p(v[2]) - p(v[0]));  // area-weighted
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) normals[3 * v[k] + c] += area[c];
  }
}

// Weights per vertex: joints remapped to bone order, merged, sorted largest first, summing to 1.
void bindWeights(const std::string& path, const std::vector<double>& joints_file,
                 const std::vector<int>& bone_of_joint, SkinBinding& skin) {
  const std::size_t n = joints_file.size() / 4;
  skin.joints.assign(4 * n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::array<std::pair<float, int>, 4> inf{};
    double sum = 0.0;
    for (int k = 0; k < 4; ++k) {
      const float w = skin.weights[4 * i + k];
      const double j = joints_file[4 * i + k];
      if (!(w > 0.0f && std::isfinite(w))) continue;  // negative or NaN: glTF forbids, we drop
      if (j < 0 || j >= static_cast<double>(bone_of_joint.size()))
        fail(path, "vertex " + to_string(i) + " uses joint " + to_string(int(j)) +
                       " of a skin with " + to_string(bone_of_joint.size()));
      const int bone = bone_of_joint[static_cast<std::size_t>(j)];
      auto slot = std::find_if(inf.begin(), inf.end(),
                               [&](auto& e) { return e.first == 0.0f || e.second == bone; });
      slot->first += w, slot->second = bone;
      sum += w;
    }
    if (!(sum > 0.0)) fail(path, "vertex " + to_string(i) + " has no skin weights");
    // Stable: ties keep the file's order.
    std::stable_sort(inf.begin(), inf.end(), [](auto& a, auto& b) { return a.first > b.first; });
    for (int k = 0; k < 4; ++k) {
      const bool used = inf[k].first > 0.0f;
      skin.weights[4 * i + k] = used ? static_cast<float>(inf[k].first / sum) : 0.0f;
      skin.joints[4 * i + k] = used ? static_cast<std::uint16_t>(inf[k].second) : 0;
    }
  }
}

}  // namespace

LoadedShark loadGltfShark(const std::string& path, double body_length_m) {
  if (!(body_length_m > 0.0))
    throw std::invalid_argument("loadGltfShark: body length must be positive");
  const Container container = gltf::checkContainer(path);
  vtkNew<vtkGLTFDocumentLoader> loader;
  std::string vtk_error;  // the first message, without VTK's "ERROR: In file, line" prefix
  vtkNew<vtkCallbackCommand> on_error;
  on_error->SetClientData(&vtk_error);
  on_error->SetCallback([](vtkObject*, unsigned long, void* client, void* data) {
    auto& text = *static_cast<std::string*>(client);
    std::string m = data ? static_cast<const char*>(data) : "";
    m = m.substr(m.find("): ") == std::string::npos ? 0 : m.find("): ") + 3);
    std::replace(m.begin(), m.end(), '\n', ' ');
    if (text.empty()) text = m.substr(0, m.find_last_not_of(' ') + 1);
  });
  loader->AddObserver(vtkCommand::ErrorEvent, on_error);
  loader->AddObserver(vtkCommand::WarningEvent, on_error);
  if (!loader->LoadModelMetaDataFromFile(path))
    fail(path, "not a valid glTF 2.0 file (" + vtk_error + ")");
  const std::shared_ptr<Model> model = loader->GetInternalModel();
  gltf::checkRanges(path, *model, gltf::bufferBytes(path, *model, container));
  std::vector<char> glb;
  if (container.binary && !loader->LoadFileBuffer(path, glb))
    fail(path, "unreadable BIN chunk (" + vtk_error + ")");
  if (!loader->LoadModelData(glb)) fail(path, "cannot read the glTF data (" + vtk_error + ")");

  const auto& nodes = model->Nodes;
  const auto skinned =
      std::find_if(nodes.begin(), nodes.end(), [](auto& n) { return n.Mesh >= 0 && n.Skin >= 0; });
  if (skinned == nodes.end()) {
    const bool any_mesh =
        std::any_of(nodes.begin(), nodes.end(), [](auto& n) { return n.Mesh >= 0; });
    fail(path, any_mesh ? "the mesh has no skin (export it parented to the 25-bone armature)"
                        : "the file has no mesh");
  }
  LoadedShark out;
  SharkMesh& mesh = out.mesh;
  std::vector<float> normals;
  std::vector<double> joints_file;
  bool has_normals = true;
  for (const auto& prim : model->Meshes[skinned->Mesh].Primitives) {
    appendPrimitive(path, *model, prim, mesh, normals, joints_file);
    has_normals = has_normals && prim.AttributeValues.count("NORMAL") > 0;
  }
  if (mesh.triangles.empty()) fail(path, "the mesh has no triangles");
  const auto [lo, hi] = std::minmax_element(mesh.x_m.begin(), mesh.x_m.end());
  const double extent = double(*hi) - double(*lo);
  if (!(extent > 0.0)) fail(path, "the mesh has no length along x");

  // The rig: joints' model-space rest transforms, from the nodes or, if those are posed, from
  // the inverse bind matrices.
  const auto& skin = model->Skins[skinned->Skin];
  const std::size_t k_count = skin.Joints.size();
  std::vector<std::string> names;
  for (int j : skin.Joints) names.push_back(nodes[j].Name);
  checkBoneNames(path, names);
  std::vector<int> parent;
  const std::vector<glm::dmat4> global = nodeGlobals(path, *model, parent);
  std::vector<glm::dmat4> joint_global;
  for (int j : skin.Joints) joint_global.push_back(global[j]);
  if (skin.InverseBindMatricesAccessorId >= 0) {  // absent: identity, joints in model space
    if (skin.InverseBindMatrices.size() != k_count)
      fail(path, "the skin has the wrong number of inverse bind matrices");
    bool at_bind_pose = true;
    for (std::size_t k = 0; k < k_count; ++k) {
      const glm::dmat4 id = toGlm(skin.InverseBindMatrices[k]) * joint_global[k];
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 3; ++r)
          at_bind_pose =
              at_bind_pose && std::abs(id[c][r] - (c == r)) <= 1e-4 * (c == 3 ? extent : 1.0);
    }
    if (!at_bind_pose)
      for (std::size_t k = 0; k < k_count; ++k)
        joint_global[k] = glm::inverse(toGlm(skin.InverseBindMatrices[k]));
  }
  const double scale =
      std::abs(extent - body_length_m) > 1e-6 * body_length_m ? body_length_m / extent : 1.0;
  const Skeleton generated(body_length_m);  // tails, for display only: the file has none
  std::vector<int> joint_of(nodes.size(), -1);
  for (std::size_t k = 0; k < k_count; ++k) joint_of[skin.Joints[k]] = int(k);
  std::vector<Bone> bones;
  for (std::size_t k = 0; k < k_count; ++k) {
    int p = parent[skin.Joints[k]];  // the nearest ancestor that is a joint
    while (p >= 0 && joint_of[p] < 0) p = parent[p];
    const int pk = p < 0 ? -1 : joint_of[p];
    Bone b = boneFrom(path, names[k], pk,
                      pk < 0 ? joint_global[k] : glm::inverse(joint_global[pk]) * joint_global[k]);
    b.rest_translation_m *= scale;
    b.tail_m = generated.bone(generated.findBone(names[k])).tail_m;
    bones.push_back(std::move(b));
  }
  try {
    out.skeleton = Skeleton::fromBones(std::move(bones), body_length_m);
  } catch (const std::invalid_argument& e) {
    fail(path, e.what());
  }
  std::vector<int> bone_of_joint;
  bone_of_joint.reserve(names.size());
  for (const std::string& name : names) bone_of_joint.push_back(out.skeleton.findBone(name));
  bindWeights(path, joints_file, bone_of_joint, mesh.skin);
  mesh.skin.inverse_bind_matrices = out.skeleton.inverseBindMatrices();

  if (!has_normals) computeNormals(mesh, normals);
  const std::size_t n = mesh.vertexCount();
  mesh.normal_x.resize(n), mesh.normal_y.resize(n), mesh.normal_z.resize(n), mesh.u.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    mesh.x_m[i] = float(mesh.x_m[i] * scale), mesh.y_m[i] = float(mesh.y_m[i] * scale);
    mesh.z_m[i] = float(mesh.z_m[i] * scale), mesh.u[i] = float(mesh.x_m[i] / body_length_m);
    glm::vec3 v(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
    v = glm::length(v) > 0.0f ? glm::normalize(v) : glm::vec3(0.0f, 1.0f, 0.0f);
    mesh.normal_x[i] = v.x, mesh.normal_y[i] = v.y, mesh.normal_z[i] = v.z;
  }
  mesh.body_length_m = body_length_m;
  mesh.part.assign(n, MeshPart::body());
  mesh.t.assign(n, 0.0f);
  return out;
}

}  // namespace sharksim::render
