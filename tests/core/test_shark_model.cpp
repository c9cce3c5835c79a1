// The generated leopard shark and its rig (SPEC 8, docs/shark-model.md): proportions, a closed
// consistent mesh, normals, colours, skin weights, and skinning.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/shark/SharkAnatomy.h"
#include "core/shark/SharkMesh.h"
#include "core/shark/Skeleton.h"
#include "core/shark/SkinWeights.h"

namespace sharksim {
namespace {

const Skeleton& skeleton() {
  static const Skeleton s(1.0);
  return s;
}

const SharkMesh& shark() {
  static const SharkMesh m = buildSkinnedSharkMesh(skeleton());
  return m;
}

glm::dvec3 position(const SharkMesh& m, std::size_t i) {
  return {m.x_m[i], m.y_m[i], m.z_m[i]};
}
glm::dvec3 normal(const SharkMesh& m, std::size_t i) {
  return {m.normal_x[i], m.normal_y[i], m.normal_z[i]};
}
double luminance(const SharkMesh& m, std::size_t i) {
  return 0.2126 * m.rgb[3 * i] + 0.7152 * m.rgb[3 * i + 1] + 0.0722 * m.rgb[3 * i + 2];
}
bool isBody(const SharkMesh& m, std::size_t i) {
  return m.part[i] == MeshPart::body();
}
// Angle around the body of a body vertex: sin = +1 on the dorsal midline, -1 on the belly.
double heightOnSection(const SharkMesh& m, std::size_t i) {
  return std::sin(2 * 3.14159265358979323846 * m.t[i]);
}

std::vector<double> denseWeights(const SharkMesh& m, std::size_t i) {
  std::vector<double> w(bones::kCount, 0.0);
  for (int k = 0; k < 4; ++k) w[m.skin.joints[4 * i + k]] += m.skin.weights[4 * i + k];
  return w;
}

TEST(SharkModel, VertexCountFollowsTheTarget) {
  EXPECT_GE(shark().vertexCount(), 5000u);
  EXPECT_NEAR(static_cast<double>(shark().vertexCount()), 12000.0, 600.0);
  for (std::size_t target : {5000u, 10000u, 50000u}) {
    const SharkMesh m = buildSharkMesh({1.0, target});
    EXPECT_NEAR(static_cast<double>(m.vertexCount()), static_cast<double>(target), 0.06 * target);
  }
  EXPECT_THROW(buildSharkMesh({1.0, kMinSharkVertices - 1}), std::invalid_argument);
  EXPECT_THROW(buildSharkMesh({0.0, 10000}), std::invalid_argument);
  EXPECT_THROW(buildSharkMesh({-1.0, 10000}), std::invalid_argument);
  EXPECT_THROW(Skeleton(0.0), std::invalid_argument);
}

// Build time is measured by bench/bench_skinning.cpp (a benchmark, not a timed test); here only
// that building is deterministic.
TEST(SharkModel, BuildsTheSameSharkEveryTime) {
  const SharkMesh m = buildSkinnedSharkMesh(skeleton());
  EXPECT_EQ(m.x_m, shark().x_m);
  EXPECT_EQ(m.rgb, shark().rgb);
}

TEST(SharkModel, LengthIsL) {
  for (double L : {1.0, 1.5}) {
    const SharkMesh m = buildSharkMesh({L, 12000});
    const auto [lo, hi] = std::minmax_element(m.x_m.begin(), m.x_m.end());
    EXPECT_NEAR(*lo, 0.0, 0.01 * L) << "snout tip at x = 0";
    EXPECT_NEAR(*hi, L, 0.01 * L) << "tail tip at x = L";
    EXPECT_NEAR(Skeleton(L).rootToNose_m(), 0.3 * L, 1e-12);
  }
}

TEST(SharkModel, BodyProportions) {
  const SharkMesh& m = shark();
  double widest = 0, widest_x = 0, top = -1, bottom = 1;
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    if (!isBody(m, i)) continue;
    if (2 * std::fabs(m.z_m[i]) > widest) widest = 2 * std::fabs(m.z_m[i]), widest_x = m.x_m[i];
    if (m.x_m[i] < 0.7)
      top = std::max<double>(top, m.y_m[i]), bottom = std::min<double>(bottom, m.y_m[i]);
  }
  EXPECT_GE(widest_x, 0.25);
  EXPECT_LE(widest_x, 0.35);
  EXPECT_GT(widest, 0.08);
  EXPECT_LT(widest, 0.16);
  const double height = top - bottom;
  EXPECT_GE(height, 0.12);
  EXPECT_LE(height, 0.18);
  // Fins where the anatomy puts them (fractions of L): first dorsal between pectorals and
  // pelvics, second dorsal over the anal fin, caudal fin's lower lobe under the upper lobe.
  std::map<MeshPart, std::pair<double, double>> range;
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    auto [it, fresh] = range.emplace(m.part[i], std::make_pair(m.x_m[i], m.x_m[i]));
    it->second.first = std::min<double>(it->second.first, m.x_m[i]);
    it->second.second = std::max<double>(it->second.second, m.x_m[i]);
  }
  ASSERT_EQ(range.size(), 9u);
  EXPECT_GT(range[MeshPart::of(Fin::FirstDorsal)].first,
            range[MeshPart::of(Fin::PectoralLeft)].first);
  EXPECT_LT(range[MeshPart::of(Fin::FirstDorsal)].second,
            range[MeshPart::of(Fin::PelvicLeft)].first);
  EXPECT_LT(range[MeshPart::of(Fin::SecondDorsal)].first, range[MeshPart::of(Fin::Anal)].first);
  EXPECT_GT(range[MeshPart::of(Fin::SecondDorsal)].second, range[MeshPart::of(Fin::Anal)].first);
  EXPECT_GT(range[MeshPart::of(Fin::Caudal)].first, range[MeshPart::of(Fin::Anal)].second);
}

