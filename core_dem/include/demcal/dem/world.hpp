// The DEM world: bodies, ball-ball contacts, analytic walls and the time stepping that ties
// them together (neighbour rebuilds, contact forces summed in slot order, local damping,
// central-difference integration, servo walls, guards). It owns the simulation state; the
// protocols in experiments/ drive it stage by stage.
#pragma once

#include <atomic>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "demcal/dem/ball_contacts.hpp"
#include "demcal/dem/bodies.hpp"
#include "demcal/dem/clumps.hpp"
#include "demcal/dem/contact_law.hpp"
#include "demcal/dem/errors.hpp"
#include "demcal/dem/guards.hpp"
#include "demcal/dem/neighbor_search.hpp"
#include "demcal/dem/walls.hpp"

namespace demcal::dem {

struct WorldSettings {
  double local_damping = 0.7;  // alpha; 0.7 for quasi-static work, 0 for dynamics
  Vec3 gravity{};              // m/s^2
  bool rotation = true;        // false: no body rotates (spins never integrated)
  double fixed_dt = 0.0;       // s; 0 selects the automatic critical step
  double dt_safety = 0.8;      // global dt = safety * min_i sqrt(m_i / k_i)
  double skin = 0.0;           // m; 0 selects skin_fraction * smallest radius
  double skin_fraction = 0.4;
  // Rebuild on the bodies' displacement from the walls' homogeneous deformation since the
  // last rebuild (World::WallFrame) instead of from where they were: a specimen squeezed by
  // its platens keeps its lists far longer. Only where every wall is an axis-aligned plane
  // of an opposite pair or the cylinder; elsewhere, and when false, as before.
  bool affine_rebuild = true;
  // Ball-ball overlap guard: a pair stops the run when its overlap exceeds
  // overlap_limit(max_overlap_fraction, ri, rj) below; a ball-wall contact when it exceeds
  // this fraction of the ball radius.
  double max_overlap_fraction = 0.5;
  bool density_scaling = false;     // inertial masses scaled so each body's critical step is equal
  double density_scaling_dt = 0.0;  // s, the step density scaling aims at (required when on)
  // Quasi-static mass scaling by a factor f >= 1 (ignored while density_scaling is on or a
  // fixed_dt is set): the step is f times the least critical step of the real masses, and
  // each body lighter than that step needs is given the inertial mass it needs, counting
  // every pair within the skin (update_timestep). Not with clumps. 1: off.
  double density_scaling_factor = 1.0;
  // OpenMP threads of the step loops; 0: all available, except that scenes under
  // kSerialBelow bodies run on one (a parallel region then costs more than it saves, and
  // oversubscribed cores make it far worse). Results do not depend on this.
  int threads = 0;
  static constexpr std::size_t kSerialBelow = 2000;
  // The scalar per-slot contact kernel on one thread instead of the vectorised one: the
  // reference the vectorised kernel is tested against (bit for bit). Slower; tests only.
  bool reference_kernel = false;
  // Several threads split the bodies (and with them the slots) by measured time, which varies
  // run to run; results must not depend on the split. Non-zero: every rebalance draws the
  // cuts at random from this seed instead (empty ranges included), so a test can show that
  // any split gives the same bits. Tests only.
  unsigned partition_shuffle_seed = 0;
  // Non-zero: the multi-thread step's team has at most this many threads, fewer than its
  // ranges, so a thread takes several ranges in turn (as when OpenMP grants fewer threads
  // than asked). Tests only.
  int team_cap = 0;
  GuardSettings guards;  // escape, servo and energy guards between steps (guards.hpp)
};

// The ball-ball overlap limit: the fraction of the pair's mean radius, capped at twice the
// fraction of the smaller radius. For equal balls it is fraction * r. It follows the mean
// radius because the deformability method gives a large-small pair the soft stiffness
// kn = pi rmin^2 E* / (ri + rj): at a gravel-matrix ratio of 4 its contact strain
// overlap / (ri + rj) reaches that of an equal pair at 2.5x the overlap relative to rmin
// (the `standard` level's 8 mm / 33 mm pairs reach 0.5 rmin at 1.6 MPa in a sound run).
// The cap keeps the small ball's centre outside the large one at the default 0.5.
[[gnu::always_inline]] inline double overlap_limit(double fraction, double ri, double rj) {
  const double rmin = ri < rj ? ri : rj;
  const double mean = 0.5 * (ri + rj);
  return fraction * (mean < 2.0 * rmin ? mean : 2.0 * rmin);
}

// Deterministic wall reductions: a partial sum {fn, k, f} of a wall's ball contacts.
struct WallPartial {
  double fn = 0, k = 0;
  Vec3 f;
};
namespace detail {
struct SlotCtx;
struct BodyCtx;
// Packed body records for the contact kernel (World::kin_pos_, kin_vel_).
struct alignas(32) KinPos {
  double v[4];  // x, y, z, radius
};
struct alignas(64) KinVel {
  double v[8];  // v, 0, omega, 0
};
// A body's two records from its position, radius, velocity and spin.
inline void pack_kin(KinPos& kp, KinVel& kv, const Vec3& p, double r, const Vec3& v,
                     const Vec3& w) {
  kp = KinPos{{p.x, p.y, p.z, r}};
  kv = KinVel{{v.x, v.y, v.z, 0.0, w.x, w.y, w.z, 0.0}};
}
}  // namespace detail

// Energy bookkeeping with real masses (J).
struct Energies {
  double kinetic = 0.0;
  double strain = 0.0;  // linear springs + bonds + walls
};

class World {
 public:
  Bodies bodies;
  Clumps clumps;  // empty for sphere scenes (which then run a step without clump work)
  std::vector<PlaneWall> planes;
  std::optional<CylinderWall> cylinder;
  LinearLaw ball_law;
  std::optional<ParallelBondLaw> bond_law;  // set before install_bonds
  WorldSettings settings;

