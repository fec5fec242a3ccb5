#pragma once
// splitmix64 (Steele, Lea, Flood 2014): the same sequence on every platform, unlike the std::
// distributions, so that fuzz tests and random vectors are reproducible everywhere.
#include <cstddef>
#include <cstdint>

namespace mvl::test {

inline std::uint64_t splitmix(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

struct Rng {
  std::uint64_t state;
  std::uint64_t next() { return splitmix(state); }
  // Uniform enough in [0, n) for tests; 0 when n is 0.
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

}  // namespace mvl::test
