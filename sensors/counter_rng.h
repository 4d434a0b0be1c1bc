#pragma once
// Counter-based random numbers: every value is a pure function of (seed, stream, frame,
// counter), so frames rendered in any order, on any number of threads, are identical
// (pbrt-v4 seeds its samplers the same way: Hash(pixel, seed)). Nothing here has state.

#include <array>
#include <cstdint>

namespace etasim {

/// SplitMix64 finaliser (Steele, Lea & Flood 2014): a bijective avalanche mix of 64 bits.
inline uint64_t Mix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// Hash of several 64-bit words, order-sensitive.
inline uint64_t HashWords(uint64_t a, uint64_t b) {
  return Mix64(a ^ Mix64(b));
}
inline uint64_t HashWords(uint64_t a, uint64_t b, uint64_t c) {
  return HashWords(HashWords(a, b), c);
}
inline uint64_t HashWords(uint64_t a, uint64_t b, uint64_t c, uint64_t d) {
  return HashWords(HashWords(a, b, c), d);
}

/// Stable 64-bit hash of a string (FNV-1a then mixed), for naming streams.
uint64_t HashString(const char* s);

namespace detail {
inline constexpr int kNormalCells = 4096;
/// Normal quantiles at p = i / kNormalCells (ends pulled in by half a cell).
extern const std::array<float, kNormalCells + 1> kNormalQuantileCells;
}  // namespace detail
// Inline: the sensor models draw two per pixel, and a call plus a guarded static per draw
// cost several percent of a frame.
/// Standard normal quantile by table with linear interpolation: 2^12 cells over (0, 1).
/// Tails are clipped at about +/-3.9 sigma, which is harmless for sensor noise.
inline float GaussianFromBits(uint64_t bits) {
  const auto& t = detail::kNormalQuantileCells;
  const uint32_t cell = static_cast<uint32_t>(bits >> 52);  // 12 bits
  // 24 bits, converted from int32: the same float (exact either way), but an unsigned 64-bit
  // conversion is a branchy sequence on x86-64 and was a fifth of the depth model's pass 1.
  const float frac =
      static_cast<float>(static_cast<int32_t>((bits >> 28) & 0xffffff)) * (1.0f / 16777216.0f);
  return t[cell] + (t[cell + 1] - t[cell]) * frac;
}

/// A family of random values for one (seed, stream, frame); index it by counter (pixel) and
/// channel (which quantity).
class CounterRng {
 public:
  CounterRng(uint64_t seed, uint64_t stream, uint64_t frame)
      : key_(HashWords(seed, stream, frame)) {}
  uint64_t Bits(uint64_t counter, uint32_t channel = 0) const {
    return Mix64(key_ ^ Mix64(counter * 0x100000001b3ull + channel));
  }
  /// Uniform in [0, 1).
  float Uniform(uint64_t counter, uint32_t channel = 0) const {
    return static_cast<float>(static_cast<int32_t>(Bits(counter, channel) >> 40)) *
           (1.0f / 16777216.0f);  // as above
  }
  float Gaussian(uint64_t counter, uint32_t channel = 0) const {
    return GaussianFromBits(Bits(counter, channel));
  }

 private:
  uint64_t key_;
};

}  // namespace etasim
