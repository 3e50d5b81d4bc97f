// Neighbour search against the brute-force oracle (every pair checked) on an 11:1
// polydisperse packing, fresh and after many moves and rebuilds; the walls' frame of the
// rebuild test against the plain displacement test (the same bits with a fixed step, since
// slots that do not touch add nothing) and against the brute-force touching pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "demcal/dem/neighbor_search.hpp"
#include "scene_helpers.hpp"

namespace demcal::dem {
namespace {

// Every touching pair has a slot (brute force over all pairs).
void expect_touching_pairs_listed(const World& w, int step) {
  const auto touching = brute_force_pairs(w.bodies.pos, w.bodies.radius, 0.0);
  const BallContacts& c = w.contacts();
  std::vector<std::uint64_t> slots;
  for (std::size_t k = 0; k < c.size(); ++k) slots.push_back(pair_key(c.i[k], c.j[k]));
  std::sort(slots.begin(), slots.end());
  for (std::uint64_t key : touching)
    ASSERT_TRUE(std::binary_search(slots.begin(), slots.end(), key)) << "step " << step;
}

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
    const auto expected = brute_force_pairs(w.bodies.pos, w.bodies.radius, skin);
    // The scan and the counting sort split over 1 to 4 threads (one search object, so its
    // buffers are reused across thread counts too).
    const int threads = 1 + round % 4;
    search.find_pairs(w.bodies.pos, w.bodies.radius, skin, pairs, threads);
    ASSERT_EQ(pairs, expected) << "round " << round << ", " << threads << " threads";
    EXPECT_GE(search.size_classes(), 4);
    for (Vec3& x : w.bodies.pos) x += Vec3{jitter(rng), jitter(rng), jitter(rng)};
  }
}

// The search's special cases against brute force: a large ball with 5, 12, 28 and 60 small
// partners (its partners are ordered by rank over 8, 16 or 32 places, or by std::sort past
// 32), radii exactly on the half-octave class bounds r_min 2^(k/2), and one search object
// reused over scenes with 7, then 1, then 7 size classes (its grids keep their memory).
TEST(NeighborSearch, SortWidthsClassBoundsAndReuseMatchBruteForce) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto cluster_scene = [&](std::vector<Vec3>& pos, std::vector<double>& rad) {
    pos.clear();
    rad.clear();
    const int sizes[] = {5, 12, 28, 60};
    for (int c = 0; c < 4; ++c) {
      const Vec3 centre{0.1 * c, 0.0, 0.0};
      pos.push_back(centre);
      rad.push_back(0.02);  // the large ball first: its index is the pairs' first
      for (int k = 0; k < sizes[c]; ++k) {  // small balls just off its surface
        Vec3 d{u(rng), u(rng), u(rng)};
        d = d * (1.0 / std::sqrt(norm2(d) + 1e-30));
        pos.push_back(centre + d * (0.02 + 0.002 + 0.0004 * (0.5 + 0.5 * u(rng))));
        rad.push_back(0.002);
      }
    }
    // Radii on the class bounds: r_min 2^(k/2), k = 0..6, in a row of touching balls.
    double x = 0.5;
    for (int k = 0; k <= 6; ++k) {
      const double r = 0.002 * std::exp2(0.5 * k);
      pos.push_back({x + r, 0.0, 0.0});
      rad.push_back(r);
      x += 2.0 * r - 1e-5;
    }
  };
  std::vector<Vec3> pos;
  std::vector<double> rad;
  NeighborSearch search;
  std::vector<std::uint64_t> pairs;
  for (int round = 0; round < 6; ++round) {
    const int threads = 1 + round % 2;
    if (round == 2 || round == 3) {  // equal balls: one class
      pos.clear();
      rad.clear();
      for (int k = 0; k < 300; ++k) {
        pos.push_back({0.01 * (k % 7), 0.01 * ((k / 7) % 7), 0.01 * (k / 49)});
        rad.push_back(0.0051);
      }
    } else {
      cluster_scene(pos, rad);
    }
    const double skin = 0.0005;
    search.find_pairs(pos, rad, skin, pairs, threads);
    ASSERT_EQ(pairs, brute_force_pairs(pos, rad, skin)) << "round " << round;
    EXPECT_EQ(search.size_classes(), round == 2 || round == 3 ? 1 : 7) << "round " << round;
  }
  // The largest ball of the clusters has more than 32 partners (the std::sort path).
  cluster_scene(pos, rad);
  search.find_pairs(pos, rad, 0.0005, pairs, 1);
  long first_of_60 = 0;
  const std::uint32_t big = 1 + 5 + 1 + 12 + 1 + 28;  // the fourth large ball
  for (const std::uint64_t key : pairs) first_of_60 += pair_first(key) == big ? 1 : 0;
  EXPECT_GT(first_of_60, 32);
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
    expect_touching_pairs_listed(w, 200 * (round + 1));
  }
  EXPECT_GT(w.rebuilds(), 3);
}

