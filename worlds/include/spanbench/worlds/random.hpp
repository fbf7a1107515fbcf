// Counter-based random numbers: a draw is a pure function of its key (seed, frame, index, ...),
// so results do not depend on thread count or on the order in which work is scheduled.
#pragma once

#include <cmath>
#include <cstdint>

namespace spanbench::random {

/// SplitMix64 finaliser: a strong 64-bit mix.
constexpr std::uint64_t Mix(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

/// A key from any number of integer parts.
constexpr std::uint64_t Key(std::uint64_t a) { return Mix(a); }
template <class... Rest>
constexpr std::uint64_t Key(std::uint64_t a, std::uint64_t b, Rest... rest) {
    return Key(Mix(a) ^ (b + 0x632BE59BD9B4E019ull), static_cast<std::uint64_t>(rest)...);
}

/// A small sequential stream started from a key; cheap to create per ray or sample.
class Stream {
  public:
    explicit constexpr Stream(std::uint64_t key) : state_(key) {}
    std::uint64_t NextU64() { return Mix(state_++); }
    /// Uniform in [0, 1).
    double Uniform() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }
    double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
    /// Standard normal (Box–Muller; one value per call, deterministic).
    double Normal() {
        const double u1 = 1.0 - Uniform();  // (0, 1]
        const double u2 = Uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
    }
    bool Bernoulli(double p) { return Uniform() < p; }

  private:
    std::uint64_t state_;
};

}  // namespace spanbench::random
