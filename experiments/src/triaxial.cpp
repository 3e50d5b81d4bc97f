// The CTC protocol on the engine: equilibrate the specimen with the test's contact laws,
// install bonds, consolidate isotropically by servo, then shear at constant platen speed with
// the lateral servo holding sigma_3, with optional unload-reload loops and an early stop.
#include "demcal/exp/triaxial.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <sstream>

#include "demcal/dem/world.hpp"
#include "demcal/exp/analysis/failure_point.hpp"
#include "demcal/exp/specimen.hpp"

namespace demcal::exp {

// Walls: plane 0 bottom platen (normal +z), plane 1 top platen (normal -z), the cylinder.
dem::World build_triaxial_world(const Scene& scene, const Specimen& spec) {
  dem::World w;
  w.settings.local_damping = scene.numerics.local_damping;
  w.settings.dt_safety = scene.numerics.timestep_safety;
  w.settings.density_scaling_factor = scene.numerics.density_scaling;
  w.settings.threads = scene.numerics.threads;
  w.settings.skin_fraction = scene.numerics.skin_fraction;
  w.settings.affine_rebuild = scene.numerics.affine_rebuild;
  // Generation may leave deep overlaps where the porosity is near the level's limit; they are
  // relieved by consolidation, so the overlap guard is strict only while shearing.
  w.settings.max_overlap_fraction = 1.0;
  w.ball_law = scene.materials.ball_ball;
  add_triaxial_walls(w, spec.cylinder_radius, spec.height, installed_wall_law(scene));
  add_specimen_bodies(w, spec, scene.materials.density);
  return w;
}

namespace {

constexpr double kPi = std::numbers::pi;

double platen_gap(const dem::World& w) {
  return w.planes[1].point.z - w.planes[0].point.z;
}
double axial_stress(const dem::World& w) {
  return 0.5 * (w.planes[0].stress + w.planes[1].stress);
}

void set_servo(dem::Servo& s, bool on, double target, double gain, double vmax) {
  s.enabled = on;
  s.target_stress = target;
  s.gain_factor = gain;
  s.max_speed = vmax;
}

// Balls in the specimen's order (ids: first index of each current body; empty when the
// world was never renumbered), so that a ball keeps its place in every snapshot.
ParticleSnapshot take_snapshot(const dem::World& w, const std::vector<std::uint32_t>& ids,
                               double time, double eps_1) {
  ParticleSnapshot snap;
  snap.time = time;
  snap.eps_1 = eps_1;
  const std::size_t n = w.bodies.size();
  snap.xyz.reserve(3 * n);
  snap.radius.reserve(n);
  snap.speed.reserve(n);
  std::vector<std::size_t> body_of(ids.size());
  for (std::size_t k = 0; k < ids.size(); ++k) body_of[ids[k]] = k;
  for (std::size_t id = 0; id < n; ++id) {
    const std::size_t b = body_of.empty() ? id : body_of[id];
    const auto& x = w.bodies.pos[b];
    const auto& v = w.bodies.vel[b];
    snap.xyz.push_back(static_cast<float>(x.x));
    snap.xyz.push_back(static_cast<float>(x.y));
    snap.xyz.push_back(static_cast<float>(x.z));
    snap.radius.push_back(static_cast<float>(w.bodies.radius[b]));
    snap.speed.push_back(static_cast<float>(std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z)));
  }
  return snap;
}

}  // namespace