TEST(SharkModel, ClosedConsistentMesh) {
  const SharkMesh& m = shark();
  EXPECT_TRUE(m.closed) << "the renderer culls back faces of closed meshes only";
  const std::size_t n = m.vertexCount();
  ASSERT_EQ(m.triangles.size() % 3, 0u);
  std::set<std::pair<std::uint32_t, std::uint32_t>> directed;
  for (std::size_t k = 0; k < m.triangles.size(); k += 3) {
    const std::uint32_t v[3] = {m.triangles[k], m.triangles[k + 1], m.triangles[k + 2]};
    for (std::uint32_t x : v) ASSERT_LT(x, n);
    const double area = 0.5 * glm::length(glm::cross(position(m, v[1]) - position(m, v[0]),
                                                     position(m, v[2]) - position(m, v[0])));
    EXPECT_GT(area, 1e-9) << "degenerate triangle " << k / 3;
    for (int e = 0; e < 3; ++e)
      EXPECT_TRUE(directed.insert({v[e], v[(e + 1) % 3]}).second) << "edge used twice one way";
  }
  // Closed and consistently oriented: each edge is used once each way.
  for (const auto& [a, b] : directed) ASSERT_TRUE(directed.count({b, a})) << a << "-" << b;
  // No folds: a triangle whose corners share a side of the surface faces that side.
  for (std::size_t k = 0; k < m.triangles.size(); k += 3) {
    const std::uint32_t a = m.triangles[k], b = m.triangles[k + 1], c = m.triangles[k + 2];
    const glm::dvec3 na = normal(m, a), nb = normal(m, b), nc = normal(m, c);
    if (glm::dot(na, nb) < 0.5 || glm::dot(na, nc) < 0.5) continue;  // a fin's rim
    const glm::dvec3 face =
        glm::cross(position(m, b) - position(m, a), position(m, c) - position(m, a));
    EXPECT_GT(glm::dot(face, na + nb + nc), 0.0) << "folded triangle " << k / 3;
  }
}

