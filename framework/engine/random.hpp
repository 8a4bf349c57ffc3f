#pragma once
// Counter-based random numbers: Philox4x32-10 (Salmon, Moraes, Dror, Shaw,
// "Parallel random numbers: as easy as 1, 2, 3", SC11). A block of four
// 32-bit words is a pure function of a 128-bit counter and a 64-bit key, so
// the numbers a particle receives at a step are fixed by (key, particle,
// step) alone: the same at any thread count, in any order of evaluation, and
// after a run is resumed from a checkpoint.
#include <array>
#include <cmath>
#include <cstdint>

namespace coagulum::random {

using Counter = std::array<std::uint32_t, 4>;
using Key = std::array<std::uint32_t, 2>;

// The Philox4x32 bijection with ten rounds: each round multiplies two words
// by the round constants, keeps high and low halves of the 64-bit products,
// mixes them with the other two words and the round key, and permutes; the
// key advances by the Weyl constants between rounds.
inline Counter philox4x32_10(Counter c, Key k) {
  constexpr std::uint32_t kM0 = 0xD2511F53u, kM1 = 0xCD9E8D57u;
  constexpr std::uint32_t kW0 = 0x9E3779B9u, kW1 = 0xBB67AE85u;
  for (int round = 0; round < 10; ++round) {
    if (round > 0) {
      k[0] += kW0;
      k[1] += kW1;
    }
    const std::uint64_t p0 = static_cast<std::uint64_t>(kM0) * c[0];
    const std::uint64_t p1 = static_cast<std::uint64_t>(kM1) * c[2];
    const auto hi0 = static_cast<std::uint32_t>(p0 >> 32), lo0 = static_cast<std::uint32_t>(p0);
    const auto hi1 = static_cast<std::uint32_t>(p1 >> 32), lo1 = static_cast<std::uint32_t>(p1);
    c = {hi1 ^ c[1] ^ k[0], lo1, hi0 ^ c[3] ^ k[1], lo0};
  }
  return c;
}

// A 32-bit word as a uniform number in the open interval (0, 1): the centre
// of one of 2^32 equal bins, so never 0 (log is finite) and never 1.
inline double open_uniform(std::uint32_t w) { return (static_cast<double>(w) + 0.5) * 0x1p-32; }

// Two independent standard normals from two words (Box-Muller). The largest
// magnitude reachable is sqrt(-2 ln(2^-33)) = 6.76.
inline void box_muller(std::uint32_t a, std::uint32_t b, double& z0, double& z1) {
  constexpr double two_pi = 6.283185307179586476925286766559;
  const double r = std::sqrt(-2.0 * std::log(open_uniform(a)));
  const double phi = two_pi * open_uniform(b);
  z0 = r * std::cos(phi);
  z1 = r * std::sin(phi);
}

// Four standard normals for (key, counter).
inline std::array<double, 4> normals4(const Counter& c, const Key& k) {
  const Counter w = philox4x32_10(c, k);
  std::array<double, 4> z;
  box_muller(w[0], w[1], z[0], z[1]);
  box_muller(w[2], w[3], z[2], z[3]);
  return z;
}

// One stream of normals per (seed, purpose, particle, step): the key is the
// 64-bit seed, the counter holds the particle (32 bits), the step (64 bits),
// and a 24-bit purpose tag beside an 8-bit block index, so that uses of the
// same seed for other purposes never meet the same counter.
struct Stream {
  Key key{0, 0};
  std::uint32_t purpose = 0;  // below 2^24

  Stream() = default;
  Stream(std::uint64_t seed, std::uint32_t purpose_tag)
      : key{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)},
        purpose(purpose_tag & 0xFFFFFFu) {}

  // n standard normals (n <= 1024) for a particle at a step, into out.
  void normals(std::uint64_t step, std::uint32_t particle, double* out, int n) const {
    for (int block = 0; 4 * block < n; ++block) {
      const Counter c{particle, static_cast<std::uint32_t>(step),
                      static_cast<std::uint32_t>(step >> 32),
                      (purpose << 8) | static_cast<std::uint32_t>(block)};
      const std::array<double, 4> z = normals4(c, key);
      for (int k = 0; k < 4 && 4 * block + k < n; ++k) out[4 * block + k] = z[k];
    }
  }
};

}  // namespace coagulum::random
