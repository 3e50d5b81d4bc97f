// Many-body checks: energy conservation of a frictionless undamped assembly (reference:
// the conserved Hamiltonian of elastic collisions), a servo wall reaching and holding a target
// stress, and bitwise identical states at 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>
#include <random>
#include <utility>
#include <vector>

#include "scene_helpers.hpp"

namespace demcal::dem {
namespace {

TEST(Assembly, FrictionlessUndampedConservesEnergy) {
  // A frictionless packing compacted by servo walls to 20 kPa, then released undamped with
  // the walls at rest: kinetic + strain energy must stay constant. (A dilute gas of
  // colliding balls drifts more, 0.65 % over 1e5 steps at safety 0.8, from the force jump
  // at each contact onset; that case belongs to the stability map.)
  World w;
  w.settings.local_damping = 0.7;
  w.ball_law.effective_modulus = 1e7;
  w.ball_law.friction = 0.0;
  testing::add_box(w, 0.1, w.ball_law);
  testing::random_packing(w, 300, 0.004, 0.008, 0.1, 21);
  for (int k : {1, 3, 5}) {
    w.planes[k].servo.enabled = true;
    w.planes[k].servo.target_stress = 2e4;
    w.planes[k].servo.max_speed = 0.2;
  }
  w.step(20000);
  for (PlaneWall& p : w.planes) {
    p.servo.enabled = false;
    p.speed = 0.0;
  }
  w.settings.local_damping = 0.0;
  // The release runs at half the usual step (safety 0.4): the drift is the leapfrog's error at
  // contact onsets and depends on the packing, which the compaction's history sets (how
  // often the lists are rebuilt moves the step's re-estimates, and the run is chaotic).
  // Measured over packing seeds 1-8 and 21, each compacted with the walls' frame on and
  // off (18 packings): 0.006-0.24 % at safety 0.4, against 0.04-3.2 % at 0.8.
  w.settings.dt_safety = 0.4;
  w.invalidate();
  std::mt19937_64 rng(2);
  std::normal_distribution<double> v(0.0, 0.1);
  for (Vec3& x : w.bodies.vel) x = {v(rng), v(rng), v(rng)};
  w.step(1);
  const Energies e0 = w.energies();
  const double total0 = e0.kinetic + e0.strain;
  double worst = 0.0, kinetic_max = 0.0;
  for (int k = 0; k < 100; ++k) {
    w.step(1000);
    const Energies e = w.energies();
    worst = std::max(worst, std::abs(e.kinetic + e.strain - total0) / total0);
    kinetic_max = std::max(kinetic_max, e.kinetic);
  }
  // The assembly really moves: the injected kinetic energy is a few percent of the total
  // (measured 5.0 %: 0.0090 J against 0.170 J of strain, stored by the 20 kPa compaction), and
  // it keeps being exchanged with the springs rather than dying out (largest kinetic energy
  // over the run, not the last: the trajectory is chaotic; measured 0.0118 J).
  EXPECT_GT(e0.kinetic, 0.02 * total0);
  EXPECT_GT(kinetic_max, 0.5 * e0.kinetic);
  // At safety 0.8 this bound held for this packing (seed 21: 0.19 % release, 0.08 % sanitizer
  // build) but not for every one: over packing seeds 1-8 (release) the worst drift was
  // 0.03-2.9 %, a rounding-level change of the springs (kn * (1/L) for kn / L) moved the
  // sanitizer build's run here to 5.6 %, and session 10's walls' frame (another compaction
  // history) 1.6 %; hence the half step above. Diagnosed (session 7, probe stepping one step
  // at a time, frozen step):
  // it is the leapfrog's truncation error at contact onsets, not lost contacts. Packing seed 2
  // drifts 0.98 % over the same simulated time at this step, 0.044 % at half of it and 0.020 %
  // at a quarter; a brute-force check of every touching pair before each of its 1e5 steps
  // found none missing from the contact list. The large drifts come with 2-5x more rebuilds
  // because both follow the fastest balls (rebuild steps carried 0.61 % of seed 2's 0.98 %).
  EXPECT_LT(worst, 5e-3);
}

TEST(Assembly, ServoWallReachesAndHoldsTargetStress) {
  World w;
  w.settings.local_damping = 0.7;
  w.ball_law.effective_modulus = 1e8;
  w.ball_law.friction = 0.3;
  LinearLaw wall = w.ball_law;
  wall.friction = 0.0;
  testing::add_box(w, 0.1, wall);
  testing::random_packing(w, 300, 0.004, 0.008, 0.1, 4);
  PlaneWall& top = w.planes[5];
  top.servo.enabled = true;
  top.servo.target_stress = 1e5;
  top.servo.max_speed = 0.5;
  // The packing collapses under the servo and then settles; when depends on its history
  // (chaotic): with the plain rebuild test the top wall had stopped by 35,000 steps, with the
  // walls' frame a late collapse moved it at 40,000-45,000 and it was still by 50,000 (with a
  // fixed step both runs give the same bits: NeighborSearch.WallFrame*).
  w.step(60000);
  double worst = 0.0;
  for (int k = 0; k < 20; ++k) {
    w.step(200);
    worst = std::max(worst, std::abs(w.planes[5].stress / 1e5 - 1.0));
  }
  EXPECT_LT(worst, 5e-3);
}

// The scene of the thread-count test below, run for `steps` steps.
World bonded_box(int threads, long steps) {
  World w;
  w.settings.threads = threads;
  w.ball_law.effective_modulus = 1e8;
  w.ball_law.friction = 0.5;
  testing::add_box(w, 0.1, w.ball_law);
  testing::random_packing(w, 1200, 0.002, 0.006, 0.1, 9);
  w.planes[5].speed = 0.05;
  w.step(steps);
  return w;
}

// Worlds stepped inside a parallel loop (as `triaxial` runs its pressures, one per thread)
// with threads = 2 each: their own regions are nested and get fewer threads than asked, and
// the result must still be the one-thread result, bit for bit.
TEST(Assembly, NestedInAParallelLoopGivesTheOneThreadResult) {
  const World ref = bonded_box(1, 1500);
  std::vector<World> worlds(2);
#pragma omp parallel for num_threads(2)
  for (int k = 0; k < 2; ++k) worlds[static_cast<std::size_t>(k)] = bonded_box(2, 1500);
  for (const World& w : worlds) {
    ASSERT_EQ(w.bodies.size(), ref.bodies.size());
    EXPECT_EQ(0, std::memcmp(w.bodies.pos.data(), ref.bodies.pos.data(),
                             sizeof(Vec3) * ref.bodies.size()));
  }
}

// Reference: the one-thread run. Several threads split the bodies (and with them the slots)
// by measured time (every 64 steps); shuffle != 0 draws those splits at random instead (empty
// ranges included), so the bits are shown not to depend on the split. The walls' forces are
// compared after every step of the last 5,000 (a step's wall sums are formed apart from the
// bodies' motion, around the split points).
TEST(Assembly, BitwiseIdenticalAtOneAndTwoThreads) {
  struct Run {
    World w;
    std::vector<double> walls;  // every plane's normal force after each step
  };
  auto run = [](int threads, unsigned shuffle = 0, int threads_between = 0, int team_cap = 0) {
    Run r;
    World& w = r.w;
    w.settings.threads = threads;  // explicit: small scenes would run serial by default
    w.settings.partition_shuffle_seed = shuffle;
    w.settings.team_cap = team_cap;
    w.ball_law.effective_modulus = 1e8;
    w.ball_law.friction = 0.5;
    ParallelBondLaw b;
    b.effective_modulus = 1e6;
    b.tensile_strength = 1e4;
    b.cohesion = 1e4;
    w.bond_law = b;
    testing::add_box(w, 0.1, w.ball_law);
    testing::random_packing(w, 1200, 0.002, 0.006, 0.1, 9);
    w.planes[5].speed = 0.05;
    w.step(3000);
    w.install_bonds(5e-4);
    w.step(2000);
    // Bodies changed between two step() calls: the owned step's copies of the records it
    // reads across the ranges must be taken afresh.
    for (Vec3& v : w.bodies.vel) v = v * 0.5;
    if (threads_between > 0) {
      w.settings.threads = threads_between;
      const long rebuilds = w.rebuilds();
      w.step(50);
      // A rebuild would take the copies afresh by itself and hide a missed invalidation.
      EXPECT_EQ(w.rebuilds(), rebuilds);
      w.settings.threads = threads;
      w.step(4950);
    } else {
      for (int k = 0; k < 5000; ++k) {
        w.step(1);
        for (const PlaneWall& p : w.planes) r.walls.push_back(p.normal_force);
      }
    }
    return r;
  };
  const Run a = run(1);
  const std::size_t n = a.w.bodies.size();
  struct Case {
    int threads;
    unsigned shuffle;
    int team_cap;
  };
  // 3: uneven body ranges and two range boundaries. A team of 2 or 1 for 3 ranges: a thread
  // takes ranges t, t + team, ... in turn, and a split block's parts must still go in range
  // order (a part waits for the one before it, which another thread may hold).
  const std::vector<Case> cases{{2, 0u, 0}, {3, 0u, 0}, {3, 11u, 0}, {3, 11u, 2}, {3, 5u, 1}};
  for (const Case& k : cases) {
    const int threads = k.threads;
    SCOPED_TRACE(::testing::Message()
                 << "shuffle seed " << k.shuffle << ", team cap " << k.team_cap);
    const Run b = run(threads, k.shuffle, 0, k.team_cap);
    ASSERT_EQ(n, b.w.bodies.size());
    EXPECT_EQ(std::memcmp(a.w.bodies.pos.data(), b.w.bodies.pos.data(), sizeof(Vec3) * n), 0)
        << threads << " threads";
    EXPECT_EQ(std::memcmp(a.w.bodies.vel.data(), b.w.bodies.vel.data(), sizeof(Vec3) * n), 0)
        << threads << " threads";
    EXPECT_TRUE(a.walls == b.walls) << threads << " threads";
    EXPECT_EQ(a.w.bonds_broken(), b.w.bonds_broken()) << threads << " threads";
  }
  EXPECT_GT(a.w.bonds_broken() + a.w.bonds_intact(), 0);
  // The thread count changed between steps (2, then 1 for 50 steps, then 2 again): the
  // owned step keeps copies of the crossing slots' state, which the one-thread steps in
  // between do not step; they must be taken afresh, or the last part runs from stale copies.
  const Run c = run(2, 0, 1);
  EXPECT_EQ(std::memcmp(a.w.bodies.pos.data(), c.w.bodies.pos.data(), sizeof(Vec3) * n), 0)
      << "2, 1, then 2 threads";
  EXPECT_EQ(a.w.bonds_broken(), c.w.bonds_broken()) << "2, 1, then 2 threads";
}


// energies() sums its strain terms in fixed blocks over the threads: the same bits at any
// thread count (the energy guard's decisions must not depend on it). Reference: the
// one-thread sum of the same world; a bonded box with wall contacts, over several blocks of
// slots and of bodies.
TEST(Assembly, EnergiesAreTheSameAtAnyThreadCount) {
  World w;
  w.settings.threads = 1;
  w.ball_law.effective_modulus = 1e8;
  w.ball_law.friction = 0.5;
  testing::add_box(w, 0.1, w.ball_law);
  testing::random_packing(w, 4000, 0.002, 0.004, 0.1, 9);
  w.planes[5].speed = 0.05;
  w.step(300);
  ParallelBondLaw b;
  b.effective_modulus = 1e6;
  b.tensile_strength = 1e4;
  b.cohesion = 1e4;
  w.bond_law = b;
  w.install_bonds(5e-4);
  w.step(200);
  ASSERT_GT(w.contacts().size(), 2u * 1024u);
  const Energies one = w.energies();
  EXPECT_GT(one.strain, 0.0);
  for (int threads : {2, 3}) {
    w.settings.threads = threads;
    const Energies e = w.energies();
    EXPECT_EQ(e.strain, one.strain) << threads << " threads";
    EXPECT_EQ(e.kinetic, one.kinetic) << threads << " threads";
  }
}

// Without the walls' frame (affine_rebuild off) the wall lists are refreshed between
// rebuilds, when a wall has drifted far enough. Reference: the one-thread run, one step()
// call of 6,000 steps with the top wall driven fast: the lists fall due 25 times before it
// reaches the balls (about step 4,500). On 2 threads (and 3 ranges on a team of 2) the same
// bits. (Session 25 tried refreshing them inside a many-step parallel region; with that
// refresh left out, this test failed: the 2-thread runs missed the wall's first contacts.)
TEST(Assembly, BitwiseIdenticalWithoutTheWallsFrame) {
  auto run = [](int threads, int team_cap) {
    World w;
    w.settings.threads = threads;
    w.settings.team_cap = team_cap;
    w.settings.affine_rebuild = false;
    w.ball_law.effective_modulus = 1e8;
    w.ball_law.friction = 0.5;
    testing::add_box(w, 0.1, w.ball_law);
    testing::random_packing(w, 1200, 0.002, 0.006, 0.1, 9);
    // The top wall starts 2 cm clear of the balls and closes on them at 1 m/s: while the
    // balls are still, its drift alone brings the wall lists due, many times.
    w.planes[5].point.z += 0.02;
    w.planes[5].speed = 1.0;
    w.step(6000);
    return w;
  };
  const World a = run(1, 0);
  const std::size_t n = a.bodies.size();
  for (const auto& [threads, cap] : std::vector<std::pair<int, int>>{{2, 0}, {3, 2}}) {
    SCOPED_TRACE(::testing::Message() << threads << " threads, team cap " << cap);
    const World b = run(threads, cap);
    ASSERT_EQ(n, b.bodies.size());
    EXPECT_EQ(std::memcmp(a.bodies.pos.data(), b.bodies.pos.data(), sizeof(Vec3) * n), 0);
    EXPECT_EQ(std::memcmp(a.bodies.vel.data(), b.bodies.vel.data(), sizeof(Vec3) * n), 0);
    EXPECT_EQ(a.rebuilds(), b.rebuilds());
    for (std::size_t k = 0; k < a.planes.size(); ++k)
      EXPECT_EQ(a.planes[k].normal_force, b.planes[k].normal_force) << "plane " << k;
  }
}

// The contact pass is a vectorised kernel; WorldSettings::reference_kernel runs the scalar
// per-slot slot_force instead, which the contact-law and parallel-bond tests check against
// their analytic answers. Both evaluate the same formulas in the same order, so the runs must
// agree bit for bit (reference: the scalar kernel). Bond-free compaction first (dashpots,
// the deformability stiffness rule, sliding, rebuilds, contacts opening and closing), then
// bonds installed and loaded until some break; 1 and 2 threads.
TEST(Assembly, VectorisedKernelMatchesTheScalarKernelBitwise) {
  auto run = [](bool reference, int threads) {
    World w;
    w.settings.reference_kernel = reference;
    w.settings.threads = threads;
    w.settings.gravity = {0, 0, -9.81};
    w.ball_law.effective_modulus = 1e8;
    w.ball_law.kappa = 1.5;
    w.ball_law.friction = 0.3;
    w.ball_law.beta_n = 0.2;
    w.ball_law.beta_s = 0.1;
    ParallelBondLaw b;
    b.effective_modulus = 2e7;
    b.kappa = 2.0;
    b.tensile_strength = 2e4;
    b.cohesion = 3e4;
    b.friction_angle = 0.4;
    b.radius_multiplier = 0.8;
    b.moment_factor = 0.5;
    w.bond_law = b;
    testing::add_box(w, 0.1, w.ball_law);
    testing::random_packing(w, 1000, 0.002, 0.006, 0.1, 4);
    w.planes[5].speed = 0.8;  // compacts the loose packing to about a third of its height
    w.step(9000);
    const World bond_free = w;
    w.install_bonds(3e-4);
    w.planes[5].speed = 0.3;
    w.step(3000);
    return std::pair{bond_free, w};
  };
  const auto [ref_free, ref] = run(true, 1);
  EXPECT_GT(ref_free.rebuilds(), 1);
  EXPECT_GT(ref_free.coordination_number(), 0.5);  // measured 0.79: ~400 pairs touch
  EXPECT_GT(ref.bonds_broken(), 0);
  EXPECT_GT(ref.bonds_intact(), 0);
  auto same = [](const World& a, const World& b, const char* what, int threads) {
    const std::size_t n = a.bodies.size();
    ASSERT_EQ(b.bodies.size(), n);
    EXPECT_EQ(std::memcmp(a.bodies.pos.data(), b.bodies.pos.data(), sizeof(Vec3) * n), 0)
        << what << ", " << threads << " threads";
    EXPECT_EQ(std::memcmp(a.bodies.vel.data(), b.bodies.vel.data(), sizeof(Vec3) * n), 0)
        << what << ", " << threads << " threads";
    EXPECT_EQ(std::memcmp(a.bodies.omega.data(), b.bodies.omega.data(), sizeof(Vec3) * n), 0)
        << what << ", " << threads << " threads";
    EXPECT_EQ(a.planes[5].normal_force, b.planes[5].normal_force) << what;
    EXPECT_EQ(a.bonds_broken(), b.bonds_broken()) << what;
    // The slots' state and outputs too (history, forces, bonds).
    const BallContacts &ca = a.contacts(), &cb = b.contacts();
    ASSERT_EQ(ca.size(), cb.size()) << what;
    const std::size_t m = ca.size();
    EXPECT_EQ(std::memcmp(ca.shear.data(), cb.shear.data(), sizeof(Vec3) * m), 0) << what;
    EXPECT_EQ(std::memcmp(ca.force.data(), cb.force.data(), sizeof(Vec3) * m), 0) << what;
    EXPECT_EQ(std::memcmp(ca.fn.data(), cb.fn.data(), sizeof(double) * m), 0) << what;
    ASSERT_EQ(ca.has_bonds(), cb.has_bonds()) << what;
    if (ca.has_bonds()) {
      EXPECT_EQ(ca.bonded, cb.bonded) << what;
      EXPECT_EQ(std::memcmp(ca.bond_fn.data(), cb.bond_fn.data(), sizeof(double) * m), 0);
      EXPECT_EQ(std::memcmp(ca.bond_fs.data(), cb.bond_fs.data(), sizeof(Vec3) * m), 0);
      EXPECT_EQ(std::memcmp(ca.bond_mt.data(), cb.bond_mt.data(), sizeof(double) * m), 0);
      EXPECT_EQ(std::memcmp(ca.bond_mb.data(), cb.bond_mb.data(), sizeof(Vec3) * m), 0);
    }
  };
  for (int threads : {1, 2}) {
    const auto [free, bonded] = run(false, threads);
    same(ref_free, free, "bond-free", threads);
    same(ref, bonded, "bonded", threads);
  }
}

}  // namespace
}  // namespace demcal::dem
