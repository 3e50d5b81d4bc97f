// Rigid clumps of overlapping spheres (DESIGN.md §4): the shape of a clump (its member
// spheres), the mass properties of their union (overlaps counted once) and the clump state
// as field arrays. Member spheres stay ordinary bodies for contact detection; World sums
// their forces onto the clump and moves them with it. Scenes without clumps never touch this.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "demcal/dem/quaternion.hpp"
#include "demcal/dem/vec3.hpp"

namespace demcal::dem {

// Member spheres of a clump in its own shape frame.
struct ClumpShape {
  std::vector<Vec3> centre;
  std::vector<double> radius;
};

// Mass properties of the union of a shape's spheres per unit density: volume (m^3), centroid
// (shape frame), principal moments (m^5, ascending) and the principal axes as the rotation
// principal frame -> shape frame.
struct UnionProperties {
  double volume = 0.0;
  Vec3 centroid;
  Vec3 principal;
  Quat axes;
};

// Integrates the union over the shape's bounding box: a midpoint rule on `columns` x
// `columns` columns across the two shorter box sides, each column's z-extent (the union of
// its sphere chords) integrated exactly. Deterministic; the relative volume error is about
// 1e-6 at the default (tests/core_dem/test_clumps.cpp measures it against the lens formula).
// Throws DemError(Setup) for an empty shape or a non-positive radius.
UnionProperties union_properties(const ClumpShape& shape, int columns = 800);

// The clump state. Index k runs over clumps; members of k are body indices
// member[member_start[k] .. member_start[k + 1]).
struct Clumps {
  std::vector<Vec3> pos;             // centroid
  std::vector<Vec3> vel;             // half step
  std::vector<Vec3> ang_mom;         // world-frame angular momentum (inertial moments), half step
  std::vector<Vec3> omega;           // world-frame angular velocity, half step
  std::vector<Vec3> force;           // net force of the current step (contacts + gravity)
  std::vector<Vec3> torque;          // net torque about the centroid
  std::vector<Quat> orient;          // principal frame -> world
  std::vector<double> mass;          // real, kg
  std::vector<double> inv_mass;      // inertial (possibly density-scaled)
  std::vector<Vec3> inertia;         // real principal moments, kg m^2
  std::vector<Vec3> inv_inertia;     // inertial principal inverse moments
  std::vector<double> volume;        // m^3 of the union at the current scale
  std::vector<double> density;       // kg/m^3
  std::vector<double> scale;         // size relative to the shape given to add
  std::vector<double> unit_volume;   // at scale 1, per unit density
  std::vector<Vec3> unit_principal;  // at scale 1, per unit density
  std::vector<std::uint8_t> flags;   // BodyFlags
  std::vector<std::uint32_t> member_start{0};
  std::vector<std::uint32_t> member;  // body index of each member
  std::vector<Vec3> unit_offset;      // member centre - centroid, principal frame, scale 1
  std::vector<double> unit_radius;    // member radius at scale 1
  std::vector<std::int32_t> of_body;  // clump of each body (-1: a free sphere); may be short

  std::size_t size() const { return pos.size(); }
  bool empty() const { return pos.empty(); }
  std::int32_t clump_of(std::size_t body) const {
    return body < of_body.size() ? of_body[body] : -1;
  }
};

}  // namespace demcal::dem
