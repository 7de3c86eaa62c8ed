// The renderer's noise: a generator of its own (splitmix64 + Box-Muller) so the same scene gives
// the same bytes on every standard library, and the Kinect-like depth noise model.
#pragma once

#include <cmath>
#include <cstdint>
#include <utility>

namespace groundcell::render {

/** splitmix64 (Steele, Lea, Flood 2014): tiny, fast, and fully specified. */
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  uint64_t Next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /** Uniform in [0, 1) with 53 random bits. */
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }
  /** Two independent standard normal samples (Box-Muller). */
  std::pair<double, double> NormalPair() {
    const double u1 = 1.0 - Uniform();  // (0, 1]: log is finite
    const double u2 = Uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 6.283185307179586 * u2;
    return {r * std::cos(a), r * std::sin(a)};
  }

 private:
  uint64_t state_;
};

/** Standard deviation (metres) of a depth reading at camera depth z metres (Kinect-like). */
inline double KinectSigma(double z_m) {
  return 0.0012 + 0.0019 * (z_m - 0.4) * (z_m - 0.4);
}

}  // namespace groundcell::render
