// shadePacketAvx2: LidarScanner::shadeColumn's per-ray arithmetic on the eight lanes of a packet.
// Each step is the scalar code's IEEE operation (no FMA, sums in the scalar code's order), and the
// hashes are the same 64-bit integer arithmetic, so every output bit is the scalar path's.

#include "shade_avx2.hpp"

#include <atomic>
#include <cmath>
#include <cstdlib>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

#include "ray_noise.hpp"

namespace slammot::sim {
namespace {

#define SLAMMOT_AVX2 __attribute__((target("avx2")))

/// a * b mod 2^64 per 64-bit lane (AVX2 has no 64-bit multiply): al bl + ((ah bl + al bh) << 32).
SLAMMOT_AVX2 inline __m256i mul64(__m256i a, __m256i b) {
  const __m256i cross = _mm256_mullo_epi32(a, _mm256_shuffle_epi32(b, 0xB1));
  const __m256i sum = _mm256_add_epi32(cross, _mm256_srli_epi64(cross, 32));
  return _mm256_add_epi64(_mm256_mul_epu32(a, b), _mm256_slli_epi64(sum, 32));
}

/// splitmix64 (ray_noise.hpp) per lane.
SLAMMOT_AVX2 inline __m256i splitmix(__m256i x) {
  x = _mm256_add_epi64(x, _mm256_set1_epi64x(static_cast<long long>(0x9E3779B97F4A7C15ull)));
  x = mul64(_mm256_xor_si256(x, _mm256_srli_epi64(x, 30)),
            _mm256_set1_epi64x(static_cast<long long>(0xBF58476D1CE4E5B9ull)));
  x = mul64(_mm256_xor_si256(x, _mm256_srli_epi64(x, 27)),
            _mm256_set1_epi64x(static_cast<long long>(0x94D049BB133111EBull)));
  return _mm256_xor_si256(x, _mm256_srli_epi64(x, 31));
}

/// Exact double of integers below 2^52 (no AVX2 conversion from 64-bit integers): the integer
/// in the mantissa of 2^52, minus 2^52.
SLAMMOT_AVX2 inline __m256d smallToDouble(__m256i v) {
  const __m256i magic = _mm256_set1_epi64x(0x4330000000000000ll);
  return _mm256_sub_pd(_mm256_castsi256_pd(_mm256_or_si256(v, magic)), _mm256_castsi256_pd(magic));
}

/// uniformFromKey per lane: h >> 11 (< 2^53) converted exactly as two halves below 2^26 and 2^27.
SLAMMOT_AVX2 inline __m256d uniform(__m256i key_plus_ray) {
  const __m256i v = _mm256_srli_epi64(splitmix(key_plus_ray), 11);
  const __m256d hi = smallToDouble(_mm256_srli_epi64(v, 26));
  const __m256d lo = smallToDouble(_mm256_and_si256(v, _mm256_set1_epi64x((1ll << 26) - 1)));
  const __m256d d = _mm256_add_pd(_mm256_mul_pd(hi, _mm256_set1_pd(67108864.0)), lo);
  return _mm256_mul_pd(_mm256_add_pd(d, _mm256_set1_pd(0.5)),
                       _mm256_set1_pd(1.0 / 9007199254740992.0));
}

/// gaussianFromKey per lane.
SLAMMOT_AVX2 inline __m256d gaussian(__m256i key_plus_ray) {
  const __m256i h = splitmix(key_plus_ray), m16 = _mm256_set1_epi64x(0xFFFF);
  const __m256i sum = _mm256_add_epi64(
      _mm256_add_epi64(_mm256_and_si256(h, m16), _mm256_and_si256(_mm256_srli_epi64(h, 16), m16)),
      _mm256_add_epi64(_mm256_and_si256(_mm256_srli_epi64(h, 32), m16), _mm256_srli_epi64(h, 48)));
  const __m256d s = _mm256_add_pd(smallToDouble(sum), _mm256_set1_pd(2.0));
  return _mm256_mul_pd(
      _mm256_sub_pd(_mm256_mul_pd(s, _mm256_set1_pd(1.0 / 65536.0)), _mm256_set1_pd(2.0)),
      _mm256_set1_pd(1.7320508075688772));
}

/// Cosine of incidence per lane (lidar_cast.cpp incidence()): object lanes' normals from box
/// space, norm and dot in Eigen's order x + (y + z), 1 for a degenerate normal.
SLAMMOT_AVX2 inline __attribute__((always_inline)) __m256 incidence8(const RayHitPacket& rh,
                                                                     const float (&f)[5][kPacket],
                                                                     __m256 is_obj) {
  __m256 nx = _mm256_load_ps(rh.hit.Ng_x), ny = _mm256_load_ps(rh.hit.Ng_y),
         nz = _mm256_load_ps(rh.hit.Ng_z);
  if (_mm256_movemask_ps(is_obj)) {
    const __m256 sx = _mm256_div_ps(nx, _mm256_load_ps(f[0])),
                 sy = _mm256_div_ps(ny, _mm256_load_ps(f[1])),
                 sz = _mm256_div_ps(nz, _mm256_load_ps(f[2]));
    const __m256 c = _mm256_load_ps(f[3]), s = _mm256_load_ps(f[4]);
    nx = _mm256_blendv_ps(nx, _mm256_sub_ps(_mm256_mul_ps(c, sx), _mm256_mul_ps(s, sy)), is_obj);
    ny = _mm256_blendv_ps(ny, _mm256_add_ps(_mm256_mul_ps(s, sx), _mm256_mul_ps(c, sy)), is_obj);
    nz = _mm256_blendv_ps(nz, sz, is_obj);
  }
  const __m256 dx = _mm256_load_ps(rh.ray.dir_x), dy = _mm256_load_ps(rh.ray.dir_y),
               dz = _mm256_load_ps(rh.ray.dir_z);
  const __m256 norm = _mm256_sqrt_ps(_mm256_add_ps(
      _mm256_mul_ps(nx, nx), _mm256_add_ps(_mm256_mul_ps(ny, ny), _mm256_mul_ps(nz, nz))));
  const __m256 dot = _mm256_add_ps(_mm256_mul_ps(nx, dx),
                                   _mm256_add_ps(_mm256_mul_ps(ny, dy), _mm256_mul_ps(nz, dz)));
  const __m256 abs_dot = _mm256_andnot_ps(_mm256_set1_ps(-0.0f), dot);
  return _mm256_blendv_ps(_mm256_set1_ps(1.0f), _mm256_div_ps(abs_dot, norm),
                          _mm256_cmp_ps(norm, _mm256_setzero_ps(), _CMP_GT_OQ));
}

/// All-ones lanes where `codes` is `c`.
SLAMMOT_AVX2 inline __m256 isCode(__m256i codes, std::int32_t c) {
  return _mm256_castsi256_ps(_mm256_cmpeq_epi32(codes, _mm256_set1_epi32(c)));
}

SLAMMOT_AVX2 inline __m256d load4(const float* p) { return _mm256_cvtps_pd(_mm_load_ps(p)); }

/// The double-precision half of the shading for lanes o .. o + 3: noise, drop-out, the return in
/// the output frame (shadeColumn's expressions, term by term).
SLAMMOT_AVX2 inline __attribute__((always_inline)) void shadeHalf(
    const ScanConstants& k, const RayHitPacket& rh, int r, int o, const ShadeLanes& L,
    const float* inten, const std::int32_t* hit, BlockShade& out) {
  const std::size_t j = static_cast<std::size_t>(r) * kPacket + static_cast<std::size_t>(o);
  const __m256d I = load4(inten + o), range = load4(rh.ray.tfar + o);
  const __m256i ray = _mm256_add_epi64(
      _mm256_load_si256(reinterpret_cast<const __m256i*>(L.ray0 + o)), _mm256_set1_epi64x(r));
  const __m256i noise_ray =
      _mm256_add_epi64(_mm256_set1_epi64x(static_cast<long long>(k.noise_key)), ray);
  const __m256i drop_ray =
      _mm256_add_epi64(_mm256_set1_epi64x(static_cast<long long>(k.drop_key)), ray);
  const __m256d noisy = _mm256_add_pd(
      range, _mm256_mul_pd(_mm256_set1_pd(k.range_noise_sigma_m), gaussian(noise_ray)));
  const __m256d weak = _mm256_set1_pd(k.weak_intensity_limit),
                p0 = _mm256_set1_pd(k.dropout_probability);
  const __m256d p_weak =
      _mm256_add_pd(p0, _mm256_mul_pd(_mm256_set1_pd(k.weak_dropout_probability),
                                      _mm256_sub_pd(_mm256_set1_pd(1.0), _mm256_div_pd(I, weak))));
  const __m256d p_drop = _mm256_blendv_pd(p0, p_weak, _mm256_cmp_pd(I, weak, _CMP_LT_OQ));
  const int dropped = _mm256_movemask_pd(
      _mm256_or_pd(_mm256_cmp_pd(noisy, _mm256_set1_pd(k.min_range_m), _CMP_LT_OQ),
                   _mm256_cmp_pd(uniform(drop_ray), p_drop, _CMP_LT_OQ)));
  for (int q = 0; q < 4; ++q) out.kept[j + q] = hit[o + q] & ~(dropped >> q) & 1;
  __m256d pw[3];
  const float* dir[3] = {rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z};
  for (int a = 0; a < 3; ++a)
    pw[a] = _mm256_add_pd(_mm256_load_pd(L.origin[a] + o), _mm256_mul_pd(noisy, load4(dir[a] + o)));
  float* dst[3] = {out.x.data() + j, out.y.data() + j, out.z.data() + j};
  for (int a = 0; a < 3; ++a) {  // Eigen's Isometry3d * Vector3d: ((R0 p0 + R1 p1) + R2 p2) + t
    const double* T = &L.T_out[4 * a][0];
    const __m256d v = _mm256_add_pd(
        _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(_mm256_load_pd(T + o), pw[0]),
                                    _mm256_mul_pd(_mm256_load_pd(T + kPacket + o), pw[1])),
                      _mm256_mul_pd(_mm256_load_pd(T + 2 * kPacket + o), pw[2])),
        _mm256_load_pd(T + 3 * kPacket + o));
    _mm_storeu_ps(dst[a], _mm256_cvtpd_ps(v));
  }
}

}  // namespace

