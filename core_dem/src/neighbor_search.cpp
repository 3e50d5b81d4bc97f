// Size-class cell lists. Classes grow by sqrt 2 in radius from the smallest ball; each class
// has its own grid with cells of 2 r_max(class) + skin. Each ball looks for its partners in its
// own class (at most 3 cells per axis) and in the classes of smaller balls, over the cells its
// reach r + r_max(class) + skin touches there; a pair is thus found once, from its larger ball.
#include "demcal/dem/neighbor_search.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace demcal::dem {

namespace {
// Sorts the k <= W distinct keys at v (not the largest key) by rank, over W places.
template <std::size_t W>
inline void rank_sort(std::uint64_t* v, std::size_t k) {
  std::uint64_t in[W];
  for (std::size_t q = 0; q < W; ++q) in[q] = q < k ? v[q] : ~std::uint64_t{0};
  for (std::size_t p = 0; p < k; ++p) {
    std::uint32_t rank = 0;
    for (std::size_t q = 0; q < W; ++q) rank += in[q] < in[p] ? 1u : 0u;
    v[rank] = in[p];
  }
}
}  // namespace

void NeighborSearch::PairBuffer::room_for(std::size_t extra) {
  if (size + extra <= capacity) return;
  const std::size_t cap = std::max({2 * capacity, size + extra, std::size_t{4096}});
  std::unique_ptr<std::uint64_t[]> grown(new std::uint64_t[cap]);
  std::copy(data.get(), data.get() + size, grown.get());
  data = std::move(grown);
  capacity = cap;
}

void NeighborSearch::find_pairs(const std::vector<Vec3>& pos, const std::vector<double>& radius,
                                double skin, std::vector<std::uint64_t>& pairs, int threads) {
  pairs.clear();
  const std::size_t n = pos.size();
  if (n < 2) return;
  double r_min = radius[0], r_max = radius[0];
  Vec3 lo = pos[0], hi = pos[0];
  for (std::size_t i = 0; i < n; ++i) {
    r_min = std::min(r_min, radius[i]);
    r_max = std::max(r_max, radius[i]);
    lo = {std::min(lo.x, pos[i].x), std::min(lo.y, pos[i].y), std::min(lo.z, pos[i].z)};
    hi = {std::max(hi.x, pos[i].x), std::max(hi.y, pos[i].y), std::max(hi.z, pos[i].z)};
  }
  // Classes of half an octave in radius (a ratio of sqrt 2): the cells of a class are sized
  // for its largest ball, so a narrow class keeps them near its balls' own size. (Measured on
  // the high level's 67,736 balls, radius ratio 7.3, one thread: a search took 76 ms with
  // octave classes, 53 ms with half-octave ones, the same pairs.)
  constexpr double inv_log = 2.0;  // 1 / log2(sqrt 2)
  const int n_classes =
      std::max(1, static_cast<int>(std::floor(std::log2(r_max / r_min) * inv_log + 1e-12)) + 1);
  // The grids keep their arrays' memory from search to search (a rebuild refills them).
  grids_.resize(n_classes);
  for (Grid& g : grids_) {
    g.r_max = 0.0;
    g.start.clear();
    g.bodies.clear();
  }
  // A body's class is the number of class bounds r_min 2^(k/2) (k >= 1) at or below its
  // radius, less 1e-12 in the exponent as the count of classes has it. Compared, not taken
  // from a log2 per body (1.3 ms of a 33 ms search at the full level's 197k balls): the
  // bounds decide only which grid a body is filed in, never which pairs are found (each
  // grid's cells are sized for the largest radius filed in it).
  std::vector<double> bound(n_classes, 0.0);
  for (int c = 1; c < n_classes; ++c) bound[c] = r_min * std::exp2((c - 1e-12) / inv_log);
  body_class_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    int c = 0;
    while (c + 1 < n_classes && radius[i] >= bound[c + 1]) ++c;
    body_class_[i] = c;
    grids_[c].r_max = std::max(grids_[c].r_max, radius[i]);
  }
  const Vec3 ext = hi - lo;
  cell_of_.resize(n);
  at_of_.resize(n);
  for (int c = 0; c < n_classes; ++c) {
    Grid& g = grids_[c];
    if (g.r_max == 0.0) continue;
    g.cell = 2.0 * g.r_max + skin;
    // Keep the cell count bounded for sparse scenes (a few bodies far apart).
    const double max_cells = 8.0 * static_cast<double>(n) + 64.0;
    while ((ext.x / g.cell + 1) * (ext.y / g.cell + 1) * (ext.z / g.cell + 1) > max_cells)
      g.cell *= 1.5;
    g.origin = lo;
    g.nx = static_cast<int>(ext.x / g.cell) + 1;
    g.ny = static_cast<int>(ext.y / g.cell) + 1;
    g.nz = static_cast<int>(ext.z / g.cell) + 1;
    g.start.assign(static_cast<std::size_t>(g.nx) * g.ny * g.nz + 1, 0);
  }
  auto cell_coord = [](const Grid& g, const Vec3& x, int& ix, int& iy, int& iz) {
    ix = std::clamp(static_cast<int>((x.x - g.origin.x) / g.cell), 0, g.nx - 1);
    iy = std::clamp(static_cast<int>((x.y - g.origin.y) / g.cell), 0, g.ny - 1);
    iz = std::clamp(static_cast<int>((x.z - g.origin.z) / g.cell), 0, g.nz - 1);
  };
  const int n_threads = threads > 0 ? threads : omp_get_max_threads();
  const std::ptrdiff_t ns = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for num_threads(n_threads) schedule(static) if (n_threads > 1)
  for (std::ptrdiff_t i = 0; i < ns; ++i) {
    const Grid& g = grids_[body_class_[i]];
    int ix, iy, iz;
    cell_coord(g, pos[i], ix, iy, iz);
    cell_of_[i] = (static_cast<std::uint32_t>(iz) * g.ny + iy) * g.nx + ix;
  }
  for (std::size_t i = 0; i < n; ++i) ++grids_[body_class_[i]].start[cell_of_[i] + 1];
  for (Grid& g : grids_) {
    if (g.start.empty()) continue;
    for (std::size_t k = 1; k < g.start.size(); ++k) g.start[k] += g.start[k - 1];
    g.bodies.resize(g.start.back());
  }
  {
    std::vector<std::vector<std::uint32_t>> fill(n_classes);
    for (int c = 0; c < n_classes; ++c)
      if (!grids_[c].start.empty())
        fill[c].assign(grids_[c].start.begin(), grids_[c].start.end() - 1);
    for (Grid& g : grids_) g.xyzr.resize(4 * g.bodies.size());
    for (std::size_t i = 0; i < n; ++i) {
      const int c = body_class_[i];
      const std::uint32_t at = fill[c][cell_of_[i]]++;
      grids_[c].bodies[at] = static_cast<std::uint32_t>(i);
      at_of_[i] = at;
      double* q = &grids_[c].xyzr[4 * static_cast<std::size_t>(at)];
      q[0] = pos[i].x;
      q[1] = pos[i].y;
      q[2] = pos[i].z;
      q[3] = radius[i];
    }
  }

  thread_pairs_.resize(n_threads);
  thread_count_.resize(n_threads);
  range_start_.assign(static_cast<std::size_t>(n_threads) + 1, 0);
  first_start_.resize(n + 1);
  for (auto& v : thread_pairs_) v.size = 0;
