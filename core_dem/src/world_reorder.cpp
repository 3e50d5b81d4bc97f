// Renumbering the bodies of a running World (World::reorder_bodies, World::sort_bodies_morton):
// every per-body array and the per-body wall history move with their body, and each contact
// slot keeps its history under the new numbers. A large specimen is stored in Morton order,
// but its balls drift from that order as it deforms, and the contact kernel's look-ups of
// neighbours then miss the caches; a protocol re-sorts now and then.
#include <algorithm>
#include <numeric>
#include <sstream>

#include "demcal/dem/world.hpp"

namespace demcal::dem {

namespace {

// out[k] = v[order[k]] for every k.
template <class T>
void permute(std::vector<T>& v, const std::vector<std::size_t>& order) {
  if (v.empty()) return;
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}

}  // namespace

void World::reorder_bodies(const std::vector<std::size_t>& order) {
  const std::size_t n = bodies.size();
  if (order.size() != n) {
    std::ostringstream m;
    m << "reorder_bodies: the order has " << order.size() << " entries for " << n
      << " bodies (it must list every body once)";
    throw DemError(DemError::Kind::Setup, m.str());
  }
  if (!clumps.empty())
    throw DemError(DemError::Kind::Setup,
                   "reorder_bodies: not supported with clumps (their members keep body indices)");
  // new_of[old body] = its new index; each old index must appear exactly once.
  constexpr std::uint32_t kUnset = 0xffffffffu;
  std::vector<std::uint32_t> new_of(n, kUnset);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t b = order[k];
    if (b >= n || new_of[b] != kUnset) {
      std::ostringstream m;
      m << "reorder_bodies: entry " << k << " is " << b << ", "
        << (b >= n ? "not a body index" : "listed twice") << " (allowed: each of 0.." << n - 1
        << " once)";
      throw DemError(DemError::Kind::Setup, m.str());
    }
    new_of[b] = static_cast<std::uint32_t>(k);
  }
  Bodies& B = bodies;
  for (auto* v : {&B.pos, &B.vel, &B.omega, &B.force, &B.torque}) permute(*v, order);
  for (auto* v : {&B.radius, &B.density, &B.mass, &B.inv_mass, &B.inv_inertia})
    permute(*v, order);
  permute(B.flags, order);
  // Wall history, [body * n_walls + wall]: whole rows move.
  const std::size_t nw = static_cast<std::size_t>(n_walls());
  if (nw > 0 && wall_shear_.size() == n * nw) {
    std::vector<Vec3> out(wall_shear_.size());
    for (std::size_t k = 0; k < n; ++k)
      std::copy_n(wall_shear_.begin() + static_cast<std::ptrdiff_t>(order[k] * nw), nw,
                  out.begin() + static_cast<std::ptrdiff_t>(k * nw));
    wall_shear_.swap(out);
  }
  // Contact slots: renumber, keep i < j, and sort by (i, j) again, which the next rebuild's
  // merge needs. Swapping a pair's ends turns n around: the vectors stored "on j" (shear
  // force, last force, bond shear force and bending moment) change sign; the normal forces and
  // the twisting moment about n (both factors turn) do not.
  BallContacts& C = contacts_;
  const std::size_t nc = C.size();
  const bool bonds = C.has_bonds();
  for (std::size_t c = 0; c < nc; ++c) {
    const std::uint32_t a = new_of[C.i[c]], b = new_of[C.j[c]];
    if (a < b) {
      C.i[c] = a;
      C.j[c] = b;
      continue;
    }
    C.i[c] = b;
    C.j[c] = a;
    C.shear[c] = C.shear[c] * -1.0;
    if (c < C.force.size()) C.force[c] = C.force[c] * -1.0;
    if (bonds) {
      C.bond_fs[c] = C.bond_fs[c] * -1.0;
      C.bond_mb[c] = C.bond_mb[c] * -1.0;
    }
  }
  std::vector<std::size_t> slots(nc);
  std::iota(slots.begin(), slots.end(), std::size_t{0});
  std::sort(slots.begin(), slots.end(), [&C](std::size_t x, std::size_t y) {
    return C.i[x] != C.i[y] ? C.i[x] < C.i[y] : C.j[x] < C.j[y];
  });
  permute(C.i, slots);
  permute(C.j, slots);
  for (auto* v : {&C.shear, &C.force, &C.bond_fs, &C.bond_mb}) permute(*v, slots);
  for (auto* v : {&C.fn, &C.damp_n, &C.damp_s, &C.bond_fn, &C.bond_mt}) permute(*v, slots);
  permute(C.bonded, slots);
  permute(C.broke, slots);
  // Everything else indexed by body or slot (lists, partitions, packed records, positions
  // at the last rebuild) is remade by the rebuild this forces; the time step and the energy
  // baseline stay (a renumbering changes neither).
  stale_ = true;
  owned_.valid = false;
  guards_.bodies_renumbered();
}

std::vector<std::size_t> World::sort_bodies_morton() {
  std::vector<std::size_t> order = morton_order(bodies.pos);
  reorder_bodies(order);
  return order;
}

}  // namespace demcal::dem
