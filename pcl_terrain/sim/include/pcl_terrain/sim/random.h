#pragma once
/// \file random.h
/// \brief Counter-based random numbers: a value depends only on (seed, stream, index), so every
/// pixel draws the same numbers whatever the order or thread it is computed in, and no
/// implementation-defined std:: distribution changes the output between standard libraries.

#include <cmath>
#include <cstdint>

namespace pcl_terrain::sim {

/// \brief SplitMix64 finaliser: a well-mixed 64-bit hash of x.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// \brief Deterministic stream of uniform and normal numbers.
class Rng {
 public:
  /// \brief A stream identified by a seed, a stream id (what it is for) and an index (which pixel).
  Rng(std::uint64_t seed, std::uint64_t stream, std::uint64_t index = 0)
      : state_(mix64(seed ^ mix64(stream * 0x632BE59BD9B4E019ull + index))) {}
  /// \brief Next 64 random bits.
  std::uint64_t next() { return mix64(state_++); }
  /// \brief Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }
  /// \brief Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// \brief Standard normal (Box-Muller).
  double normal() {
    double u1 = uniform();
    const double u2 = uniform();
    if (u1 < 1e-300) u1 = 1e-300;
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
  /// \brief Integer in [0, n).
  std::uint64_t below(std::uint64_t n) { return n == 0 ? 0 : next() % n; }

 private:
  std::uint64_t state_;
};

}  // namespace pcl_terrain::sim