#pragma omp parallel num_threads(n_threads)
  {
    // (A nested region may get fewer threads than asked for: the work below is split over
    // the team there is.)
    const int tid = omp_get_thread_num();
    const std::size_t team = static_cast<std::size_t>(omp_get_num_threads());
    PairBuffer& local = thread_pairs_[tid];
    std::uint64_t* out = local.data.get();  // the scan's place and count, local to the thread
    std::size_t kept = 0;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const int a = body_class_[i];
      const Vec3 xi = pos[i];
      const double ri = radius[i];
      const std::uint32_t ii = static_cast<std::uint32_t>(i);
      // Each pair is found from its larger ball's class: i scans every class of smaller
      // balls over the cells its reach can touch, and its own class over the half of them
      // that come after it in the class's cell order (the later rows, and in its own row
      // the bodies after it), so a pair in one class is found once, from the body first in
      // that order. (Both bodies' reach boxes hold the other, so either may be the first.)
      for (int b = 0; b <= a; ++b) {
        const Grid& g = grids_[b];
        if (g.start.empty()) continue;
        const double reach = ri + g.r_max + skin;
        int x0, y0, z0, x1, y1, z1;
        cell_coord(g, xi - Vec3{reach, reach, reach}, x0, y0, z0);
        cell_coord(g, xi + Vec3{reach, reach, reach}, x1, y1, z1);
        const bool own = b == a;
        const std::uint32_t own_row = own ? cell_of_[i] - cell_of_[i] % g.nx : 0;
        if (own) z0 = static_cast<int>(cell_of_[i] / g.nx / g.ny);  // (earlier layers: before)
        for (int kz = z0; kz <= z1; ++kz)
          for (int ky = y0; ky <= y1; ++ky) {
            const std::uint32_t row = (static_cast<std::uint32_t>(kz) * g.ny + ky) * g.nx;
            std::uint32_t s0 = g.start[row + x0];
            if (own) {
              if (row < own_row) continue;
              if (row == own_row) s0 = at_of_[i] + 1;
            }
            // The candidates' coordinates in cell order: one contiguous run per row.
            const std::uint32_t s1 = g.start[row + x1 + 1];
            // Every candidate's key is written, and kept if it is within reach: a branch on
            // the test (17 % of the candidates at the full level) mispredicted often.
            if (s1 <= s0) continue;
            if (kept + (s1 - s0) > local.capacity) {
              local.size = kept;
              local.room_for(s1 - s0);
              out = local.data.get();
            }
            for (std::uint32_t s = s0; s < s1; ++s) {
              const double* q = &g.xyzr[4 * static_cast<std::size_t>(s)];
              const double rr = ri + q[3] + skin;
              const bool near = norm2(Vec3{q[0], q[1], q[2]} - xi) < rr * rr;
              const std::uint32_t j = g.bodies[s];
              out[kept] = pair_key(std::min(ii, j), std::max(ii, j));
              kept += near ? 1 : 0;
            }
          }
      }
    }
    local.size = kept;
    // Sorted by key, in parallel: a counting sort on the first index (O(pairs + bodies)),
    // then each ball's few partners in order. The sorted keys do not depend on the threads.
    // 1. Each thread counts its pairs per first body.
    std::vector<std::uint32_t>& count = thread_count_[tid];
    count.assign(n, 0);
    for (const std::uint64_t key : local) ++count[pair_first(key)];
