#pragma once

#include <cstdint>
#include <random>

namespace contextslam::eval {

// Independent random streams of one simulation: each part of the simulator draws from its own
// engine, so that changing one sensor's settings does not change another's noise.
enum class RandomStream : std::uint32_t {
  kWorld = 1,  // random landmarks and people
  kLidar = 2,
  kOdometry = 3,
  kContext = 4,
};

// The engine for 'stream' of a run with 'seed' (same arguments, same sequence).
inline std::mt19937_64 MakeEngine(std::uint64_t seed, RandomStream stream) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(stream)};
  return std::mt19937_64(sequence);
}

}  // namespace contextslam::eval
