// splitmix64 (Steele, Lea & Flood 2014): a fixed, portable pseudo-random sequence from any seed.
// compax writes its own generator instead of using <random>'s engines and distributions because
// the distributions' algorithms are implementation-defined: the same seed must give the same bed,
// bit for bit, whatever the standard library.
#pragma once

#include <cstdint>

namespace compax {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next()
  {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }

  // Uniform in [0, 1): the top 53 bits, so every value is a double exactly.
  double uniform() { return (double)(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

}  // namespace compax