TEST(SharkModel, UnitNormalsPointOutOfTheBody) {
  const SharkMesh& m = shark();
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    ASSERT_NEAR(glm::length(normal(m, i)), 1.0, 1e-5);
    if (!isBody(m, i) || m.x_m[i] < 0.02 || m.x_m[i] > 0.98) continue;
    // Outward from the vertebral axis.
    const glm::dvec3 radial{0.0, m.y_m[i] - anatomy::bodySection(m.x_m[i]).centre_y, m.z_m[i]};
    if (glm::length(radial) > 0.01) {
      EXPECT_GT(glm::dot(normal(m, i), radial), 0.0) << i;
    }
  }
}

TEST(SharkModel, SaddlesOnTheBackAndAPaleBelly) {
  const SharkMesh& m = shark();
  double back_sum = 0, belly_sum = 0, back_min = 255;
  int back = 0, belly = 0;
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    if (!isBody(m, i) || m.x_m[i] < 0.05 || m.x_m[i] > 0.95) continue;
    const double h = heightOnSection(m, i);
    if (h > 0.9)
      back_sum += luminance(m, i), ++back, back_min = std::min(back_min, luminance(m, i));
    if (h < -0.9) belly_sum += luminance(m, i), ++belly;
  }
  ASSERT_GT(back, 50);
  ASSERT_GT(belly, 50);
  const double back_mean = back_sum / back, belly_mean = belly_sum / belly;
  EXPECT_LT(back_min, back_mean - 40) << "dark saddles across the back";
  EXPECT_GT(belly_mean, back_mean + 40) << "pale belly";
  // Many saddles, not one dark patch: count dark runs along the dorsal midline.
  std::vector<std::pair<double, double>> midline;
  for (std::size_t i = 0; i < m.vertexCount(); ++i)
    if (isBody(m, i) && std::fabs(m.t[i] - 0.25f) < 1e-6f)
      midline.push_back({m.x_m[i], luminance(m, i)});
  std::sort(midline.begin(), midline.end());
  int saddles = 0;
  bool dark = false;
  for (const auto& [x, l] : midline) {
    if (!dark && l < back_mean - 40) ++saddles;
    dark = l < back_mean - 40;
  }
  EXPECT_GE(saddles, 10);
  EXPECT_LE(saddles, 16);
}

TEST(SharkModel, SkinWeightsArePartitionsOfUnity) {
  const SharkMesh& m = shark();
  ASSERT_EQ(m.skin.joints.size(), 4 * m.vertexCount());
  ASSERT_EQ(m.skin.inverse_bind_matrices.size(), static_cast<std::size_t>(bones::kCount));
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    double sum = 0;
    std::set<int> used;
    for (int k = 0; k < 4; ++k) {
      const float w = m.skin.weights[4 * i + k];
      const int j = m.skin.joints[4 * i + k];
      ASSERT_GE(w, 0.0f);
      ASSERT_LE(w, 1.0f);
      ASSERT_LT(j, bones::kCount);
      if (w > 0) {
        EXPECT_TRUE(used.insert(j).second) << "joint twice at vertex " << i;
      }
      if (w == 0) {
        EXPECT_EQ(j, 0) << "unused slots use joint 0 (glTF)";
      }
      sum += w;
    }
    ASSERT_NEAR(sum, 1.0, 1e-6) << i;
    ASSERT_FALSE(used.empty());
  }
}

