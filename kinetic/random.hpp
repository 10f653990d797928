// The DSMC's random numbers: xoshiro256++ (Blackman & Vigna, ACM TOMS 47, 36 (2021),
// doi:10.1145/3460772), seeded through splitmix64, with the few distributions the collision
// sampling needs.

// Why not GSL here: the collision loop draws 4 to 6 numbers per candidate pair, and GSL's
// gsl_rng_uniform is an indirect call per number, slower than this inlined generator. More
// importantly the whole generator state is four 64-bit words: it goes into DsmcState as plain numbers, so a checkpoint restores the stream bit for bit on any platform
// (GSL's state is an opaque, layout-dependent byte blob). GSL is still used for the initial
// conditions (coupling/dsmc_setup), as MD does.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>

#include "core/vec.hpp"

namespace shaker::kinetic {

using RngState = std::array<std::uint64_t, 4>;

inline std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The state a seed expands to (never all zero, which xoshiro forbids).
inline RngState rng_state_from_seed(std::uint64_t seed) {
  RngState s{};
  std::uint64_t x = seed;
  for (auto& w : s) w = splitmix64(x);
  if ((s[0] | s[1] | s[2] | s[3]) == 0) s[0] = 1;
  return s;
}

class Rng {
 public:
  explicit Rng(const RngState& s) : s_(s) {}
  const RngState& state() const { return s_; }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform on [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  // Uniform on (0, 1].
  double uniform_pos() { return (static_cast<double>(next() >> 11) + 1.0) * 0x1.0p-53; }

  // Uniform integer in [0, n), n >= 1, without bias (Lemire, ACM TOMACS 29, 3 (2019)).
  std::uint32_t below(std::uint32_t n) {
    std::uint64_t m = static_cast<std::uint64_t>(static_cast<std::uint32_t>(next() >> 32)) * n;
    auto low = static_cast<std::uint32_t>(m);
    if (low < n) {
      const std::uint32_t threshold = static_cast<std::uint32_t>(-n) % n;
      while (low < threshold) {
        m = static_cast<std::uint64_t>(static_cast<std::uint32_t>(next() >> 32)) * n;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

  // A point uniform in the unit disc (rejection from the square); returns x^2 + y^2 < 1.
  double disc(double& x, double& y) {
    double s;
    do {
      x = 2.0 * uniform() - 1.0;
      y = 2.0 * uniform() - 1.0;
      s = x * x + y * y;
    } while (s >= 1.0);
    return s;
  }

  // Unit vector uniform on the sphere (Marsaglia, Ann. Math. Stat. 43, 645 (1972)).
  Vec3 sphere() {
    double x, y;
    const double s = disc(x, y);
    const double f = 2.0 * std::sqrt(1.0 - s);
    return {f * x, f * y, 1.0 - 2.0 * s};
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  RngState s_;
};

// Orthonormal e1, e2 completing the unit vector n to a right-handed basis, without branches on
// small components (Duff et al., J. Computer Graphics Techniques 6, 1 (2017)).
inline void orthonormal_basis(const Vec3& n, Vec3& e1, Vec3& e2) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double b = n.x() * n.y() * a;
  e1 = Vec3(1.0 + sign * n.x() * n.x() * a, sign * b, -sign * n.x());
  e2 = Vec3(b, sign + n.y() * n.y() * a, -n.y());
}

// The contact normal of a Boltzmann collision: the pair's relative velocity g (|g| > 0) points
// along u = g/|g|; the normal n (from grain 2 to grain 1) is drawn on the approaching hemisphere
// g . n < 0 with density proportional to |g . n| (the hard-sphere collision kernel). With a point
// (x, y) uniform in the unit disc, n = -sqrt(1 - x^2 - y^2) u + x e1 + y e2 has exactly this
// density (Malley's method: cos(theta) = sqrt(1 - s) is distributed as sqrt(uniform)).
inline Vec3 kernel_normal(Rng& rng, const Vec3& u) {
  Vec3 e1, e2;
  orthonormal_basis(u, e1, e2);
  double x, y;
  const double s = rng.disc(x, y);
  return -std::sqrt(1.0 - s) * u + x * e1 + y * e2;
}

}  // namespace shaker::kinetic