/// The CPU (and OS, which __builtin_cpu_supports checks too) runs AVX2, and no one opted out.
bool haveAvx2() { return __builtin_cpu_supports("avx2") && !std::getenv("SLAMMOT_NO_AVX2"); }

SLAMMOT_AVX2 void shadePacketAvx2(const ScanConstants& k, const RayHitPacket& rh, int r,
                                  const ShadeLanes& lanes, BlockShade& out) {
  const Scene::Impl& m = *k.scene;
  const std::size_t j = static_cast<std::size_t>(r) * kPacket;
  std::int32_t* code = out.code.data() + j;
  alignas(32) float f[5][kPacket], att[kPacket], inten[kPacket];
  alignas(32) std::int32_t hit[kPacket], is_obj[kPacket];
  const __m256i invalid = _mm256_set1_epi32(-1);
  const __m256i inst = _mm256_load_si256(reinterpret_cast<const __m256i*>(rh.hit.instID[0]));
  if (_mm256_movemask_epi8(_mm256_cmpeq_epi32(inst, invalid)) == -1) {  // static hits only
    for (int i = 0; i < kPacket; ++i)
      code[i] = m.hitCode(RTC_INVALID_GEOMETRY_ID, rh.hit.geomID[i], -1);
    _mm256_store_si256(reinterpret_cast<__m256i*>(is_obj), _mm256_setzero_si256());
  } else {
    for (int i = 0; i < kPacket; ++i) {
      const unsigned id = rh.hit.instID[0][i];
      const int obj = m.objectIndex(id);
      code[i] = m.hitCode(id, rh.hit.geomID[i], obj);
      is_obj[i] = obj >= 0 ? -1 : 0;
      static constexpr ObjectNormalFrame kNone{1.0f, 1.0f, 1.0f, 1.0f, 0.0f};
      const ObjectNormalFrame& fr = obj >= 0 ? k.frames[static_cast<std::size_t>(obj)] : kNone;
      f[0][i] = fr.length_m, f[1][i] = fr.width_m, f[2][i] = fr.height_m;
      f[3][i] = fr.cos_yaw, f[4][i] = fr.sin_yaw;
    }
  }
  // The attenuation's argument as the scalar code forms it, then std::exp lane by lane.
  alignas(32) float arg[kPacket];
  _mm256_store_ps(arg,
                  _mm256_mul_ps(_mm256_set1_ps(-k.attenuation_per_m), _mm256_load_ps(rh.ray.tfar)));
  for (int i = 0; i < kPacket; ++i) att[i] = std::exp(arg[i]);
  const __m256i codes = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(code));
  __m256 refl = _mm256_set1_ps(reflectivity(0));  // reflectivity(), one kind at a time
  for (const std::int32_t kind : {kHitGround, kHitBuilding, kHitObstacle})
    refl = _mm256_blendv_ps(refl, _mm256_set1_ps(reflectivity(kind)), isCode(codes, kind));
  const __m256 hit_mask = _mm256_xor_ps(isCode(codes, kHitNothing), _mm256_castsi256_ps(invalid));
  _mm256_store_si256(reinterpret_cast<__m256i*>(hit),
                     _mm256_srli_epi32(_mm256_castps_si256(hit_mask), 31));
  const __m256 cos_inc = incidence8(
      rh, f, _mm256_castsi256_ps(_mm256_load_si256(reinterpret_cast<const __m256i*>(is_obj))));
  const __m256 raw = _mm256_mul_ps(_mm256_mul_ps(refl, cos_inc), _mm256_load_ps(att));
  const __m256 I = _mm256_min_ps(_mm256_max_ps(raw, _mm256_setzero_ps()), _mm256_set1_ps(1.0f));
  _mm256_store_ps(inten, I);
  _mm256_storeu_ps(out.intensity.data() + j, I);
  _mm256_storeu_ps(out.range.data() + j,
                   _mm256_blendv_ps(_mm256_set1_ps(k.tfar), _mm256_load_ps(rh.ray.tfar), hit_mask));
  shadeHalf(k, rh, r, 0, lanes, inten, hit, out);
  shadeHalf(k, rh, r, 4, lanes, inten, hit, out);
}

