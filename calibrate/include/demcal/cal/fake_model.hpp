// An analytic stand-in for the DEM: macro results as smooth functions of the Weng (2013)
// group-B micro-parameters, with seeded noise like the DEM's seed-to-seed scatter and an
// optional failure region. Lets the optimizers, cache, log and resume be tested in
// milliseconds, and gives twin experiments whose truth is known exactly.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <memory>

#include "demcal/cal/macro_model.hpp"
#include "demcal/ens/executor.hpp"

namespace demcal::cal {

// Parameters read by scene path (absent ones take these group-B values):
//   materials.ball_ball.friction mu = 0.5, materials.ball_ball.effective_modulus E = 200 MPa,
//   materials.ball_ball.bond.effective_modulus Eb = 0.35 MPa,
//   materials.ball_ball.bond.cohesion pb_coh = 1 MPa, specimen.porosity n = 0.2.
// The model (phi in degrees, stresses in MPa, p0 = 0.8 MPa):
//   phi = 18 + 42 mu / (mu + 0.5) - 40 (n - 0.2),   c = 0.114 (Eb / 0.35)^0.7 (pb_coh / 1)^0.3
//   q_f = (K_p - 1) s3 + 2 c sqrt(K_p),             G = 180 (E / 200)^0.8 (0.8 / (1 - n))^-2
//   eps_1_f = 0.073 (200 / E)^0.5 (n / 0.2)^0.5 (s3 / p0)^0.3            (s3 / p0)^0.25
//   eps_v_end = -0.04 (0.2 / n)^1.5 + 0.01 (s3 / p0 - 1)
// Each value is multiplied by (1 + noise * z), z ~ N(0, 1) drawn from a hash of the seed, the
// exact parameter bits and the test, so equal inputs give equal outputs.
struct FakeModelOptions {
  double noise = 0.0;  // relative standard deviation
  // Inputs for which this returns a non-empty reason fail as an unstable DEM run would.
  std::function<std::string(const ModelInput&)> failure;
  // Wall time each parameter set takes, as a DEM run would: gives the kill-and-resume test
  // moments inside the run to kill it at. The results do not depend on it.
  double delay_seconds = 0.0;
  // A systematic error per fidelity level, added to phi (deg): a stand-in for a reduced
  // level's bias, for the refine stage's twin experiment. Not carried by executor jobs.
  std::map<std::string, double> phi_bias_deg = {};
};

class FakeModel {
 public:
  explicit FakeModel(FakeModelOptions options = {}) : options_(std::move(options)) {}
  std::vector<MacroResult> operator()(const std::vector<ModelInput>& inputs);
  MacroResult evaluate(const ModelInput& input) const;
  long calls() const { return calls_; }  // parameter sets evaluated so far
  long batches() const { return batches_; }

 private:
  FakeModelOptions options_;
  std::atomic<long> calls_{0};
  std::atomic<long> batches_{0};
};

// A BatchModel that forwards to a shared FakeModel (so a test can read its counters).
BatchModel as_batch_model(std::shared_ptr<FakeModel> model);

// The fake model as executor jobs, one per parameter set ("fake.evaluate"), as the DEM model
// runs its tests (dem_model.hpp): `calibrate --model fake` under mpirun checks the MPI path
// in milliseconds. Only the noise travels with a job: `options.failure` must be empty
// (std::invalid_argument otherwise). Every MPI process calls add_fake_jobs before serving.
void add_fake_jobs(ens::Executor& executor);
inline constexpr const char* kFakeJob = "fake.evaluate";
BatchModel make_fake_model(const FakeModelOptions& options, ens::Executor& executor);

}  // namespace demcal::cal