#pragma omp barrier
    // 2. Each thread's range of first bodies: its pairs in all.
    const std::size_t f0 = n * tid / team, f1 = n * (tid + 1) / team;
    std::size_t in_range = 0;
    for (std::size_t f = f0; f < f1; ++f)
      for (std::size_t t = 0; t < team; ++t) in_range += thread_count_[t][f];
    range_start_[tid + 1] = in_range;
#pragma omp barrier
#pragma omp single
    {
      for (std::size_t t = 0; t < team; ++t) range_start_[t + 1] += range_start_[t];
      pairs.resize(range_start_[team]);
      first_start_[n] = static_cast<std::uint32_t>(range_start_[team]);
    }
    // 3. Where each thread's pairs of each first body go (the counts become positions).
    std::size_t at = range_start_[tid];
    for (std::size_t f = f0; f < f1; ++f) {
      first_start_[f] = static_cast<std::uint32_t>(at);
      for (std::size_t t = 0; t < team; ++t) {
        const std::uint32_t c = thread_count_[t][f];
        thread_count_[t][f] = static_cast<std::uint32_t>(at);
        at += c;
      }
    }
#pragma omp barrier
    for (const std::uint64_t key : local) pairs[count[pair_first(key)]++] = key;
#pragma omp barrier
    // 4. Each first body's partners in order: a handful per ball, each put at its rank
    // (the number of smaller keys; the keys are distinct), counted over a fixed width of
    // 8, 16 or 32 with the spare places holding the largest key, so the count is one
    // vector compare per key and has no data-dependent branch. An insertion sort
    // mispredicted its inner loop's exit about once per key: 14 ms of a 60 ms search on the
    // full level's 197k balls (4.8 partners per ball, 1,500 with more than 24), one thread.
    // A longer run (a large ball's many small partners) by std::sort.
    for (std::size_t f = f0; f < f1; ++f) {
      std::uint64_t* lo = pairs.data() + first_start_[f];
      const std::size_t k = first_start_[f + 1] - first_start_[f];
      if (k <= 8)
        rank_sort<8>(lo, k);
      else if (k <= 16)
        rank_sort<16>(lo, k);
      else if (k <= 32)
        rank_sort<32>(lo, k);
      else
        std::sort(lo, lo + k);
    }
  }
}

namespace {
// Spreads the low 21 bits of v to every third bit.
std::uint64_t spread3(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}
}  // namespace

std::vector<std::size_t> morton_order(const std::vector<Vec3>& pos) {
  std::vector<std::size_t> order(pos.size());
  std::iota(order.begin(), order.end(), 0);
  if (pos.empty()) return order;
  Vec3 lo = pos[0], hi = pos[0];
  for (const Vec3& x : pos) {
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
  }
  const double ext = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z, 1e-300});
  std::vector<std::uint64_t> key(pos.size());
  for (std::size_t b = 0; b < pos.size(); ++b) {
    const double u[3] = {(pos[b].x - lo.x) / ext, (pos[b].y - lo.y) / ext,
                         (pos[b].z - lo.z) / ext};
    std::uint64_t code = 0;
    for (int a = 0; a < 3; ++a)
      code |= spread3(static_cast<std::uint64_t>(std::clamp(u[a], 0.0, 1.0) * 2097151.0)) << a;
    key[b] = code;
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  return order;
}

std::vector<std::uint64_t> brute_force_pairs(const std::vector<Vec3>& pos,
                                             const std::vector<double>& radius, double skin) {
  std::vector<std::uint64_t> out;
  for (std::size_t i = 0; i < pos.size(); ++i)
    for (std::size_t j = i + 1; j < pos.size(); ++j) {
      const double reach = radius[i] + radius[j] + skin;
      if (norm2(pos[j] - pos[i]) < reach * reach)
        out.push_back(pair_key(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)));
    }
  return out;
}

}  // namespace demcal::dem
