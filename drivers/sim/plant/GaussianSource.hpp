#pragma once
// Standard normal deviates from std::mt19937_64, computed here (Box-Muller on 53-bit uniforms)
// rather than by std::normal_distribution, whose algorithm the standard leaves to each library:
// the same seed gives the same machine and the same gusts with any compiler.
#include <cmath>
#include <cstdint>
#include <random>

namespace m3::sim {

class GaussianSource {
  public:
    explicit GaussianSource(std::uint64_t seed) : generator_(seed) {}

    double next() {
        if (hasSpare_) {
            hasSpare_ = false;
            return spare_;
        }
        // u1 in (0, 1], u2 in [0, 1): log(u1) is finite.
        const double u1 = (static_cast<double>(generator_() >> 11) + 1.0) * 0x1.0p-53;
        const double u2 = static_cast<double>(generator_() >> 11) * 0x1.0p-53;
        const double radius = std::sqrt(-2.0 * std::log(u1));
        const double angle = 2.0 * 3.14159265358979323846 * u2;
        spare_ = radius * std::sin(angle);
        hasSpare_ = true;
        return radius * std::cos(angle);
    }

  private:
    std::mt19937_64 generator_;
    double spare_ = 0.0;
    bool hasSpare_ = false;
};

}  // namespace m3::sim
