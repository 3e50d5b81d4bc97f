// Ball-ball contact slots as flat arrays: one slot per candidate pair from the neighbour
// search (plus every bonded pair), with the contact history (shear force, bond state) that
// must survive list rebuilds, and the per-step outputs (force, normal force, broken bonds).
#pragma once

#include <cstdint>
#include <vector>

#include "demcal/dem/vec3.hpp"

namespace demcal::dem {

struct BallContacts {
  std::vector<std::uint32_t> i, j;  // i < j; normal n points from i to j
  // History.
  std::vector<Vec3> shear;  // linear shear force on j
  // Bond state: allocated only once a scene installs bonds (empty otherwise).
  std::vector<std::uint8_t> bonded;
  std::vector<double> bond_fn;  // tension positive
  std::vector<Vec3> bond_fs;    // shear force on j
  std::vector<double> bond_mt;  // twisting moment on j about n
  std::vector<Vec3> bond_mb;    // bending moment on j
  // Outputs of the last step.
  std::vector<Vec3> force;  // total force on j (on i: minus this)
  // Dashpot coefficients per slot, 2 beta sqrt(m_eff k) (N s/m), set by World at rebuild.
  std::vector<double> damp_n, damp_s;
  // Linear normal force (0 when not touching); unlike the other outputs it is carried
  // through rebuilds, as it marks the slots that touched last step.
  std::vector<double> fn;
  std::vector<std::uint8_t> broke;  // set in the step a bond broke

 private:
  // Kept across rebuilds, so a rebuild writes into memory already mapped (a fresh array of
  // this size is mmapped and zero-faulted page by page at every rebuild): for each new slot
  // its old slot (or none), and one spare array per element type that the history arrays
  // are gathered into, one array at a time, and swapped with.
  std::vector<std::uint32_t> src_, spare_i_, spare_j_;
  std::vector<Vec3> spare_v3_;
  std::vector<double> spare_d_;
  std::vector<std::uint8_t> spare_u8_;

 public:

  bool has_bonds() const { return !bonded.empty(); }
  std::size_t size() const { return i.size(); }

  // Replaces the slots by `pairs` (sorted keys) plus every still-bonded old pair, carrying
  // history (and fn) over for pairs present before. The merge runs on `threads` OpenMP
  // threads (0: all available) by ranges of the first body; the result does not depend on
  // them. The outputs (force, damp_n, damp_s, broke) are zero after it.
  void rebuild(const std::vector<std::uint64_t>& pairs, int threads = 1);

  void enable_bonds();

  // Slot c's bond state back to "no bond": a break, or a slot about to receive a new bond
  // (bonded = 1 after this) in install_bonds.
  void clear_bond(std::size_t c) {
    bonded[c] = 0;
    bond_fn[c] = 0.0;
    bond_fs[c] = Vec3{};
    bond_mt[c] = 0.0;
    bond_mb[c] = Vec3{};
  }
};

}  // namespace demcal::dem
