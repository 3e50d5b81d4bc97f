// The benchmark scene shared with the peer engines (LAMMPS, LIGGGHTS, YADE): a packing file
// ("# box xlo xhi ylo yhi zlo zhi" + "x y z r" lines), the World built from it (linear or
// linear + parallel bond, six frictionless planes, the top one moving in) and the compaction
// that makes a packing the way the peers' pack_yade.py did. Timing and reporting live in
// dem_bench.cpp.
#pragma once

#include <array>
#include <iosfwd>
#include <string>
#include <vector>

#include "demcal/dem/world.hpp"

namespace demcal::bench {

// A packed assembly: wall inner faces and the balls (positions and radii, SI units).
struct Packing {
  std::array<double, 6> box{};  // xlo xhi ylo yhi zlo zhi
  std::vector<dem::Vec3> pos;
  std::vector<double> radius;
  std::string header;  // the "# N ... seed ..." line of the file, if any

  std::size_t size() const { return pos.size(); }
  double solid_volume() const;
  double porosity() const;  // 1 - solid volume / box volume
};

// Reads the peers' packing format. Throws std::runtime_error naming the file and line.
Packing read_packing(const std::string& path);
// Writes the same format (%.9e, as pack_yade.py), so the peers' converters can read it.
void write_packing(const std::string& path, const Packing& packing);

// Reorders the balls along a Morton (Z-order) curve of their positions. Used only by
// `dem_bench --sort morton`, to measure what body memory order is worth to the engine.
void morton_sort(Packing& packing);

// The scene of /work/shared/peers/README.md in the engine's terms.
struct SceneParams {
  double density = 2150.0;        // kg/m3
  double kn = 2.0e6;              // N/m, ball-ball and ball-wall
  double ks_over_kn = 2.0 / 7.0;  // LAMMPS kt = 2/7 kn
  double mu = 0.5;                // ball-ball; walls are frictionless
  // LAMMPS gamma_n = 1.7e4 1/s (force = gamma_n m_eff v_n), gamma_t = gamma_n / 2, written as
  // the engine's damping ratios beta = gamma sqrt(m_eff / k) / 2 for a mean pair (r = 3.75 mm,
  // m_eff = m / 2) and for a mean ball on a wall (m_eff = m).
  double beta_n = 0.0926;
  double beta_s = 0.0866;
  double beta_n_wall = 0.131;
  double dt = 1.5e-6;       // s
  double skin = 1.0e-3;     // m
  double top_speed = 0.02;  // m/s, downwards (into the specimen)
  // Parallel bond (linear_pbond runs): bond spring kn_b A equal to kn for a mean pair
  // (Eb* = 2 kn / (pi r_mean)), kappa_b = kn / ks, strengths high enough that bonds rarely break
  // in 0.5 % axial strain, so the figure is the bonded kernel's cost.
  double bond_modulus = 3.395e8;    // Pa
  double bond_kappa = 3.5;          // kn_b / ks_b
  double bond_strength = 1.0e7;     // pb_ten = pb_coh, Pa
  double bond_friction_deg = 30.0;  // pb_fa
};

enum class Model { Linear, LinearPbond };
const char* model_name(Model m);

// Builds the timed scene: balls at rest, planes 0..5 = x lo, x hi, y lo, y hi, z lo, z hi
// (inward normals), plane 5 moving in at top_speed. With LinearPbond, installs bonds on every
// touching pair (gap <= 0) and returns the count in *bonds.
dem::World make_world(const Packing& packing, Model model, const SceneParams& params,
                      long* bonds = nullptr);

// Index of the moving (top) plane in make_world's scene.
constexpr int kTopPlane = 5;

// Makes an n-ball packing as pack_yade.py did: radii uniform in [2.5, 5] mm (seeded), a loose
// jittered lattice (solid fraction about 0.2), frictionless balls and walls compacted by six
// servo walls to an isotropic 100 kPa, then mu = 0.5 and relaxation under the same servo.
// Deterministic for a seed, whatever the thread count. Logs progress to `log`.
Packing make_packing(int n, unsigned seed, const SceneParams& params, std::ostream& log);

}  // namespace demcal::bench