TEST(SharkModel, FinsFollowTheirBones) {
  const SharkMesh& m = shark();
  auto dominant = [&](std::size_t i) { return m.skin.joints[4 * i]; };  // largest weight first
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    if (!isBody(m, i)) continue;
    for (int k = 0; k < 4; ++k) {
      const int j = m.skin.joints[4 * i + k];
      if (m.skin.weights[4 * i + k] > 0) {
        EXPECT_TRUE(j >= bones::kSpine[0] && j <= bones::kSpine[9]) << "body on spine bones only";
      }
    }
  }
  // The tip of each fin is bound to that fin's bones.
  auto tipOf = [&](MeshPart part, auto better) {
    std::size_t best = m.vertexCount();
    for (std::size_t i = 0; i < m.vertexCount(); ++i)
      if (m.part[i] == part && (best == m.vertexCount() || better(i, best))) best = i;
    return best;
  };
  const auto higher = [&](std::size_t a, std::size_t b) { return m.y_m[a] > m.y_m[b]; };
  const auto lower = [&](std::size_t a, std::size_t b) { return m.y_m[a] < m.y_m[b]; };
  const auto lefter = [&](std::size_t a, std::size_t b) { return m.z_m[a] > m.z_m[b]; };
  const auto righter = [&](std::size_t a, std::size_t b) { return m.z_m[a] < m.z_m[b]; };
  EXPECT_EQ(dominant(tipOf(MeshPart::of(Fin::FirstDorsal), higher)), bones::kFirstDorsal);
  EXPECT_EQ(dominant(tipOf(MeshPart::of(Fin::SecondDorsal), higher)), bones::kSecondDorsal);
  EXPECT_EQ(dominant(tipOf(MeshPart::of(Fin::Anal), lower)), bones::kAnal);
  EXPECT_EQ(dominant(tipOf(MeshPart::of(Fin::Caudal), lower)), bones::kCaudalLower);
  EXPECT_EQ(dominant(tipOf(MeshPart::of(Fin::PelvicLeft), lefter)), bones::kPelvic[bones::kLeft]);
  EXPECT_EQ(dominant(tipOf(MeshPart::of(Fin::PelvicRight), righter)),
            bones::kPelvic[bones::kRight]);
  const std::size_t pec = tipOf(MeshPart::of(Fin::PectoralLeft), lefter);
  const int j = dominant(pec);
  EXPECT_TRUE(j == bones::kPectoralAlpha[0] || j == bones::kPectoralCentre[0]) << j;
  EXPECT_EQ(dominant(tipOf(MeshPart::of(Fin::PectoralRight), righter)) - 4, j) << "mirrored";
}

TEST(SharkModel, WeightsChangeSmoothlyAlongTheBack) {
  const SharkMesh& m = shark();
  std::vector<std::pair<double, std::size_t>> midline;
  for (std::size_t i = 0; i < m.vertexCount(); ++i)
    if (isBody(m, i) && std::fabs(m.t[i] - 0.25f) < 1e-6f) midline.push_back({m.x_m[i], i});
  std::sort(midline.begin(), midline.end());
  ASSERT_GT(midline.size(), 100u);
  for (std::size_t k = 1; k < midline.size(); ++k) {
    const auto a = denseWeights(m, midline[k - 1].second), b = denseWeights(m, midline[k].second);
    double l1 = 0, largest = 0;
    for (int j = 0; j < bones::kCount; ++j) {
      l1 += std::fabs(a[j] - b[j]);
      largest = std::max(largest, std::fabs(a[j] - b[j]));
    }
    EXPECT_LT(largest, 0.1) << "at x = " << midline[k].first;
    EXPECT_LT(l1, 0.2) << "at x = " << midline[k].first;
  }
}

TEST(SharkModel, RestPoseSkinsToTheRestMesh) {
  const SharkMesh& m = shark();
  SkinnedVertices out;
  skinMesh(m, skeleton().restPose(), out);
  ASSERT_EQ(out.x_m.size(), m.vertexCount());
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    ASSERT_NEAR(out.x_m[i], m.x_m[i], 1e-6);
    ASSERT_NEAR(out.y_m[i], m.y_m[i], 1e-6);
    ASSERT_NEAR(out.z_m[i], m.z_m[i], 1e-6);
    ASSERT_NEAR(out.normal_x[i], m.normal_x[i], 1e-6);
    ASSERT_NEAR(out.normal_y[i], m.normal_y[i], 1e-6);
    ASSERT_NEAR(out.normal_z[i], m.normal_z[i], 1e-6);
  }
  EXPECT_THROW(skinMesh(m, std::vector<glm::mat4>(3), out), std::invalid_argument);
}

