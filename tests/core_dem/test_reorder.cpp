// World::reorder_bodies: renumbering a running world moves every body's state and keeps each
// contact's history with its pair. References: the unrenumbered run (the same physics to
// rounding over a short run; a renumbering changes only the order of each body's sums) and
// the round trip (a renumbering and its inverse restore the state bit for bit).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <random>

#include "demcal/dem/world.hpp"
#include "scene_helpers.hpp"

using namespace demcal::dem;

namespace {

// A bonded box, compacted by one moving wall, bonds installed and loaded until some break:
// sliding, bonds, wall history and rebuilds all carry state.
World bonded_box(int threads) {
  World w;
  w.settings.threads = threads;
  w.ball_law.effective_modulus = 1e8;
  w.ball_law.friction = 0.5;
  w.ball_law.beta_n = 0.2;
  w.ball_law.beta_s = 0.1;
  ParallelBondLaw b;
  b.effective_modulus = 1e6;
  b.tensile_strength = 1e4;
  b.cohesion = 1e4;
  w.bond_law = b;
  LinearLaw wall = w.ball_law;
  wall.friction = 0.3;
  // Small enough for the sanitizer build (each step there is ~30x slower).
  demcal::dem::testing::add_box(w, 0.07, wall);
  demcal::dem::testing::random_packing(w, 500, 0.002, 0.006, 0.07, 9);
  w.settings.gravity = {0, 0, -200.0};  // settles the loose packing into contact quickly
  w.planes[5].speed = 0.2;
  w.step(5000);
  w.install_bonds(2e-4);
  w.step(1000);
  return w;
}

std::vector<std::size_t> shuffled(std::size_t n, unsigned seed) {
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), std::mt19937_64(seed));
  return order;
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(Vec3) * a.size()) == 0;
}

}  // namespace

TEST(Reorder, RoundTripRestoresTheStateBitwise) {
  World w = bonded_box(1);
  World ref = w;
  const std::size_t n = w.bodies.size();
  // The scene carries the history the renumbering must keep: sliding and sticking contacts
  // with shear force, intact bonds, broken bonds.
  long sheared = 0;
  for (const Vec3& s : w.contacts().shear) sheared += norm2(s) > 0.0;
  EXPECT_GT(sheared, 200);
  EXPECT_GT(w.bonds_intact(), 200);
  EXPECT_GT(w.bonds_broken(), 0);
  const std::vector<std::size_t> order = shuffled(n, 5);
  w.reorder_bodies(order);
  for (std::size_t k = 0; k < n; k += 97) {
    EXPECT_EQ(w.bodies.pos[k].x, ref.bodies.pos[order[k]].x);
    EXPECT_EQ(w.bodies.radius[k], ref.bodies.radius[order[k]]);
  }
  // Slots stay sorted by (i, j) with i < j.
  const BallContacts& C = w.contacts();
  ASSERT_EQ(C.size(), ref.contacts().size());
  for (std::size_t c = 0; c < C.size(); ++c) {
    ASSERT_LT(C.i[c], C.j[c]);
    if (c > 0) {
      ASSERT_TRUE(C.i[c - 1] < C.i[c] || (C.i[c - 1] == C.i[c] && C.j[c - 1] < C.j[c]));
    }
  }
  std::vector<std::size_t> inverse(n);
  for (std::size_t k = 0; k < n; ++k) inverse[order[k]] = k;
  w.reorder_bodies(inverse);
  EXPECT_TRUE(same_bits(w.bodies.pos, ref.bodies.pos));
  EXPECT_TRUE(same_bits(w.bodies.vel, ref.bodies.vel));
  EXPECT_TRUE(same_bits(w.bodies.omega, ref.bodies.omega));
  const BallContacts& R = ref.contacts();
  EXPECT_EQ(C.i, R.i);
  EXPECT_EQ(C.j, R.j);
  EXPECT_TRUE(same_bits(C.shear, R.shear));
  EXPECT_TRUE(same_bits(C.bond_fs, R.bond_fs));
  EXPECT_TRUE(same_bits(C.bond_mb, R.bond_mb));
  EXPECT_EQ(C.bond_fn, R.bond_fn);
  EXPECT_EQ(C.bond_mt, R.bond_mt);
  EXPECT_EQ(C.bonded, R.bonded);
  // Both continue alike once the reference also rebuilds at this step (a renumbering forces
  // a rebuild; re-setting the law does the same without changing anything else).
  ref.set_ball_law(ref.ball_law);
  w.step(1000);
  ref.step(1000);
  EXPECT_TRUE(same_bits(w.bodies.pos, ref.bodies.pos));
  EXPECT_EQ(w.bonds_broken(), ref.bonds_broken());
}

