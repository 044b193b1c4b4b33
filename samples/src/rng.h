#pragma once
// A portable seeded random source: std::mt19937_64 is specified bit for bit by the standard,
// but the std distributions are not, so the draws are made here.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace indoorkit::samples::internal {

class Rng {
 public:
  explicit Rng(uint64_t seed) : gen_(seed) {}
  /// Uniform in [0, 1).
  double U() { return double(gen_() >> 11) * (1.0 / 9007199254740992.0); }
  double U(double lo, double hi) { return lo + (hi - lo) * U(); }
  /// Uniform integer in [lo, hi].
  int I(int lo, int hi) { return lo + int(U() * double(hi - lo + 1)); }
  bool B(double p_true) { return U() < p_true; }
  double N(double mean = 0, double sd = 1) {
    const double u1 = std::max(U(), 1e-300), u2 = U();
    return mean + sd * std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * M_PI * u2);
  }
  template <typename T>
  const T& Pick(const std::vector<T>& v) { return v[size_t(I(0, int(v.size()) - 1))]; }
  uint64_t Next() { return gen_(); }
  /// An independent stream for a sub-task, so adding draws in one part keeps the others.
  Rng Fork(uint64_t salt) { return Rng(gen_() ^ (salt * 0x9E3779B97F4A7C15ULL)); }

 private:
  std::mt19937_64 gen_;
};

}  // namespace indoorkit::samples::internal
