// Size-class cell lists. Classes double in radius from the smallest ball; each class has its
// own grid with cells of 2 r_max(class) + skin, so a 3x3x3 look-up in a class of larger or equal
// balls finds every partner within the skin.
#include "demcal/dem/neighbor_search.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace demcal::dem {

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
  const int n_classes =
      std::max(1, static_cast<int>(std::floor(std::log2(r_max / r_min) + 1e-12)) + 1);
  grids_.assign(n_classes, Grid{});
  body_class_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    int c = static_cast<int>(std::floor(std::log2(radius[i] / r_min) + 1e-12));
    c = std::clamp(c, 0, n_classes - 1);
    body_class_[i] = c;
    grids_[c].r_max = std::max(grids_[c].r_max, radius[i]);
  }
  const Vec3 ext = hi - lo;
  cell_of_.resize(n);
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
  for (std::size_t i = 0; i < n; ++i) {
    Grid& g = grids_[body_class_[i]];
    int ix, iy, iz;
    cell_coord(g, pos[i], ix, iy, iz);
    const std::uint32_t cell = (static_cast<std::uint32_t>(iz) * g.ny + iy) * g.nx + ix;
    cell_of_[i] = cell;
    ++g.start[cell + 1];
  }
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
    for (std::size_t i = 0; i < n; ++i) {
      const int c = body_class_[i];
      grids_[c].bodies[fill[c][cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    }
  }

  const int n_threads = threads > 0 ? threads : omp_get_max_threads();
  thread_pairs_.resize(n_threads);
  for (auto& v : thread_pairs_) v.clear();
#pragma omp parallel num_threads(n_threads)
  {
    std::vector<std::uint64_t>& local = thread_pairs_[omp_get_thread_num()];
    local.clear();
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const int a = body_class_[i];
      const Vec3 xi = pos[i];
      const double ri = radius[i];
      for (int b = a; b < n_classes; ++b) {
        const Grid& g = grids_[b];
        if (g.start.empty()) continue;
        int ix, iy, iz;
        cell_coord(g, xi, ix, iy, iz);
        for (int kz = std::max(iz - 1, 0); kz <= std::min(iz + 1, g.nz - 1); ++kz)
          for (int ky = std::max(iy - 1, 0); ky <= std::min(iy + 1, g.ny - 1); ++ky)
            for (int kx = std::max(ix - 1, 0); kx <= std::min(ix + 1, g.nx - 1); ++kx) {
              const std::uint32_t cell = (static_cast<std::uint32_t>(kz) * g.ny + ky) * g.nx + kx;
              for (std::uint32_t s = g.start[cell]; s < g.start[cell + 1]; ++s) {
                const std::uint32_t j = g.bodies[s];
                if (b == a && j <= i) continue;
                const double reach = ri + radius[j] + skin;
                if (norm2(pos[j] - xi) < reach * reach) {
                  const std::uint32_t ii = static_cast<std::uint32_t>(i);
                  local.push_back(ii < j ? pair_key(ii, j) : pair_key(j, ii));
                }
              }
            }
      }
    }
  }
  std::size_t total = 0;
  for (const auto& v : thread_pairs_) total += v.size();
  pairs.reserve(total);
  for (const auto& v : thread_pairs_) pairs.insert(pairs.end(), v.begin(), v.end());
  std::sort(pairs.begin(), pairs.end());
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
