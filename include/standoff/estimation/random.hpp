#pragma once
// Per-run random streams of the Monte Carlo driver (docs/estimation.md, "Determinism").
//
// Run r of a study with seed S draws every random number from its own std::mt19937_64, seeded
// with run_stream_seed(S, r) = mix(mix(S) xor r), where mix is the splitmix64 finaliser
// (Steele, Lea and Flood 2014; the seeding function recommended for the xoshiro generators). mix
// is a bijection of 64-bit words with full avalanche, so neighbouring seeds and neighbouring run
// indices give unrelated engine seeds. A run's numbers therefore depend only on (S, r), never on
// which thread ran it or in what order: outputs are bit-identical for any thread count.
#include <cstdint>
#include <random>

namespace standoff {

// The splitmix64 output function applied to `value` (one step from state `value - golden`).
constexpr std::uint64_t splitmix64_mix(std::uint64_t value) {
  std::uint64_t z = value + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// The engine seed of run `run` of a study seeded with `seed`.
constexpr std::uint64_t run_stream_seed(std::uint64_t seed, std::uint64_t run) {
  return splitmix64_mix(splitmix64_mix(seed) ^ run);
}

// The generator of run `run`.
inline std::mt19937_64 run_stream(std::uint64_t seed, std::uint64_t run) {
  return std::mt19937_64(run_stream_seed(seed, run));
}

}  // namespace standoff