TEST(Reorder, RenumberedRunFollowsTheSameBodies) {
  World ref = bonded_box(1);
  World w = ref;
  const std::size_t n = w.bodies.size();
  const std::vector<std::size_t> order = shuffled(n, 17);
  w.reorder_bodies(order);
  ref.set_ball_law(ref.ball_law);  // the same rebuild step as the renumbered world
  w.step(300);
  ref.step(300);
  // Only the order of each body's sums differs: the trajectories agree to rounding noise
  // (measured: 2.2e-18 m at most; with the sign flip of the shear history, of the bond's
  // shear force or of its bending moment left out, 1.8e-5 to 8e-5 m on this box or a larger
  // one). Bound: 1e-12 m.
  double worst = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    worst = std::max(worst, norm(w.bodies.pos[k] - ref.bodies.pos[order[k]]));
  EXPECT_LT(worst, 1e-12);
  EXPECT_EQ(w.bonds_broken(), ref.bonds_broken());
  EXPECT_EQ(w.bonds_intact(), ref.bonds_intact());
  EXPECT_NEAR(w.planes[5].normal_force, ref.planes[5].normal_force,
              1e-9 * std::abs(ref.planes[5].normal_force));
  // A Morton sort of a packing keeps the same bodies too.
  World m = ref;
  const std::vector<std::size_t> morton = m.sort_bodies_morton();
  ASSERT_EQ(morton.size(), n);
  for (std::size_t k = 0; k < n; k += 101) EXPECT_EQ(m.bodies.pos[k].z, ref.bodies.pos[morton[k]].z);
}

// A renumbering between steps is part of the inputs: the run after it is the same at any
// thread count (the same check as Assembly.BitwiseIdenticalAtOneAndTwoThreads).
TEST(Reorder, BitwiseIdenticalAtOneAndTwoThreadsAfterASort) {
  const World base = bonded_box(1);
  auto run = [&base](int threads) {
    World w = base;
    w.settings.threads = threads;
    w.sort_bodies_morton();
    w.step(1000);
    return w;
  };
  const World a = run(1), b = run(2);
  EXPECT_TRUE(same_bits(a.bodies.pos, b.bodies.pos));
  EXPECT_TRUE(same_bits(a.bodies.vel, b.bodies.vel));
  EXPECT_EQ(a.bonds_broken(), b.bonds_broken());
}

TEST(Reorder, RefusesAnOrderThatIsNotAPermutation) {
  World w;
  w.bodies.add_sphere({0, 0, 0}, 0.01, 2000);
  w.bodies.add_sphere({0.03, 0, 0}, 0.01, 2000);
  w.bodies.add_sphere({0.06, 0, 0}, 0.01, 2000);
  auto message = [&w](const std::vector<std::size_t>& order) {
    try {
      w.reorder_bodies(order);
    } catch (const DemError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({0, 1}).find("2 entries for 3 bodies"), std::string::npos);
  EXPECT_NE(message({0, 1, 1}).find("entry 2 is 1, listed twice"), std::string::npos);
  EXPECT_NE(message({0, 1, 7}).find("entry 2 is 7, not a body index"), std::string::npos);
  // Nothing moved.
  EXPECT_EQ(w.bodies.pos[1].x, 0.03);
  EXPECT_EQ(w.bodies.pos[2].x, 0.06);
}
