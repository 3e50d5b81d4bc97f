// Candidate pairs for ball-ball contacts: cell lists per size class, so the search stays O(N)
// at large radius ratios (the paper's 11:1). A body of class a meets the bodies of classes
// b <= a by scanning the cells of class b's grid (sized for b) that its reach touches: the
// few large balls scan many small cells, instead of every small ball scanning 27 large ones.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "demcal/dem/vec3.hpp"

namespace demcal::dem {

class NeighborSearch {
 public:
  // All pairs (i < j) with |x_i - x_j| - r_i - r_j < skin, as keys (i << 32 | j), sorted.
  // The result does not depend on the number of threads.
  // threads: OpenMP threads to use (0: all available).
  void find_pairs(const std::vector<Vec3>& pos, const std::vector<double>& radius, double skin,
                  std::vector<std::uint64_t>& pairs, int threads = 0);

  int size_classes() const { return static_cast<int>(grids_.size()); }

 private:
  struct Grid {
    double cell = 0.0;
    Vec3 origin;
    int nx = 0, ny = 0, nz = 0;
    double r_max = 0.0;
    std::vector<std::uint32_t> start;   // CSR offsets, size cells + 1
    std::vector<std::uint32_t> bodies;  // body indices, cell by cell, increasing within a cell
    std::vector<double> xyzr;           // x, y, z, r of bodies[s] at 4 s (a contiguous scan)
  };
  std::vector<Grid> grids_;
  std::vector<int> body_class_;
  std::vector<std::uint32_t> cell_of_;  // each body's cell in its class's grid
  std::vector<std::uint32_t> at_of_;    // and its place in that grid's bodies
  // The counting sort of the pairs: each thread's pairs and its count (then write position)
  // per first body, each thread's range of first bodies, and where each first body's go.
  // A thread's pairs: a buffer the scan writes every candidate's key into and advances past
  // the ones within reach (no branch on the test), so it keeps room for a row's candidates
  // ahead; not zero-filled when it grows (a vector's resize would be, at every rebuild).
  struct alignas(64) PairBuffer {  // a line each: the threads' counts are not shared
    std::unique_ptr<std::uint64_t[]> data;
    std::size_t capacity = 0, size = 0;
    // Scratch of one call: a copy (a World copied with its search) starts empty.
    PairBuffer() = default;
    PairBuffer(const PairBuffer&) {}
    PairBuffer& operator=(const PairBuffer&) { return *this; }
    void room_for(std::size_t extra);  // capacity >= size + extra
    const std::uint64_t* begin() const { return data.get(); }
    const std::uint64_t* end() const { return data.get() + size; }
  };
  std::vector<PairBuffer> thread_pairs_;
  std::vector<std::vector<std::uint32_t>> thread_count_;
  std::vector<std::size_t> range_start_;
  std::vector<std::uint32_t> first_start_;
};

// Reference: every pair checked, O(N^2). For tests.
std::vector<std::uint64_t> brute_force_pairs(const std::vector<Vec3>& pos,
                                             const std::vector<double>& radius, double skin);

// The permutation that orders points along a Morton (Z-order) curve over their bounding cube
// (21 bits per axis; equal keys keep the input order): order[k] is the input index of the k-th
// point. Bodies stored in this order are near their neighbours in memory, which the
// neighbour search and the contact loop of a large scene read through indices.
std::vector<std::size_t> morton_order(const std::vector<Vec3>& pos);

inline std::uint64_t pair_key(std::uint32_t i, std::uint32_t j) {
  return (static_cast<std::uint64_t>(i) << 32) | j;
}
inline std::uint32_t pair_first(std::uint64_t k) {
  return static_cast<std::uint32_t>(k >> 32);
}
inline std::uint32_t pair_second(std::uint64_t k) {
  return static_cast<std::uint32_t>(k);
}

}  // namespace demcal::dem