/// Reciprocals kept finite: a zero component gives +-1e30, and the slab test below then sees
/// the ray as parallel to that slab (inside it for every t or for none, no inf * 0).
SLAMMOT_AVX2 inline __m256 finiteInverse(__m256 d) {
  const __m256 tiny =
      _mm256_cmp_ps(_mm256_andnot_ps(_mm256_set1_ps(-0.0f), d), _mm256_set1_ps(1e-30f), _CMP_LT_OQ);
  return _mm256_blendv_ps(_mm256_div_ps(_mm256_set1_ps(1.0f), d), _mm256_set1_ps(1e30f), tiny);
}

SLAMMOT_AVX2 bool objectLanesAvx2(const RayHitPacket& rh, const int* valid,
                                  const std::vector<NearObject>& near, int* lanes) {
  // A slab test against each near object's box (tighter than its sphere for a car: the sphere
  // reaches 3 m above it), from t = 0 to the static hit; the boxes' margin covers the rounding.
  const __m256 ix = finiteInverse(_mm256_load_ps(rh.ray.dir_x)),
               iy = finiteInverse(_mm256_load_ps(rh.ray.dir_y)),
               iz = finiteInverse(_mm256_load_ps(rh.ray.dir_z)), t = _mm256_load_ps(rh.ray.tfar);
  __m256 worst = _mm256_set1_ps(1.0f);  // min over boxes of entry - exit: <= 0 where reached
  for (const NearObject& s : near) {
    const __m256 ax = _mm256_mul_ps(_mm256_set1_ps(s.lo.x()), ix),
                 bx = _mm256_mul_ps(_mm256_set1_ps(s.hi.x()), ix),
                 ay = _mm256_mul_ps(_mm256_set1_ps(s.lo.y()), iy),
                 by = _mm256_mul_ps(_mm256_set1_ps(s.hi.y()), iy),
                 az = _mm256_mul_ps(_mm256_set1_ps(s.lo.z()), iz),
                 bz = _mm256_mul_ps(_mm256_set1_ps(s.hi.z()), iz);
    const __m256 entry = _mm256_max_ps(_mm256_max_ps(_mm256_min_ps(ax, bx), _mm256_min_ps(ay, by)),
                                       _mm256_max_ps(_mm256_min_ps(az, bz), _mm256_setzero_ps()));
    const __m256 exit = _mm256_min_ps(_mm256_min_ps(_mm256_max_ps(ax, bx), _mm256_max_ps(ay, by)),
                                      _mm256_min_ps(_mm256_max_ps(az, bz), t));
    worst = _mm256_min_ps(worst, _mm256_sub_ps(entry, exit));
  }
  const __m256i reach = _mm256_castps_si256(_mm256_cmp_ps(worst, _mm256_setzero_ps(), _CMP_LE_OQ));
  const __m256i out =
      _mm256_and_si256(reach, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(valid)));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(lanes), out);
  return !_mm256_testz_si256(out, out);
}

}  // namespace slammot::sim

#else  // not x86-64 GCC/Clang: the scalar path only

namespace slammot::sim {
bool haveAvx2() { return false; }
void shadePacketAvx2(const ScanConstants&, const RayHitPacket&, int, const ShadeLanes&,
                     BlockShade&) {}
bool objectLanesAvx2(const RayHitPacket&, const int*, const std::vector<NearObject>&, int*) {
  return false;
}
}  // namespace slammot::sim

#endif

namespace slammot::sim {
namespace {
std::atomic<bool> avx2_shading{haveAvx2()};
}  // namespace

bool avx2Shading() { return avx2_shading.load(std::memory_order_relaxed); }
void setAvx2Shading(bool on) { avx2_shading.store(on && haveAvx2(), std::memory_order_relaxed); }

}  // namespace slammot::sim
