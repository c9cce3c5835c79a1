// skinMesh (SkinWeights.h): the per-frame cost of the shark, so written for speed. The matrices
// that influence a vertex are blended into one and applied once. Consecutive vertices with the
// same influences (a whole ring of the body: its weights depend on x only) form a run that
// shares one blend and is transformed four vertices at a time from the structure-of-arrays
// input, so the body costs a few instructions per vertex and only fin vertices blend each.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/shark/SkinWeights.h"

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace sharksim {
namespace {

struct Arrays {
  const float *x, *y, *z, *nx, *ny, *nz;
  float *ox, *oy, *oz, *onx, *ony, *onz;
};

// The blended matrix of one vertex: column-major 4x4 (columns 0-2 the linear part, column 3
// the translation). Weights are sorted, largest first, unused slots zero: a vertex on one bone
// (most of every fin) uses that bone's matrix as it is, the others blend only what they use.
const float* blend(const float* matrices, const std::uint16_t* j, const float* w, float* m) {
  const float* m0 = matrices + 16 * j[0];
  if (w[0] == 1.0f) return m0;
#if defined(__SSE2__)
  __m128 c[4];
  const __m128 w0 = _mm_set1_ps(w[0]);
  for (int k = 0; k < 4; ++k) c[k] = _mm_mul_ps(w0, _mm_loadu_ps(m0 + 4 * k));
  for (int r = 1; r < 4 && w[r] != 0.0f; ++r) {
    const float* mr = matrices + 16 * j[r];
    const __m128 wr = _mm_set1_ps(w[r]);
    for (int k = 0; k < 4; ++k) c[k] = _mm_add_ps(c[k], _mm_mul_ps(wr, _mm_loadu_ps(mr + 4 * k)));
  }
  for (int k = 0; k < 4; ++k) _mm_storeu_ps(m + 4 * k, c[k]);
#else
  for (int k = 0; k < 16; ++k) m[k] = w[0] * m0[k];
  for (int r = 1; r < 4 && w[r] != 0.0f; ++r)
    for (int k = 0; k < 16; ++k) m[k] += w[r] * matrices[16 * j[r] + k];
#endif
  return m;
}

void transformOne(const float* m, const Arrays& a, std::size_t i) {
  const float x = a.x[i], y = a.y[i], z = a.z[i];
  a.ox[i] = m[0] * x + m[4] * y + m[8] * z + m[12];
  a.oy[i] = m[1] * x + m[5] * y + m[9] * z + m[13];
  a.oz[i] = m[2] * x + m[6] * y + m[10] * z + m[14];
  const float nx = a.nx[i], ny = a.ny[i], nz = a.nz[i];
  const float tx = m[0] * nx + m[4] * ny + m[8] * nz;
  const float ty = m[1] * nx + m[5] * ny + m[9] * nz;
  const float tz = m[2] * nx + m[6] * ny + m[10] * nz;
  const float length2 = tx * tx + ty * ty + tz * tz;
#if defined(__SSE2__)
  float inv = _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(length2)));
  inv *= 1.5f - 0.5f * length2 * inv * inv;  // one Newton step, as transformRun
#else
  const float inv = 1.0f / std::sqrt(length2);
#endif
  a.onx[i] = tx * inv;
  a.ony[i] = ty * inv;
  a.onz[i] = tz * inv;
}

// Vertices [from, to) under one matrix.
void transformRun(const float* m, const Arrays& a, std::size_t from, std::size_t to) {
  std::size_t i = from;
#if defined(__SSE2__)
  __m128 e[16];
  for (int k = 0; k < 16; ++k) e[k] = _mm_set1_ps(m[k]);
  const __m128 half = _mm_set1_ps(0.5f), three_halves = _mm_set1_ps(1.5f);
  for (; i + 4 <= to; i += 4) {
    const __m128 x = _mm_loadu_ps(a.x + i), y = _mm_loadu_ps(a.y + i), z = _mm_loadu_ps(a.z + i);
    for (int r = 0; r < 3; ++r) {
      const __m128 v = _mm_add_ps(_mm_add_ps(_mm_mul_ps(e[r], x), _mm_mul_ps(e[4 + r], y)),
                                  _mm_add_ps(_mm_mul_ps(e[8 + r], z), e[12 + r]));
      _mm_storeu_ps((r == 0 ? a.ox : r == 1 ? a.oy : a.oz) + i, v);
    }
    const __m128 nx = _mm_loadu_ps(a.nx + i), ny = _mm_loadu_ps(a.ny + i),
                 nz = _mm_loadu_ps(a.nz + i);
    __m128 t[3];
    for (int r = 0; r < 3; ++r)
      t[r] = _mm_add_ps(_mm_add_ps(_mm_mul_ps(e[r], nx), _mm_mul_ps(e[4 + r], ny)),
                        _mm_mul_ps(e[8 + r], nz));
    const __m128 length2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(t[0], t[0]), _mm_mul_ps(t[1], t[1])),
                                      _mm_mul_ps(t[2], t[2]));
    // 1/sqrt by the 12-bit estimate and one Newton step: about 1e-7 relative.
    __m128 inv = _mm_rsqrt_ps(length2);
    inv = _mm_mul_ps(
        inv, _mm_sub_ps(three_halves, _mm_mul_ps(_mm_mul_ps(half, length2), _mm_mul_ps(inv, inv))));
    _mm_storeu_ps(a.onx + i, _mm_mul_ps(t[0], inv));
    _mm_storeu_ps(a.ony + i, _mm_mul_ps(t[1], inv));
    _mm_storeu_ps(a.onz + i, _mm_mul_ps(t[2], inv));
  }
