// Neighbour search against the brute-force oracle (every pair checked) on an 11:1
// polydisperse packing, fresh and after many moves and rebuilds.
#include <gtest/gtest.h>

#include <random>

#include "demcal/dem/neighbor_search.hpp"
#include "scene_helpers.hpp"

namespace demcal::dem {
namespace {

TEST(NeighborSearch, MatchesBruteForceAtRadiusRatio11) {
  World w;
  const int placed = testing::random_packing(w, 1500, 0.00235, 0.0256, 0.4, 7);
  ASSERT_GT(placed, 1000);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> jitter(0.0, 0.002);
  NeighborSearch search;
  std::vector<std::uint64_t> pairs;
  for (int round = 0; round < 20; ++round) {
    const double skin = 0.001 * (1 + round % 3);
    search.find_pairs(w.bodies.pos, w.bodies.radius, skin, pairs);
    const auto expected = brute_force_pairs(w.bodies.pos, w.bodies.radius, skin);
    ASSERT_EQ(pairs, expected) << "round " << round;
    EXPECT_GE(search.size_classes(), 4);
    for (Vec3& x : w.bodies.pos) x += Vec3{jitter(rng), jitter(rng), jitter(rng)};
  }
}

TEST(NeighborSearch, WorldContactsFollowMotion) {
  // The engine's slots must always contain every touching pair (brute force), across rebuilds.
  World w;
  w.settings.local_damping = 0.0;
  w.ball_law.effective_modulus = 1e7;
  w.ball_law.friction = 0.3;
  testing::add_box(w, 0.2, w.ball_law);
  testing::random_packing(w, 400, 0.003, 0.012, 0.2, 11);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> v(0.0, 0.5);
  for (Vec3& x : w.bodies.vel) x = {v(rng), v(rng), v(rng)};
  for (int round = 0; round < 20; ++round) {
    w.step(200);
    const auto touching = brute_force_pairs(w.bodies.pos, w.bodies.radius, 0.0);
    const BallContacts& c = w.contacts();
    std::vector<std::uint64_t> slots;
    for (std::size_t k = 0; k < c.size(); ++k) slots.push_back(pair_key(c.i[k], c.j[k]));
    for (std::uint64_t key : touching)
      ASSERT_TRUE(std::binary_search(slots.begin(), slots.end(), key)) << "round " << round;
  }
  EXPECT_GT(w.rebuilds(), 3);
}

}  // namespace
}  // namespace demcal::dem