// A small triaxial cell: balls (radius ratio 4) inside a cylinder of radius 0.05 m between
// platens at z = 0 and 0.1 m, the cylinder under a servo.
World triaxial_cell(bool affine, double fixed_dt) {
  World w;
  w.settings.affine_rebuild = affine;
  w.settings.fixed_dt = fixed_dt;
  w.ball_law.effective_modulus = 1e8;
  w.ball_law.friction = 0.5;
  World box;
  testing::random_packing(box, 900, 0.002, 0.008, 0.1, 13);
  for (std::size_t b = 0; b < box.bodies.size(); ++b) {
    const Vec3 x = box.bodies.pos[b];
    const double r = box.bodies.radius[b];
    if (std::hypot(x.x - 0.05, x.y - 0.05) + r < 0.05) w.bodies.add_sphere(x, r, 2150.0);
  }
  PlaneWall bottom, top;
  bottom.normal = {0, 0, 1};
  bottom.point = {0, 0, 0};
  top.normal = {0, 0, -1};
  top.point = {0, 0, 0.1};
  bottom.law = top.law = w.ball_law;
  w.planes = {bottom, top};
  CylinderWall c;
  c.cx = c.cy = 0.05;
  c.radius = 0.05;
  c.law = w.ball_law;
  c.law.friction = 0.0;
  c.height_plane_a = 0;
  c.height_plane_b = 1;
  c.servo.enabled = true;
  c.servo.target_stress = 5e3;
  c.servo.max_speed = 0.2;
  w.cylinder = c;
  return w;
}

TEST(NeighborSearch, WallFrameKeepsEveryContactWithFewerRebuilds) {
  // Reference: the plain displacement test (a rebuild when any body has moved half the skin)
  // and brute force. With a fixed step the lists' extra (non-touching) slots change no sum,
  // so the walls' frame must give the same bits while rebuilding far less often.
  double dt = 0.0;
  {
    World probe = triaxial_cell(false, 0.0);
    probe.step(1);
    dt = probe.dt();
  }
  ASSERT_GT(dt, 0.0);
  World plain = triaxial_cell(false, dt), framed = triaxial_cell(true, dt);
  ASSERT_GT(plain.bodies.size(), 300u);
  // Consolidation: both platens' servos and the cylinder's to 5 kPa.
  for (World* w : {&plain, &framed}) {
    w->planes[1].speed = 0.0;
    for (PlaneWall& p : w->planes) {
      p.servo.enabled = true;
      p.servo.target_stress = 5e3;
      p.servo.max_speed = 0.2;
    }
  }
  // (Step counts kept small for the sanitizer build, where this test took 64 s at 25,000.)
  for (int k = 0; k < 32; ++k) {
    plain.step(250);
    framed.step(250);
    expect_touching_pairs_listed(framed, (k + 1) * 250);
  }
  // Loading: the top platen driven in at 0.2 m/s, the cylinder still under its servo.
  const long plain0 = plain.rebuilds(), framed0 = framed.rebuilds();
  for (World* w : {&plain, &framed}) {
    w->planes[1].servo.enabled = false;
    w->planes[1].speed = 0.2;
  }
  const double z0 = framed.planes[1].point.z;
  for (int k = 0; k < 40; ++k) {
    plain.step(250);
    framed.step(250);
    expect_touching_pairs_listed(framed, 8000 + (k + 1) * 250);
  }
  EXPECT_LT(framed.planes[1].point.z, z0 - 0.002);  // 10,000 steps at 0.2 m/s
  EXPECT_GT(framed.contacts().size(), 0u);
  for (std::size_t b = 0; b < plain.bodies.size(); ++b) {
    ASSERT_EQ(std::memcmp(&plain.bodies.pos[b], &framed.bodies.pos[b], sizeof(Vec3)), 0) << b;
    ASSERT_EQ(std::memcmp(&plain.bodies.vel[b], &framed.bodies.vel[b], sizeof(Vec3)), 0) << b;
  }
  EXPECT_EQ(plain.cylinder->radius, framed.cylinder->radius);
  EXPECT_EQ(plain.planes[1].stress, framed.planes[1].stress);
  // Fewer rebuilds, not many fewer: this loose cell's balls mostly move against the
  // walls' deformation (measured 51 against 64; the full specimen to its peak, 154 against
  // 179). The next test isolates the frame.
  const long n_plain = plain.rebuilds() - plain0, n_framed = framed.rebuilds() - framed0;
  EXPECT_LT(n_framed, n_plain) << "framed " << n_framed << ", plain " << n_plain;
}

