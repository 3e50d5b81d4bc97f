// The bodies of a scene as field arrays (structure of arrays): spheres, some of which may be
// members of rigid clumps (a clump moves its members; see clumps.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "demcal/dem/vec3.hpp"

namespace demcal::dem {

// Degrees of freedom a scene fixes for a body; a fixed dof keeps its prescribed velocity.
enum BodyFlags : std::uint8_t {
  kFree = 0,
  kFixTranslation = 1,
  kFixRotation = 2,
  kClumpMember = 4,  // moved by its clump (World::clumps), never integrated on its own
};

struct Bodies {
  std::vector<Vec3> pos;
  std::vector<Vec3> vel;    // at the half step (central differences)
  std::vector<Vec3> omega;  // angular velocity, half step
  std::vector<Vec3> force;  // total contact + body force of the current step
  std::vector<Vec3> torque;
  std::vector<double> radius;
  std::vector<double> density;
  std::vector<double> mass;         // real mass, kg
  std::vector<double> inv_mass;     // inertial (possibly density-scaled) inverse mass
  std::vector<double> inv_inertia;  // inertial inverse moment of inertia
  std::vector<std::uint8_t> flags;

  std::size_t size() const { return pos.size(); }

  // Adds a sphere of radius r and density rho; returns its index.
  std::size_t add_sphere(const Vec3& x, double r, double rho, const Vec3& v = {},
                         const Vec3& w = {}, std::uint8_t flag = kFree);

  // Sets radius and recomputes mass and inertia (used by radius-expansion packing).
  void set_radius(std::size_t i, double r);

  void reserve(std::size_t n);
};

}  // namespace demcal::dem