  // Advances n steps. Throws DemError (the state is then that of the failing step).
  void step(long n = 1);

  // Adds a rigid clump: the shape's spheres become bodies (flag kClumpMember) placed so the
  // union's centroid is at `centroid` and the shape frame is turned by `orientation` (shape
  // -> world). `props` must be union_properties(shape) (computed once per shape and reused).
  // Contacts between members of one clump are never formed. Returns the clump index.
  std::size_t add_clump(const ClumpShape& shape, const UnionProperties& props, double density,
                        const Vec3& centroid, const Quat& orientation, const Vec3& v = {},
                        const Vec3& w = {}, std::uint8_t flag = kFree);
  // Resizes clump k to `s` times the shape it was added with (radius expansion): member radii
  // and offsets scale by s, mass by s^3, inertia by s^5. Call invalidate() afterwards.
  void set_clump_scale(std::size_t k, double s);

  // Bonds every ball-ball pair with gap <= bond_gap, with zero initial bond force and moment.
  // Requires bond_law. Returns the number of new bonds.
  long install_bonds(double bond_gap);

  // Renumbers the bodies: body order[k] becomes body k, with all its state (and its wall
  // and contact history; contact slots follow their pairs). Not with clumps. Callers that
  // keep body indices must map them too. Results after it are not bitwise those without it
  // (per-body sums run in a new slot order), but the same at any thread count.
  void reorder_bodies(const std::vector<std::size_t>& order);
  // reorder_bodies along a Morton curve of the current positions; returns the order used.
  std::vector<std::size_t> sort_bodies_morton();

  // Marks the neighbour lists and the timestep stale (after editing bodies or radii).
  void invalidate() {
    stale_ = true;
    owned_.valid = false;
    dt_ = 0.0;
    guards_.reset_energy();
  }
  // Changes the ball-ball law between stages (e.g. generation friction -> test friction).
  void set_ball_law(const LinearLaw& law) {
    ball_law = law;
    stale_ = true;
    owned_.valid = false;
    guards_.reset_energy();
  }