TEST(NeighborSearch, WallFrameFollowsAHomogeneousDeformationWithoutRebuilds) {
  // Reference: the affine flow itself. Free balls (no contacts, no damping) whose velocities
  // are the platens' homogeneous compression, v_z = -V z / H, stay at a * z0 of the frame,
  // so they never leave it and the lists are never remade; the plain test remakes them each
  // time the top balls have moved half the skin.
  auto run = [](bool affine) {
    World w;
    w.settings.affine_rebuild = affine;
    w.settings.local_damping = 0.0;
    w.ball_law.effective_modulus = 1e7;
    const double H = 0.1, V = 0.1;
    for (int a = 0; a < 8; ++a)
      for (int b = 0; b < 8; ++b)
        for (int c = 0; c < 8; ++c) {
          const Vec3 x{0.00625 + 0.0125 * a, 0.00625 + 0.0125 * b, 0.00625 + 0.0125 * c};
          w.bodies.add_sphere(x, 0.004, 2150.0, Vec3{0, 0, -V * x.z / H});
        }
    testing::add_box(w, H, w.ball_law);
    w.planes[5].speed = V;  // the top platen (normal -z) moves in at V
    // 3,000 steps: about 13.6 % axial strain (the balls, 12.5 mm apart, never touch). The
    // bound a skin - (1 - a) 2 r_max reaches zero at 16.7 % here (measured: a rebuild at
    // step 3,421), so the frame itself runs out before the balls touch.
    w.step(3000);
    expect_touching_pairs_listed(w, 3000);
    return w;
  };
  World framed = run(true);
  const World plain = run(false);
  EXPECT_LT(framed.planes[5].point.z, 0.1 - 0.01);  // 10 % axial strain or more
  EXPECT_EQ(framed.rebuilds(), 1);                   // the first step's
  EXPECT_GT(plain.rebuilds(), 10);
  // On until the columns of balls close up and touch (at a = 0.64): only the bound's
  // (1 - a) 2 r_max term makes the lists follow (a margin of the plain skin misses them).
  bool touched = false;
  for (int k = 0; k < 300 && !touched; ++k) {
    framed.step(50);
    expect_touching_pairs_listed(framed, 3000 + 50 * (k + 1));
    for (double f : framed.contacts().fn) touched = touched || f > 0.0;
  }
  EXPECT_TRUE(touched);
  EXPECT_GT(framed.rebuilds(), 2);
}

TEST(NeighborSearch, WallFrameOnlyWhereEveryWallIsFramed) {
  // A plane without its opposite (here the top platen's partner is gone) leaves the test as
  // it was: the same rebuilds as with the frame off, step for step.
  auto run = [](bool affine) {
    World w = triaxial_cell(affine, 0.0);
    w.planes.erase(w.planes.begin());  // no bottom platen
    w.cylinder->height = 0.1;
    w.cylinder->height_plane_a = w.cylinder->height_plane_b = -1;
    w.settings.gravity = {0, 0, -9.81};
    w.step(3000);
    return w;
  };
  const World a = run(true), b = run(false);
  EXPECT_EQ(a.rebuilds(), b.rebuilds());
  EXPECT_GT(a.rebuilds(), 2);
  for (std::size_t k = 0; k < a.bodies.size(); ++k)
    ASSERT_EQ(std::memcmp(&a.bodies.pos[k], &b.bodies.pos[k], sizeof(Vec3)), 0) << k;
}

}  // namespace
}  // namespace demcal::dem