#endif
  for (; i < to; ++i) transformOne(m, a, i);
}

// A vertex of its own (most fin vertices: their weights vary vertex by vertex).
using SingleVertex = void (*)(const float* matrices, const std::uint16_t* j, const float* w,
                              const Arrays& a, std::size_t i);

void singleVertex(const float* matrices, const std::uint16_t* j, const float* w, const Arrays& a,
                  std::size_t i) {
  float m[16];
  transformOne(blend(matrices, j, w, m), a, i);
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
// With AVX2 and FMA (checked at run time; the build targets plain x86-64), two columns fit one
// register, so a blend is two fused multiply-adds per bone: twice as fast as SSE here.
__attribute__((target("avx2,fma"))) void singleVertexAvx2(const float* matrices,
                                                          const std::uint16_t* j, const float* w,
                                                          const Arrays& a, std::size_t i) {
  const float* m0 = matrices + 16 * j[0];
  __m256 c01 = _mm256_loadu_ps(m0), c23 = _mm256_loadu_ps(m0 + 8);
  if (w[0] != 1.0f) {
    const __m256 w0 = _mm256_set1_ps(w[0]);
    c01 = _mm256_mul_ps(w0, c01);
    c23 = _mm256_mul_ps(w0, c23);
    for (int r = 1; r < 4 && w[r] != 0.0f; ++r) {
      const float* mr = matrices + 16 * j[r];
      const __m256 wr = _mm256_set1_ps(w[r]);
      c01 = _mm256_fmadd_ps(wr, _mm256_loadu_ps(mr), c01);
      c23 = _mm256_fmadd_ps(wr, _mm256_loadu_ps(mr + 8), c23);
    }
  }
  const __m256 sp = _mm256_fmadd_ps(
      c23, _mm256_setr_ps(a.z[i], a.z[i], a.z[i], a.z[i], 1, 1, 1, 1),
      _mm256_mul_ps(
          c01, _mm256_setr_ps(a.x[i], a.x[i], a.x[i], a.x[i], a.y[i], a.y[i], a.y[i], a.y[i])));
  const __m256 sn =
      _mm256_fmadd_ps(c23, _mm256_setr_ps(a.nz[i], a.nz[i], a.nz[i], a.nz[i], 0, 0, 0, 0),
                      _mm256_mul_ps(c01, _mm256_setr_ps(a.nx[i], a.nx[i], a.nx[i], a.nx[i], a.ny[i],
                                                        a.ny[i], a.ny[i], a.ny[i])));
  const __m128 p = _mm_add_ps(_mm256_castps256_ps128(sp), _mm256_extractf128_ps(sp, 1));
  __m128 n = _mm_add_ps(_mm256_castps256_ps128(sn), _mm256_extractf128_ps(sn, 1));
  const __m128 length2 = _mm_dp_ps(n, n, 0x7F);
  __m128 inv = _mm_rsqrt_ps(length2);
  inv = _mm_mul_ps(inv, _mm_fnmadd_ps(_mm_mul_ps(_mm_set1_ps(0.5f), length2), _mm_mul_ps(inv, inv),
                                      _mm_set1_ps(1.5f)));
  n = _mm_mul_ps(n, inv);
  float pv[4], nv[4];
  _mm_storeu_ps(pv, p);
  _mm_storeu_ps(nv, n);
  a.ox[i] = pv[0], a.oy[i] = pv[1], a.oz[i] = pv[2];
  a.onx[i] = nv[0], a.ony[i] = nv[1], a.onz[i] = nv[2];
}

// A run, eight vertices at a time.
__attribute__((target("avx2,fma"))) void transformRunAvx2(const float* m, const Arrays& a,
                                                          std::size_t from, std::size_t to) {
  std::size_t i = from;
  __m256 e[12];  // rows 0-2 of the four columns
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 3; ++r) e[3 * c + r] = _mm256_set1_ps(m[4 * c + r]);
  float* const out[3] = {a.ox, a.oy, a.oz};
  for (; i + 8 <= to; i += 8) {
    const __m256 x = _mm256_loadu_ps(a.x + i), y = _mm256_loadu_ps(a.y + i),
                 z = _mm256_loadu_ps(a.z + i);
    for (int r = 0; r < 3; ++r) {
      const __m256 v = _mm256_fmadd_ps(e[6 + r], z, e[9 + r]);
      _mm256_storeu_ps(out[r] + i, _mm256_fmadd_ps(e[r], x, _mm256_fmadd_ps(e[3 + r], y, v)));
    }
    const __m256 nx = _mm256_loadu_ps(a.nx + i), ny = _mm256_loadu_ps(a.ny + i),
                 nz = _mm256_loadu_ps(a.nz + i);
    __m256 t[3];
    for (int r = 0; r < 3; ++r)
      t[r] = _mm256_fmadd_ps(e[r], nx, _mm256_fmadd_ps(e[3 + r], ny, _mm256_mul_ps(e[6 + r], nz)));
    const __m256 length2 =
        _mm256_fmadd_ps(t[0], t[0], _mm256_fmadd_ps(t[1], t[1], _mm256_mul_ps(t[2], t[2])));
    __m256 inv = _mm256_rsqrt_ps(length2);
    inv = _mm256_mul_ps(inv, _mm256_fnmadd_ps(_mm256_mul_ps(_mm256_set1_ps(0.5f), length2),
                                              _mm256_mul_ps(inv, inv), _mm256_set1_ps(1.5f)));
    _mm256_storeu_ps(a.onx + i, _mm256_mul_ps(t[0], inv));
    _mm256_storeu_ps(a.ony + i, _mm256_mul_ps(t[1], inv));
    _mm256_storeu_ps(a.onz + i, _mm256_mul_ps(t[2], inv));
  }
  transformRun(m, a, i, to);
}
#endif