  long step_count() const { return step_; }
  double time() const { return time_; }
  double dt() const { return dt_; }
  std::string stage = "run";  // named in guard messages

  const BallContacts& contacts() const { return contacts_; }
  long rebuilds() const { return rebuilds_; }
  const GuardMonitor& guards() const { return guards_; }
  // Where the multi-thread steps' time went, summed since the last reset (for benchmarks;
  // wall-clock, so not deterministic): per range, its contact pass and its body pass; the
  // parallel regions whole; and the steps counted. A one-thread step adds nothing.
  struct ThreadProfile {
    std::vector<double> contact_s, body_s;
    double region_s = 0.0;
    long steps = 0;
  };
  ThreadProfile thread_profile() const;
  void reset_thread_profile();

  // Diagnostics computed on demand (each a pass over bodies or contacts, deterministic).
  double coordination_number() const;  // mean contacts per ball (ball-ball touching or bonded)
  long bonds_intact() const;
  long bonds_broken() const { return bonds_broken_; }
  double unbalanced_force_ratio() const;  // mean |F_net| / mean |F_contact|
  Energies energies() const;
  double kinetic_energy() const;  // energies().kinetic alone (no pass over the contacts)
  double wall_stress(const PlaneWall& w) const { return w.stress; }
  double plane_area(const PlaneWall& w) const;
  double cylinder_height() const;

 private:
  template <bool Bonds, bool Rotation, bool WithClumps>
  void step_impl(long n);
  void rebuild();
  void update_timestep();
  void update_wall_lists();
  void update_slot_damping();
  template <bool Bonds>
  void ball_ball_forces();
  template <bool Rotation, bool WithClumps>
  void integrate();
  // Sums member forces and torques onto each clump (member order), integrates the clumps
  // (orientation in the principal frame) and moves their members. Returns the largest
  // squared member displacement since the last rebuild.
  double integrate_clumps(bool rotation);
  void place_members(std::size_t k);
  void drop_clump_internal_pairs();
  void clump_timestep(const std::vector<double>& kt, const std::vector<double>& kr, double& dt_min);
  void update_walls();

