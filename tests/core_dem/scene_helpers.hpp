// Small scenes the engine tests share: a seeded random loose packing in a box of planes.
#pragma once

#include <random>

#include "demcal/dem/world.hpp"

namespace demcal::dem::testing {

// Box [0,L]^3 with six inward planes of the given law.
inline void add_box(World& w, double L, const LinearLaw& law) {
  const Vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& n : normals) {
    PlaneWall p;
    p.normal = n;
    p.point = Vec3{n.x < 0 ? L : 0.0, n.y < 0 ? L : 0.0, n.z < 0 ? L : 0.0};
    p.law = law;
    p.area = L * L;
    w.planes.push_back(p);
  }
}

// Random sequential placement of n non-overlapping spheres with radii log-uniform in
// [r_min, r_max] inside the box [0,L]^3 (seeded). Returns the number placed.
inline int random_packing(World& w, int n, double r_min, double r_max, double L, unsigned seed,
                          double rho = 2150.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> radii(n);
  for (double& r : radii) r = r_min * std::pow(r_max / r_min, u(rng));
  std::sort(radii.begin(), radii.end(), std::greater<>());
  int placed = 0;
  for (double r : radii) {
    for (int attempt = 0; attempt < 2000; ++attempt) {
      const Vec3 x{r + (L - 2 * r) * u(rng), r + (L - 2 * r) * u(rng), r + (L - 2 * r) * u(rng)};
      bool ok = true;
      for (std::size_t k = 0; k < w.bodies.size() && ok; ++k)
        ok = norm(w.bodies.pos[k] - x) > w.bodies.radius[k] + r;
      if (ok) {
        w.bodies.add_sphere(x, r, rho);
        ++placed;
        break;
      }
    }
  }
  return placed;
}

}  // namespace demcal::dem::testing