struct Kernels {
  SingleVertex single;
  void (*run)(const float* m, const Arrays& a, std::size_t from, std::size_t to);
};

Kernels chooseKernels() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    return {&singleVertexAvx2, &transformRunAvx2};
#endif
  return {&singleVertex, &transformRun};
}

bool sameInfluences(const std::uint16_t* j, const float* w) {
  return std::equal(j, j + 4, j - 4) && std::equal(w, w + 4, w - 4);
}

}  // namespace

void skinMesh(const SharkMesh& mesh, const std::vector<glm::mat4>& bone_model_matrices,
              SkinnedVertices& out) {
  const std::size_t bones = mesh.skin.inverse_bind_matrices.size();
  if (bone_model_matrices.size() != bones)
    throw std::invalid_argument("skinMesh: one model matrix per bone of the skin expected");
  const std::size_t n = mesh.vertexCount();
  if (mesh.skin.joints.size() != 4 * n || mesh.skin.weights.size() != 4 * n)
    throw std::invalid_argument("skinMesh: the mesh has no skin");
  // S_b = M_b B_b^-1 in double: at the rest pose it is the identity to rounding, so the rest
  // pose reproduces the mesh.
  out.skinning_matrices.resize(16 * bones);
  for (std::size_t b = 0; b < bones; ++b) {
    const glm::dmat4 s = glm::dmat4(bone_model_matrices[b]) * mesh.skin.inverse_bind_matrices[b];
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r)
        out.skinning_matrices[16 * b + 4 * c + r] = static_cast<float>(s[c][r]);
  }
  for (auto* v : {&out.x_m, &out.y_m, &out.z_m, &out.normal_x, &out.normal_y, &out.normal_z})
    if (v->size() != n) v->resize(n);

  const Arrays arrays{mesh.x_m.data(),      mesh.y_m.data(),      mesh.z_m.data(),
                      mesh.normal_x.data(), mesh.normal_y.data(), mesh.normal_z.data(),
                      out.x_m.data(),       out.y_m.data(),       out.z_m.data(),
                      out.normal_x.data(),  out.normal_y.data(),  out.normal_z.data()};
  const std::uint16_t* joints = mesh.skin.joints.data();
  const float* weights = mesh.skin.weights.data();
  const float* matrices = out.skinning_matrices.data();
  static const Kernels kernels = chooseKernels();
  float m[16];
  for (std::size_t i = 0; i < n;) {
    std::size_t end = i + 1;
    while (end < n && sameInfluences(joints + 4 * end, weights + 4 * end)) ++end;
    if (end - i == 1) {
      kernels.single(matrices, joints + 4 * i, weights + 4 * i, arrays, i);
    } else {
      kernels.run(blend(matrices, joints + 4 * i, weights + 4 * i, m), arrays, i, end);
    }
    i = end;
  }
}

}  // namespace sharksim