TriaxialResult run_triaxial(const Scene& scene, const TriaxialRequest& req,
                            std::shared_ptr<const Specimen> specimen) {
  const auto t0 = std::chrono::steady_clock::now();
  TriaxialResult res;
  res.summary.sigma_3 = req.sigma_3;
  const Protocol& pr = scene.protocol;
  try {
    if (!specimen) specimen = generate_specimen(scene);
    const Specimen& spec = *specimen;
    dem::World w = build_triaxial_world(scene, spec);
    // Large specimens are re-sorted as they deform (BodyOrder); every stage steps through
    // advance().
    BodyOrder order(w, scene.numerics.resort_every);
    auto advance = [&](long steps) {
      w.step(steps);
      order.maybe_sort(w);
    };
    auto snapshot = [&](double time, double eps_1) {
      return take_snapshot(w, order.active() ? order.ids() : std::vector<std::uint32_t>{}, time,
                           eps_1);
    };
    res.summary.balls = static_cast<long>(spec.pos.size());
    res.summary.porosity = spec.porosity;
    const double sigma_3 = req.sigma_3;
    const double rho = scene.materials.density;
    // Loading rate from the inertial number I = eps_dot d50 sqrt(rho / p) at p = sigma_3.
    const double inertial =
        pr.inertial_number > 0 ? pr.inertial_number : scene.specimen.fidelity.max_inertial_number;
    const double eps_dot = inertial * std::sqrt(sigma_3 / rho) / spec.d50;
    // Servo speed cap: fast enough to follow the specimen, small against the ball size.
    const double vmax = std::max(0.05, 20.0 * eps_dot * spec.height);

    // Time left while shearing: the shearing time so far scaled to the maximum axial strain.
    double shear_started = -1.0;
    auto progress = [&](const char* stage, double eps, double q) {
      if (!req.progress) return;
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      char left[32] = "";
      if (std::strcmp(stage, "shearing") == 0) {
        if (shear_started < 0) shear_started = el;
        if (eps > 1e-3)
          std::snprintf(left, sizeof left, "  left ~%.0f s",
                        (el - shear_started) * std::max(pr.max_axial_strain - eps, 0.0) / eps);
      }
      std::fprintf(stderr, "\r  sigma_3 %.2f MPa  %-13s eps_1 %5.2f %%  q %7.3f MPa  %6.1f s%s   ",
                   sigma_3 / 1e6, stage, 100 * eps, q / 1e6, el, left);
      std::fflush(stderr);
    };

    // Equilibrate with the test's laws (the specimen was made with the generation modulus).
    w.stage = "equilibrate";
    for (int k = 0; k < 40; ++k) {
      advance(250);
      if (w.unbalanced_force_ratio() < pr.consolidation_ufr) break;
    }
    // Bonds.
    if (scene.materials.bonded) {
      w.stage = "install bonds";
      w.bond_law = scene.materials.bond;
      res.summary.bonds_installed = w.install_bonds(installed_bond_gap(scene));
    }
    // Isotropic consolidation: all three walls under servo.
    w.stage = "consolidation";
    set_servo(w.planes[0].servo, true, sigma_3, pr.servo_gain, vmax);
    set_servo(w.planes[1].servo, true, sigma_3, pr.servo_gain, vmax);
    set_servo(w.cylinder->servo, true, sigma_3, pr.servo_gain, vmax);
    const long consolidation_start = w.step_count();
    long held = 0;
    bool converged = false;
    double worst_err = 0.0, ufr = 0.0;
    while (w.step_count() - consolidation_start < pr.consolidation_max_steps) {
      advance(pr.sample_every);
      const double e0 = std::abs(w.planes[0].stress / sigma_3 - 1);
      const double e1 = std::abs(w.planes[1].stress / sigma_3 - 1);
      const double e2 = std::abs(w.cylinder->stress / sigma_3 - 1);
      worst_err = std::max({e0, e1, e2});
      ufr = w.unbalanced_force_ratio();
      const bool ok = worst_err < pr.consolidation_tolerance && ufr < pr.consolidation_ufr;
      held = ok ? held + 1 : 0;
      progress("consolidation", 0.0, axial_stress(w) - w.cylinder->stress);
      if (held >= 3) {
        converged = true;
        break;
      }
    }
    if (!converged) {
      std::ostringstream m;
      m << "servo: consolidation to " << sigma_3 / 1e6 << " MPa did not converge in "
        << pr.consolidation_max_steps << " steps (stage consolidation, step " << w.step_count()
        << "): bottom platen " << w.planes[0].stress / 1e6 << " MPa, top platen "
        << w.planes[1].stress / 1e6 << " MPa, cylinder " << w.cylinder->stress / 1e6
        << " MPa, worst error " << 100 * worst_err << " % (tolerance "
        << 100 * pr.consolidation_tolerance << " %), unbalanced-force ratio " << ufr
        << " (tolerance " << pr.consolidation_ufr << "); raise protocol.servo_gain (now "
        << pr.servo_gain
        << ") or protocol.consolidation_max_steps, or loosen "
           "protocol.consolidation_tolerance / protocol.consolidation_ufr";
      throw dem::DemError(dem::DemError::Kind::Servo, m.str());
    }

    // Shearing: platens at constant speed, lateral servo holds sigma_3.
    // Counted as summary.steps is: from the world built for this test (its step 0).
    res.summary.steps_before_shear = w.step_count();
    w.stage = "shearing";
    w.settings.max_overlap_fraction = scene.numerics.max_overlap_fraction > 0.0
                                          ? scene.numerics.max_overlap_fraction
                                          : scene.specimen.fidelity.shear_overlap_fraction;
    const double h0 = platen_gap(w);
    const double r0 = w.cylinder->radius;
    const double v_platen = 0.5 * eps_dot * h0;
    w.planes[0].servo.enabled = w.planes[1].servo.enabled = false;
    // The lateral servo must follow the specimen: stop if it stays 10 % off its target for
    // longer than it takes to shear 1 % axial strain (the run would no longer be drained at
    // sigma_3; the 1 % goal is checked on the series).
    w.cylinder->servo.tolerance = 0.1;
    w.cylinder->servo.max_steps_off =
        std::max(20000L, static_cast<long>(0.01 / (eps_dot * w.dt())));
    // Against sigma_3 itself: the integral action below shifts the setpoint by the standing
    // error the proportional law needs (19 % at full scale and 0.2 MPa), which is no fault.
    w.cylinder->servo.guard_stress = sigma_3;
    // Speed changes at the loops: at once, or at the acceleration that takes the platens from
    // rest to the shearing speed while they would shear cycle_ramp_strain at it.
    const double ramp_accel =
        pr.cycle_ramp_strain > 0.0 ? v_platen * v_platen / (0.5 * h0 * pr.cycle_ramp_strain) : 0.0;
    auto set_platens = [&](double sign) {
      for (dem::PlaneWall* p : {&w.planes[0], &w.planes[1]}) {
        if (ramp_accel > 0.0) {
          p->target_speed = sign * v_platen;
          p->accel = ramp_accel;
        } else {
          p->speed = sign * v_platen;
        }
      }
    };
    w.planes[0].speed = w.planes[1].speed = v_platen;
    const double q_peak_est =
        req.peak_estimate > 0
            ? req.peak_estimate
            : sigma_3 * ((1 + std::sin(40 * kPi / 180)) / (1 - std::sin(40 * kPi / 180)) - 1);
    std::vector<double> cycle_q;
    if (req.cycles)
      for (double f : pr.cycle_fractions) cycle_q.push_back(f * q_peak_est);
    std::size_t next_cycle = 0;
    enum class Phase { Loading, Unloading, Reloading } phase = Phase::Loading;
    LoopIndices loop;
    double loop_top_q = 0, loop_top_eps = 0;
    TriaxialSeries& s = res.series;
    s.sigma_3_target = sigma_3;
    const double t_shear0 = w.time();
    const long shear_step0 = w.step_count();
    double max_i = 0.0, max_s3_err = 0.0;
    const long max_shear_steps = 20000000;
    // About 600 samples over the strain range (at most every protocol.sample_every steps), so
    // the unload-reload loops and the peak are resolved however fast the level shears.
    const double expected_steps = pr.max_axial_strain / (eps_dot * w.dt());
    const long every = std::clamp(static_cast<long>(expected_steps / 600.0), 1L, pr.sample_every);
    // Loops span a small strain range: sample them eight times as densely in strain.
    const long every_loop = std::max(
        1L, static_cast<long>(static_cast<double>(every) / (8.0 * pr.cycle_speed_fraction)));
    const std::size_t snapshot_every =
        req.snapshot_every > 0 ? static_cast<std::size_t>(req.snapshot_every) : 0;
    std::size_t last_snapshot = 0;  // series size at the last snapshot
    if (snapshot_every > 0) res.snapshots.push_back(snapshot(0.0, 0.0));
    while (w.step_count() - shear_step0 < max_shear_steps) {
      advance(phase == Phase::Loading ? every : every_loop);
      const double h = platen_gap(w), r = w.cylinder->radius;
      const double eps_1 = -(h - h0) / h0;
      const double eps_r = -(r - r0) / r0;
      const double s1 = axial_stress(w), s3 = w.cylinder->stress;
      const double q = s1 - s3;
      s.time.push_back(w.time() - t_shear0);
      s.eps_1.push_back(eps_1);
      s.eps_r.push_back(eps_r);
      s.eps_v.push_back(eps_1 + 2 * eps_r);
      s.sigma_1.push_back(s1);
      s.sigma_3.push_back(s3);
      ShearDiagnostics& d = res.diagnostics;
      d.coordination.push_back(w.coordination_number());
      d.bonds_intact.push_back(static_cast<double>(w.bonds_intact()));
      d.bonds_broken.push_back(static_cast<double>(w.bonds_broken()));
      d.unbalanced_force_ratio.push_back(w.unbalanced_force_ratio());
      d.kinetic_energy.push_back(w.kinetic_energy());
      const std::size_t idx = s.size() - 1;
      // Integral action on the lateral servo: the proportional law needs a standing error to
      // keep the wall moving as the specimen deforms (2-4 % at ci), so shift its target by a
      // fraction of each sample's error until the measured sigma_3 meets the real target.
      w.cylinder->servo.target_stress -= 0.5 * (s3 - sigma_3);
      const double p = (s1 + 2 * s3) / 3;
      if (p > 0) max_i = std::max(max_i, eps_dot * spec.d50 * std::sqrt(rho / p));
      // The lateral servo needs a few samples to catch the start of shearing.
      if (eps_1 > 0.002) max_s3_err = std::max(max_s3_err, std::abs(s3 / sigma_3 - 1));
      progress("shearing", eps_1, q);
      if (snapshot_every > 0 && s.size() % snapshot_every == 0) {
        res.snapshots.push_back(snapshot(s.time.back(), eps_1));
        last_snapshot = s.size();
      }
      switch (phase) {
        case Phase::Loading:
          if (next_cycle < cycle_q.size() && q >= cycle_q[next_cycle]) {
            phase = Phase::Unloading;
            loop.unload_begin = idx;
            loop_top_q = q;
            loop_top_eps = eps_1;
            set_platens(-pr.cycle_speed_fraction);
            w.cylinder->servo.target_stress = sigma_3;
          }
          break;
        case Phase::Unloading:
          // While the platens slow down they still compress: the reload ends at the furthest.
          loop_top_eps = std::max(loop_top_eps, eps_1);
          if (q <= pr.cycle_unload_fraction * loop_top_q) {
            phase = Phase::Reloading;
            loop.reload_begin = idx;
            set_platens(pr.cycle_speed_fraction);
            w.cylinder->servo.target_stress = sigma_3;
          }
          break;
        case Phase::Reloading:
          if (eps_1 >= loop_top_eps) {
            loop.reload_end = idx;
            s.loops.push_back(loop);
            set_platens(1.0);
            ++next_cycle;
            phase = Phase::Loading;
          }
          break;
      }
      if (phase != Phase::Loading) continue;
      if (eps_1 >= pr.max_axial_strain) break;
      if (req.stop_after_peak && s.size() % 5 == 0 &&
          analysis::peak_passed(s, pr.stop_drop_fraction, pr.stop_margin_strain))
        break;
    }
    if (req.progress) std::fprintf(stderr, "\n");
    if (snapshot_every > 0 && s.size() > 0 && last_snapshot != s.size())
      res.snapshots.push_back(snapshot(s.time.back(), s.eps_1.back()));
    const analysis::FailurePoint f = analysis::find_failure(s);
    res.summary.q_f = f.q_f;
    res.summary.eps_1_f = f.eps_1_f;
    res.summary.peak_found = f.peak_found;
    res.summary.eps_v_end = s.eps_v.empty() ? 0.0 : s.eps_v.back();
    res.summary.sigma_3_max_error = max_s3_err;
    res.summary.max_inertial_number = max_i;
    res.summary.bonds_broken = w.bonds_broken();
    res.summary.steps = w.step_count();
    res.summary.rebuilds = w.rebuilds();
    res.summary.resorts = order.sorts();
    res.ok = true;
  } catch (const dem::DemError& e) {
    res.ok = false;
    res.failure = e.what();
    // Say how far shearing got: a long run (the full level takes over an hour) that stops at
    // 4 % strain should still tell the user its state then.
    const TriaxialSeries& s = res.series;
    if (!s.eps_1.empty()) {
      double q_max = 0.0;
      for (std::size_t k = 0; k < s.size(); ++k)
        q_max = std::max(q_max, s.sigma_1[k] - s.sigma_3[k]);
      std::ostringstream m;
      m.precision(4);
      m << " [shearing had reached eps_1 " << 100.0 * s.eps_1.back() << " %, q "
        << (s.sigma_1.back() - s.sigma_3.back()) / 1e6 << " MPa, largest q " << q_max / 1e6
        << " MPa]";
      if (e.kind() == dem::DemError::Kind::Overlap)
        m << "; if q and the energies were smooth up to here, the pair may be a small ball "
             "pressed into a large one by a sound force chain: numerics.max_overlap_fraction "
             "(0 < f <= 1; 0, the default, takes the level's "
          << scene.specimen.fidelity.shear_overlap_fraction << ") raises the guard";
      res.failure += m.str();
    }
  }
  res.summary.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

}  // namespace demcal::exp