  BallContacts contacts_;
  NeighborSearch search_;
  GuardMonitor guards_;
  std::vector<std::uint64_t> pairs_;
  std::vector<Vec3> pos_at_rebuild_;
  // Contact force and moment sums per body, added in slot order by the contact loop and
  // consumed (and zeroed) by the body pass. The owned step keeps a few spare entries past
  // the bodies (Owned::sink): where a range's kernel puts the halves that are not its own.
  std::vector<Vec3> acc_force_, acc_torque_;
  // The slots of the step the kernel computes (per owned range, from the range's first
  // slot) and a byte per slot: computed this step.
  std::vector<std::uint32_t> slot_active_;
  std::vector<std::uint8_t> slot_listed_;
  // update_timestep's per-slot stiffness terms: translational, rotational on i and on j, and
  // whether the pair touches (or is bonded) rather than only being within the skin.
  struct SlotStiffness {
    double t, r_i, r_j;
    bool touching;
  };
  std::vector<SlotStiffness> slot_stiff_;
  double skin_ = 0.0;
  double dt_ = 0.0;
  double time_ = 0.0;
  long step_ = 0;
  long rebuilds_ = 0;
  long bonds_broken_ = 0;
  bool stale_ = true;
  double max_disp_ = 0.0;  // largest |x - frame(x at rebuild)| of the last body pass
  // The walls' frame (world.cpp): per axis, the pair of opposite planes (normals +e, -e) or
  // the cylinder (x and y) that deform it, and their positions at the last rebuild. A body
  // pass measures each body's displacement from a*x0 + off, the point its position at the
  // rebuild x0 would have reached if the walls' homogeneous deformation (per-axis stretch
  // a) had carried it. Two bodies d0 apart at the rebuild are then at least
  // a_min d0 - 2 max_disp apart, so a pair left off the lists (d0 >= r_i + r_j + skin)
  // cannot touch while 2 max_disp <= a_min skin - (1 - a_min) 2 r_max (list_margin_), and a
  // body left off a framed wall's list cannot reach it while max_disp <= a_min skin -
  // (1 - a_min) r_max, which that already implies. Not active: a = 1, off = 0, the
  // displacement itself, margin skin, and the wall lists refreshed on their own bound.
  struct WallFrame {
    bool active = false;
    int lo[3] = {-1, -1, -1}, hi[3] = {-1, -1, -1};  // plane indices (normal +e, -e)
    bool cyl_xy = false;                              // x and y follow the cylinder
    double lo0[3] = {0, 0, 0}, span0[3] = {0, 0, 0};
    double cx0 = 0.0, cy0 = 0.0, radius0 = 0.0;
    double r_max = 0.0;  // largest body radius at the rebuild
    std::size_t n_planes = 0;  // the walls it was made with
    bool has_cylinder = false;
  };
  WallFrame frame_;
  Vec3 frame_a_{1.0, 1.0, 1.0}, frame_off_{};  // the map of the last body pass
  bool frame_used_ = false;                     // that map came from the frame
  double list_margin_ = 0.0;                    // its bound on 2 max_disp_ (above)
  void capture_frame();
  void current_frame();  // sets frame_a_, frame_off_, frame_used_, list_margin_
  Vec3 frame_ref(const Vec3& p0) const {  // where the last pass's map takes p0
    return {frame_a_.x * p0.x + frame_off_.x, frame_a_.y * p0.y + frame_off_.y,
            frame_a_.z * p0.z + frame_off_.z};
  }
  double wall_drift_ = 0.0;      // largest wall displacement since the wall lists were made
  double wall_list_disp_ = 0.0;  // max_disp_ when the wall lists were made
  // Ball-wall history: shear force per (wall, body), wall 0..planes-1 then the cylinder,
  // stored [body * n_walls + wall].
  std::vector<Vec3> wall_shear_;
  // Per body, a bit per wall within reach (r + skin) at the last rebuild; the wall loop
  // visits only those. Without the walls' frame, refreshed when max_disp_ + wall_list_disp_ + wall_drift_ (a bound
  // on a body's displacement since the lists plus a wall's) exceeds the skin, the least gap
  // of a body left off a list. (At skin / 2, as before session 5, the bound passed it for the
  // second half of every rebuild cycle, and the lists were remade at every step there; now
  // that happens only after a refresh late in a cycle, until the next rebuild.)
  std::vector<std::uint8_t> wall_near_;
  std::vector<double> wall_at_rebuild_;  // plane offsets along their normal, then the radius
  // Fixed-block partial sums for deterministic wall reductions: [block][wall] {fn, k, f},
  // and the per-wall sums of the last step that update_walls reads.
  std::vector<WallPartial> wall_partials_;
  std::vector<WallPartial> wall_sums_;
  void sum_wall_blocks();
  // The owned multi-thread step (world.cpp, owned_step): per range a body range, its slot
  // range and the crossing slots (j owned by this range, i by an earlier one) that reach
  // its bodies, with a copy of their state that the range's own kernel pass reads; rebuilt
  // with the slots.
  struct Owned {
    static constexpr int kBalanceEvery = 64;  // steps between rebalances
    static constexpr std::size_t kSinkStride = 4;  // Vec3s between two ranges' sinks
    bool valid = false;
    int threads = 0;
    std::vector<std::size_t> body_begin, slot_begin;
    std::vector<std::vector<std::uint32_t>> incoming;  // ascending
    std::vector<BallContacts> cross;  // per range: its incoming slots' copy, in that order
    std::vector<std::vector<std::uint32_t>> cross_act;
    std::vector<std::vector<std::uint8_t>> cross_listed;
    // The halo: per range, the bodies of other ranges its kernel passes read (the far ends
    // of its crossing slots, ascending), copied into kin_pos_ / kin_vel_ past the bodies,
    // range t's from entry n + halo_begin[t]; each entry's body (halo_src), and per range
    // the entries it writes (ascending), those of its own bodies. jmap is C.j with a
    // crossing slot's j replaced by its entry, for the own passes' reads; cross[t].i point
    // to entries too.
    std::vector<std::size_t> halo_begin;
    std::vector<std::uint32_t> halo_src;
    std::vector<std::vector<std::uint32_t>> halo_out;
    std::vector<std::uint32_t> jmap;
    // What a range's passes report, a cache line per range (written by its thread only):
    // the first bad slot or body, the bonds broken, the largest squared displacement, the
    // time of each pass since the last rebalance, and the same summed for thread_profile().
    struct alignas(64) RangeState {
      long bad_slot = std::numeric_limits<long>::max(), bad_body = bad_slot, broken = 0;
      double max_d2 = 0.0, contact_s = 0.0, body_s = 0.0, total_contact_s = 0.0,
             total_body_s = 0.0;
    };
    std::vector<RangeState> range;
    // Per reduction block, how far its wall partials have been formed in this step: the
    // step's stamp (epoch << 32) | the next body to add. A range's part of a block a cut
    // splits publishes it; the next range's part waits for it.
    struct alignas(64) BlockProgress {
      std::atomic<std::uint64_t> v{0};
      BlockProgress() = default;
      BlockProgress(const BlockProgress& o) : v(o.v.load(std::memory_order_relaxed)) {}
      BlockProgress& operator=(const BlockProgress& o) {
        v.store(o.v.load(std::memory_order_relaxed), std::memory_order_relaxed);
        return *this;
      }
    };
    std::vector<BlockProgress> block_progress;
    std::uint64_t epoch = 0;  // owned steps taken (the stamps' upper half)
    void publish_block(std::size_t blk, std::uint64_t v) {
      block_progress[blk].v.store(v, std::memory_order_release);
    }
    double wait_block(std::size_t blk, std::uint64_t v) const;  // returns the time waited
    // The cuts as fractions of the bodies (kept over rebuilds).
    std::vector<double> body_frac;
    int steps_timed = 0;
    // Range t's sink in the sums, a cache line clear of the bodies and of the other sinks;
    // the sums hold sink(n, T) entries.
    std::size_t sink(std::size_t n_bodies, std::size_t t) const {
      return n_bodies + kSinkStride * (t + 1);
    }
  };
  Owned owned_;
  double region_s_ = 0.0;  // thread_profile()
  long region_steps_ = 0;
  // The contact kernel's packed copies of the bodies, read as whole records (lanes.hpp,
  // gather4): x, y, z, radius and v, 0, omega, 0 per body. Written in full at each step()
  // call (bodies may have been changed between calls) and kept by the body updates.
  using KinPos = detail::KinPos;
  using KinVel = detail::KinVel;
  std::vector<KinPos> kin_pos_;
  std::vector<KinVel> kin_vel_;
  void pack_bodies();
  void pack_body(std::size_t b) {
    detail::pack_kin(kin_pos_[b], kin_vel_[b], bodies.pos[b], bodies.radius[b], bodies.vel[b],
                     bodies.omega[b]);
  }
  void build_owned(int nt);
  void partition_owned();
  void copy_cross_state(std::size_t t);
  void refresh_halo();
  // Halo entry e (past the n bodies) from its body's records.
  void copy_halo_entry(std::size_t n, std::size_t e) {
    kin_pos_[n + e] = kin_pos_[owned_.halo_src[e]];
    kin_vel_[n + e] = kin_vel_[owned_.halo_src[e]];
  }
  void stream_halo_entry(std::size_t n, std::size_t e);
  void rebalance_owned();
  template <bool Bonds, bool Rotation, bool WithClumps>
  void owned_step();
  detail::SlotCtx slot_ctx();
  detail::BodyCtx body_ctx();
  [[noreturn]] void throw_ball_overlap(long bad);
  [[noreturn]] void throw_body_bad(long bad);
  int step_threads() const;
  int n_walls() const { return static_cast<int>(planes.size()) + (cylinder ? 1 : 0); }
};

}  // namespace demcal::dem