TEST(SharkModel, BentTailMovesTheTailNotTheNose) {
  const SharkMesh& m = shark();
  std::vector<glm::dquat> delta(bones::kCount, glm::dquat(1, 0, 0, 0));
  for (int k = 5; k < 10; ++k)
    delta[bones::kSpine[k]] = glm::angleAxis(glm::radians(20.0), glm::dvec3(0, 1, 0));
  std::vector<glm::mat4> pose;
  skeleton().poseModelMatrices(delta, pose);
  SkinnedVertices out;
  skinMesh(m, pose, out);
  for (int frame = 0; frame < 2; ++frame) skinMesh(m, pose, out);  // reuse: same answer
  double tail_moved = 1, nose_moved = 0;
  for (std::size_t i = 0; i < m.vertexCount(); ++i) {
    const double moved =
        glm::distance(glm::dvec3(out.x_m[i], out.y_m[i], out.z_m[i]), position(m, i));
    if (m.x_m[i] < 0.1) nose_moved = std::max(nose_moved, moved);
    if (m.x_m[i] > 0.85) tail_moved = std::min(tail_moved, moved);
    ASSERT_NEAR(glm::length(glm::dvec3(out.normal_x[i], out.normal_y[i], out.normal_z[i])), 1.0,
                1e-5);
  }
  EXPECT_LT(nose_moved, 1e-6);
  EXPECT_GT(tail_moved, 0.05) << "the tail swings by several centimetres";
}

TEST(SharkSkeleton, BonesAndChains) {
  const Skeleton& s = skeleton();
  ASSERT_EQ(s.boneCount(), bones::kCount);
  std::set<std::string> names;
  for (const Bone& b : s.bones()) EXPECT_TRUE(names.insert(b.name).second) << b.name;
  EXPECT_EQ(s.bone(bones::kRoot).parent, -1);
  EXPECT_EQ(s.findBone("root"), bones::kRoot);
  EXPECT_EQ(s.findBone("pectoral_alpha.L"), bones::kPectoralAlpha[bones::kLeft]);
  EXPECT_EQ(s.findBone("no such bone"), -1);
  // Head chain root -> spine_2 -> spine_1 -> spine_0, tail chain root -> spine_3 -> ... -> 9.
  EXPECT_EQ(s.bone(bones::kSpine[2]).parent, bones::kRoot);
  EXPECT_EQ(s.bone(bones::kSpine[1]).parent, bones::kSpine[2]);
  EXPECT_EQ(s.bone(bones::kSpine[0]).parent, bones::kSpine[1]);
  EXPECT_EQ(s.bone(bones::kSpine[3]).parent, bones::kRoot);
  for (int k = 4; k < 10; ++k) EXPECT_EQ(s.bone(bones::kSpine[k]).parent, bones::kSpine[k - 1]);
  for (int k = 0; k < 10; ++k) {
    const double pivot = s.restPivot_m(bones::kSpine[k]).x;
    EXPECT_NEAR(pivot, k < 3 ? 0.1 * (k + 1) : 0.1 * k, 1e-12) << k;
  }
  for (int side : {bones::kLeft, bones::kRight}) {
    for (int leaf :
         {bones::kPectoralAlpha[side], bones::kPectoralCentre[side], bones::kPectoralBeta[side]})
      EXPECT_EQ(s.bone(leaf).parent, bones::kPectoralConnect[side]);
    const int connect_parent = s.bone(bones::kPectoralConnect[side]).parent;
    EXPECT_TRUE(connect_parent >= bones::kSpine[0] && connect_parent <= bones::kSpine[9]);
    EXPECT_LT(s.restPivot_m(bones::kPectoralAlpha[side]).x,
              s.restPivot_m(bones::kPectoralBeta[side]).x);
    EXPECT_GT(s.restPivot_m(bones::kPectoralAlpha[side]).z * (side == bones::kLeft ? 1 : -1), 0.0);
  }
  std::vector<bool> seen(s.boneCount(), false);
  for (int i : s.depthFirstOrder()) {
    if (s.bone(i).parent >= 0) {
      EXPECT_TRUE(seen[s.bone(i).parent]) << "parents first";
    }
    seen[i] = true;
  }
  for (int i = 0; i < s.boneCount(); ++i) {
    const glm::dmat4 id = s.inverseBindMatrices()[i] * s.restModelMatrices()[i];
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(id[c][r], c == r ? 1.0 : 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace sharksim
