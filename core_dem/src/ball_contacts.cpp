// Rebuild of the ball-ball slot arrays: a sorted merge of the new candidate pairs with the old
// slots, so history follows its pair and the slot order is (i, j) lexicographic.
#include "demcal/dem/ball_contacts.hpp"

#include "demcal/dem/neighbor_search.hpp"

namespace demcal::dem {

namespace {
template <class T>
void resize_all(std::size_t n, std::vector<T>& v) {
  v.assign(n, T{});
}
}  // namespace

void BallContacts::enable_bonds() {
  if (has_bonds()) return;
  const std::size_t n = size();
  bonded.assign(n, 0);
  bond_fn.assign(n, 0.0);
  bond_fs.assign(n, Vec3{});
  bond_mt.assign(n, 0.0);
  bond_mb.assign(n, Vec3{});
}

void BallContacts::rebuild(const std::vector<std::uint64_t>& pairs) {
  const bool bonds = has_bonds();
  BallContacts next;
  const std::size_t old_n = size();
  const std::size_t cap = pairs.size() + (bonds ? old_n / 4 : 0);
  next.i.reserve(cap);
  next.j.reserve(cap);
  next.shear.reserve(cap);
  next.fn.reserve(cap);
  if (bonds) {
    next.bonded.reserve(cap);
    next.bond_fn.reserve(cap);
    next.bond_fs.reserve(cap);
    next.bond_mt.reserve(cap);
    next.bond_mb.reserve(cap);
  }
  std::size_t a = 0, b = 0;
  auto push = [&](std::uint64_t key, std::size_t old) {
    next.i.push_back(pair_first(key));
    next.j.push_back(pair_second(key));
    next.shear.push_back(old < old_n ? shear[old] : Vec3{});
    // fn marks a slot that touched last step: the contact kernels clear the history of a
    // slot whose pair has come apart only where it is set, so it follows its pair too
    // (zeroed here, a pair that separated in a rebuild's step kept its stale shear).
    next.fn.push_back(old < old_n ? fn[old] : 0.0);
    if (bonds) {
      const bool has = old < old_n && bonded[old];
      next.bonded.push_back(has ? 1 : 0);
      next.bond_fn.push_back(has ? bond_fn[old] : 0.0);
      next.bond_fs.push_back(has ? bond_fs[old] : Vec3{});
      next.bond_mt.push_back(has ? bond_mt[old] : 0.0);
      next.bond_mb.push_back(has ? bond_mb[old] : Vec3{});
    }
  };
  auto old_key = [&](std::size_t k) { return pair_key(i[k], j[k]); };
  while (a < pairs.size() || b < old_n) {
    if (b >= old_n || (a < pairs.size() && pairs[a] < old_key(b))) {
      push(pairs[a++], old_n);
    } else if (a >= pairs.size() || old_key(b) < pairs[a]) {
      if (bonds && bonded[b]) push(old_key(b), b);  // bonded pairs stay while separated
      ++b;
    } else {
      push(pairs[a], b);
      ++a;
      ++b;
    }
  }
  const std::size_t n = next.i.size();
  i.swap(next.i);
  j.swap(next.j);
  shear.swap(next.shear);
  fn.swap(next.fn);
  if (bonds) {
    bonded.swap(next.bonded);
    bond_fn.swap(next.bond_fn);
    bond_fs.swap(next.bond_fs);
    bond_mt.swap(next.bond_mt);
    bond_mb.swap(next.bond_mb);
  }
  resize_all(n, force);
  resize_all(n, damp_n);
  resize_all(n, damp_s);
  resize_all(n, broke);
}

}  // namespace demcal::dem
