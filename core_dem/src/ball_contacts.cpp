// Rebuild of the ball-ball slot arrays: a sorted merge of the new candidate pairs with the old
// slots, so history follows its pair and the slot order is (i, j) lexicographic.
#include "demcal/dem/ball_contacts.hpp"

#include "demcal/dem/neighbor_search.hpp"

#include <omp.h>

#include <algorithm>

namespace demcal::dem {

namespace {

constexpr std::uint32_t kNone = 0xffffffffu;

// Size n, growing with an eighth to spare, so the slowly growing slot count of a dilating
// specimen does not reallocate (and fault in) its arrays at every rebuild. The contents are
// not kept (the callers overwrite them all).
template <class T>
void fit(std::vector<T>& v, std::size_t n) {
  if (v.capacity() < n) {
    v.clear();
    v.reserve(n + n / 8);
  }
  v.resize(n);
}

// v[k] becomes old v[from[k]] (T{} where from[k] is none, or where keep is given and
// keep[k] is 0), by way of the spare array, which is left holding the old v.
template <class T>
void gather_swap(std::vector<T>& v, std::vector<T>& spare, const std::vector<std::uint32_t>& from,
                 int threads, const std::uint8_t* keep = nullptr) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(from.size());
  fit(spare, from.size());
  const T* old = v.data();
  T* out = spare.data();
  const std::uint32_t* f = from.data();
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1)
  for (std::ptrdiff_t k = 0; k < n; ++k)
    out[k] = f[k] != kNone && (!keep || keep[k]) ? old[f[k]] : T{};
  v.swap(spare);
}

template <class T>
void zero(std::vector<T>& v, std::size_t n, int threads) {
  fit(v, n);
  T* p = v.data();
  const std::ptrdiff_t m = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1)
  for (std::ptrdiff_t k = 0; k < m; ++k) p[k] = T{};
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

void BallContacts::rebuild(const std::vector<std::uint64_t>& pairs, int threads) {
  const bool bonds = has_bonds();
  const int nt = threads > 0 ? threads : omp_get_max_threads();
  const std::size_t old_n = size(), np = pairs.size();
  // Ranges of the first body, one per chunk: chunk t merges the new pairs [pa[t], pa[t+1])
  // with the old slots [ob[t], ob[t+1]), both sorted by (i, j), so chunks are independent and
  // their outputs follow each other in key order. Boundaries at an even split of the new
  // pairs, moved to the start of a first body.
  const int chunks = nt > 1 ? 4 * nt : 1;
  std::vector<std::size_t> pa(chunks + 1, np), ob(chunks + 1, old_n), out(chunks + 1, 0);
  pa[0] = 0;
  ob[0] = 0;
  for (int t = 1; t < chunks; ++t) {
    const std::size_t at = np * static_cast<std::size_t>(t) / static_cast<std::size_t>(chunks);
    const std::uint32_t first = at < np ? pair_first(pairs[at]) : kNone;
    pa[t] = static_cast<std::size_t>(
        std::lower_bound(pairs.begin(), pairs.end(), pair_key(first, 0)) - pairs.begin());
    ob[t] = static_cast<std::size_t>(std::lower_bound(i.begin(), i.end(), first) - i.begin());
  }
  // The merge of chunk t; with `write` false it only counts its slots.
  auto merge = [&](int t, bool write) {
    std::size_t a = pa[t], b = ob[t], k = out[t];
    const std::size_t a1 = pa[t + 1], b1 = ob[t + 1];
    auto emit = [&](std::uint64_t key, std::uint32_t from) {
      if (write) {
        spare_i_[k] = pair_first(key);
        spare_j_[k] = pair_second(key);
        src_[k] = from;
      }
      ++k;
    };
    while (a < a1 || b < b1) {
      const std::uint64_t ok = b < b1 ? pair_key(i[b], j[b]) : ~std::uint64_t{0};
      if (b >= b1 || (a < a1 && pairs[a] < ok)) {
        emit(pairs[a++], kNone);
      } else if (a >= a1 || ok < pairs[a]) {
        if (bonds && bonded[b]) emit(ok, static_cast<std::uint32_t>(b));  // bonded pairs stay
        ++b;                                                             // while separated
      } else {
        emit(pairs[a++], static_cast<std::uint32_t>(b++));
      }
    }
    return k - out[t];
  };
  // Without bonds every new pair is one slot and nothing else is: chunk t starts at pa[t].
  // With bonds the kept bonded pairs are counted first.
  if (bonds) {
    std::vector<std::size_t> count(chunks, 0);
#pragma omp parallel for num_threads(nt) schedule(dynamic) if (nt > 1)
    for (int t = 0; t < chunks; ++t) count[t] = merge(t, false);
    for (int t = 0; t < chunks; ++t) out[t + 1] = out[t] + count[t];
  } else {
    for (int t = 0; t <= chunks; ++t) out[t] = pa[t];
  }
  const std::size_t n = out[chunks];
  fit(spare_i_, n);
  fit(spare_j_, n);
  fit(src_, n);
#pragma omp parallel for num_threads(nt) schedule(dynamic) if (nt > 1)
  for (int t = 0; t < chunks; ++t) merge(t, true);
  i.swap(spare_i_);
  j.swap(spare_j_);
  // History follows its pair. fn marks a slot that touched last step: the contact kernels
  // clear the history of a slot whose pair has come apart only where it is set, so it
  // follows its pair too (zeroed here, a pair that separated in a rebuild's step kept its
  // stale shear). A bond's state follows it; a slot without a bond gets a cleared one.
  gather_swap(shear, spare_v3_, src_, nt);
  gather_swap(fn, spare_d_, src_, nt);
  if (bonds) {
    gather_swap(bonded, spare_u8_, src_, nt);
    const std::uint8_t* has = bonded.data();
    gather_swap(bond_fn, spare_d_, src_, nt, has);
    gather_swap(bond_fs, spare_v3_, src_, nt, has);
    gather_swap(bond_mt, spare_d_, src_, nt, has);
    gather_swap(bond_mb, spare_v3_, src_, nt, has);
  }
  zero(force, n, nt);
  zero(damp_n, n, nt);
  zero(damp_s, n, nt);
  zero(broke, n, nt);
}

}  // namespace demcal::dem
