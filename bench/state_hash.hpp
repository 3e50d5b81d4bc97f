// The benchmarks' state hash: FNV-1a over the bits of positions, velocities and spins. Equal
// hashes mean bitwise equal states (to compare thread counts or engine variants).
#pragma once

#include <cstdint>
#include <vector>

#include "demcal/dem/bodies.hpp"

namespace demcal::bench {

inline std::uint64_t state_hash(const dem::Bodies& B) {
  std::uint64_t h = 1469598103934665603ULL;
  auto mix = [&](const std::vector<dem::Vec3>& v) {
    const auto* p = reinterpret_cast<const unsigned char*>(v.data());
    for (std::size_t k = 0; k < v.size() * sizeof(dem::Vec3); ++k)
      h = (h ^ p[k]) * 1099511628211ULL;
  };
  mix(B.pos);
  mix(B.vel);
  mix(B.omega);
  return h;
}

}  // namespace demcal::bench
