// Sphere bookkeeping: mass and inertia from radius and density.
#include "demcal/dem/bodies.hpp"

#include <numbers>

namespace demcal::dem {

namespace {
double sphere_mass(double r, double rho) {
  return rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}
}  // namespace

std::size_t Bodies::add_sphere(const Vec3& x, double r, double rho, const Vec3& v, const Vec3& w,
                               std::uint8_t flag) {
  pos.push_back(x);
  vel.push_back(v);
  omega.push_back(w);
  force.emplace_back();
  torque.emplace_back();
  radius.push_back(r);
  density.push_back(rho);
  const double m = sphere_mass(r, rho);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * r * r));
  flags.push_back(flag);
  return pos.size() - 1;
}

void Bodies::set_radius(std::size_t i, double r) {
  radius[i] = r;
  const double m = sphere_mass(r, density[i]);
  mass[i] = m;
  inv_mass[i] = 1.0 / m;
  inv_inertia[i] = 1.0 / (0.4 * m * r * r);
}

void Bodies::reserve(std::size_t n) {
  pos.reserve(n);
  vel.reserve(n);
  omega.reserve(n);
  force.reserve(n);
  torque.reserve(n);
  radius.reserve(n);
  density.reserve(n);
  mass.reserve(n);
  inv_mass.reserve(n);
  inv_inertia.reserve(n);
  flags.reserve(n);
}

}  // namespace demcal::dem
