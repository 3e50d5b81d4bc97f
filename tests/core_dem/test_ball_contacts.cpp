// The slot merge of BallContacts::rebuild against an oracle: a std::map from pair key to its
// history, rebuilt the obvious way (every new pair, plus every old bonded pair, history
// carried where the key was there before, a bond's state only while it is bonded). Random
// lists over many rebuilds, with and without bonds, at 1 to 4 threads: every slot's key and
// history equal to the oracle's, bit for bit, whatever the thread count.
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <random>

#include "demcal/dem/ball_contacts.hpp"
#include "demcal/dem/neighbor_search.hpp"

namespace demcal::dem {
namespace {

struct History {
  Vec3 shear;
  double fn = 0.0;
  std::uint8_t bonded = 0;
  double bond_fn = 0.0, bond_mt = 0.0;
  Vec3 bond_fs, bond_mb;
};

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof(Vec3)) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// Random sorted keys over n bodies, about `per` partners each (i < j, j within 40 of i).
std::vector<std::uint64_t> random_pairs(std::mt19937_64& rng, std::uint32_t n, int per) {
  std::vector<std::uint64_t> keys;
  std::bernoulli_distribution keep(per / 40.0);
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t d = 1; d <= 40; ++d)
      if (i + d < n && keep(rng)) keys.push_back(pair_key(i, i + d));
  return keys;
}

void check(const BallContacts& c, const std::map<std::uint64_t, History>& oracle, bool bonds,
           int threads, int round) {
  ASSERT_EQ(c.size(), oracle.size()) << "threads " << threads << " round " << round;
  std::size_t k = 0;
  for (const auto& [key, h] : oracle) {
    SCOPED_TRACE(::testing::Message() << "threads " << threads << " round " << round << " slot "
                                      << k);
    ASSERT_EQ(pair_key(c.i[k], c.j[k]), key);
    EXPECT_TRUE(same_bits(c.shear[k], h.shear));
    EXPECT_TRUE(same_bits(c.fn[k], h.fn));
    EXPECT_TRUE(same_bits(c.force[k], Vec3{}));
    EXPECT_EQ(c.damp_n[k], 0.0);
    EXPECT_EQ(c.broke[k], 0);
    if (bonds) {
      EXPECT_EQ(c.bonded[k], h.bonded);
      EXPECT_TRUE(same_bits(c.bond_fn[k], h.bond_fn));
      EXPECT_TRUE(same_bits(c.bond_fs[k], h.bond_fs));
      EXPECT_TRUE(same_bits(c.bond_mt[k], h.bond_mt));
      EXPECT_TRUE(same_bits(c.bond_mb[k], h.bond_mb));
    }
    ++k;
  }
}

void run(bool bonds, int threads) {
  std::mt19937_64 rng(12345);  // the same lists for every thread count
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::bernoulli_distribution coin(0.3);
  const std::uint32_t n = 1200;
  BallContacts c;
  std::map<std::uint64_t, History> oracle;
  for (int round = 0; round < 10; ++round) {
    // The slow size change of a rebuild in a dilating specimen, then a jump.
    const int per = round < 7 ? 6 + round / 2 : 3;
    const std::vector<std::uint64_t> pairs = random_pairs(rng, n, per);
    std::map<std::uint64_t, History> next;
    for (std::uint64_t key : pairs) {
      auto it = oracle.find(key);
      History h;
      if (it != oracle.end()) {
        h.shear = it->second.shear;
        h.fn = it->second.fn;
        if (it->second.bonded) h = it->second;
      }
      next[key] = h;
    }
    for (const auto& [key, h] : oracle)
      if (h.bonded && !next.count(key)) next[key] = h;
    c.rebuild(pairs, threads);
    if (bonds && round == 0) c.enable_bonds();  // (as install_bonds: on slots that exist)
    oracle.swap(next);
    check(c, oracle, bonds, threads, round);
    if (::testing::Test::HasFailure()) return;
    // New history in every slot (and stale bond numbers in unbonded ones, which the merge
    // must not carry), as a step would leave it.
    std::size_t k = 0;
    for (auto& [key, h] : oracle) {
      h.shear = c.shear[k] = {u(rng), u(rng), u(rng)};
      h.fn = c.fn[k] = coin(rng) ? u(rng) : 0.0;
      if (bonds) {
        const bool b = round == 0 ? coin(rng) : (c.bonded[k] && !coin(rng));
        h.bonded = c.bonded[k] = b ? 1 : 0;
        c.bond_fn[k] = u(rng);
        c.bond_fs[k] = {u(rng), u(rng), u(rng)};
        c.bond_mt[k] = u(rng);
        c.bond_mb[k] = {u(rng), u(rng), u(rng)};
        h.bond_fn = b ? c.bond_fn[k] : 0.0;
        h.bond_fs = b ? c.bond_fs[k] : Vec3{};
        h.bond_mt = b ? c.bond_mt[k] : 0.0;
        h.bond_mb = b ? c.bond_mb[k] : Vec3{};
      }
      c.force[k] = {1.0, 2.0, 3.0};
      c.damp_n[k] = 1.0;
      ++k;
    }
  }
}

TEST(BallContacts, RebuildMatchesTheMapOracleAtAnyThreadCount) {
  for (int threads = 1; threads <= 4; ++threads) {
    run(false, threads);
    run(true, threads);
  }
}

TEST(BallContacts, RebuildOfAnEmptyListKeepsOnlyBonds) {
  BallContacts c;
  c.rebuild({pair_key(0, 1), pair_key(0, 2), pair_key(3, 4)}, 2);
  c.enable_bonds();
  c.bonded[1] = 1;
  c.bond_fn[1] = 7.0;
  c.shear[1] = {1.0, 0.0, 0.0};
  c.shear[2] = {2.0, 0.0, 0.0};
  c.rebuild({}, 2);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(pair_key(c.i[0], c.j[0]), pair_key(0, 2));
  EXPECT_EQ(c.bond_fn[0], 7.0);
  EXPECT_EQ(c.shear[0].x, 1.0);
  c.bonded[0] = 0;
  c.rebuild({}, 3);
  EXPECT_EQ(c.size(), 0u);
}

}  // namespace
}  // namespace demcal::dem
