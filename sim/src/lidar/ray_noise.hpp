#pragma once
// Counter-based random numbers for per-ray noise: the value for (seed, ray, stream) is the same
// whichever thread casts the ray, so scans are bit-identical for a seed.

#include <cmath>
#include <cstdint>

namespace slammot::sim {

inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// The seed half of a uniform stream's hash: constant over a scan, so the per-ray loop hoists it.
inline std::uint64_t uniformKey(std::uint64_t seed, std::uint64_t stream) {
  return splitmix64(seed ^ (stream * 0xD1B54A32D192ED03ull));
}

/// Uniform in (0, 1) for a key from uniformKey.
inline double uniformFromKey(std::uint64_t key, std::uint64_t ray) {
  const std::uint64_t h = splitmix64(key + ray);
  return (static_cast<double>(h >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

/// Uniform in (0, 1).
inline double hashUniform(std::uint64_t seed, std::uint64_t ray, std::uint64_t stream) {
  return uniformFromKey(uniformKey(seed, stream), ray);
}

/// The seed half of the Gaussian stream's hash (see uniformKey).
inline std::uint64_t gaussianKey(std::uint64_t seed) {
  return splitmix64(seed ^ 0x5851F42D4C957F2Dull);
}

/// Zero-mean, unit-variance, near-Gaussian draw for a key from gaussianKey: Irwin-Hall sum of four
/// 16-bit uniforms from one hash, standardised (exact variance, tails cut at 3.46 sigma). A
/// fraction of the cost of Box-Muller, which matters at ~10^5 returns per scan.
inline double gaussianFromKey(std::uint64_t key, std::uint64_t ray) {
  const std::uint64_t h = splitmix64(key + ray);
  const double sum =
      static_cast<double>((h & 0xFFFF) + ((h >> 16) & 0xFFFF) + ((h >> 32) & 0xFFFF) + (h >> 48)) +
      2.0;                                            // four (k + 0.5), k in [0, 65535]
  return (sum / 65536.0 - 2.0) * 1.7320508075688772;  // (sum of 4 U - 2) / sqrt(4 / 12)
}

inline double hashGaussian(std::uint64_t seed, std::uint64_t ray) {
  return gaussianFromKey(gaussianKey(seed), ray);
}

}  // namespace slammot::sim
