// The analytic fake model of fake_model.hpp.
#include "demcal/cal/fake_model.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <thread>
#include <stdexcept>

#include "demcal/cal/model_codec.hpp"

namespace demcal::cal {
namespace {

double get(const ModelInput& in, const char* path, double fallback) {
  const auto it = in.values.find(path);
  return it == in.values.end() ? fallback : it->second;
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  return h;
}

// A standard normal from a hash (Box-Muller on two 53-bit uniforms).
double gaussian(std::uint64_t h) {
  const std::uint64_t a = mix(h, 1), b = mix(h, 2);
  const double u1 = (double(a >> 11) + 0.5) / 9007199254740992.0;
  const double u2 = double(b >> 11) / 9007199254740992.0;
  return std::sqrt(-2 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

}  // namespace

MacroResult FakeModel::evaluate(const ModelInput& in) const {
  const double deg = 3.141592653589793 / 180;
  const double mu = get(in, "materials.ball_ball.friction", 0.5);
  const double E = get(in, "materials.ball_ball.effective_modulus", 200e6) / 1e6;
  const double Eb = get(in, "materials.ball_ball.bond.effective_modulus", 0.35e6) / 1e6;
  const double coh = get(in, "materials.ball_ball.bond.cohesion", 1e6) / 1e6;
  const double n = get(in, "specimen.porosity", 0.2);
  std::uint64_t h = mix(0, static_cast<std::uint64_t>(in.seed));
  for (const auto& [path, v] : in.values) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = mix(h, bits);
  }

  MacroResult r;
  r.dem_runs = static_cast<int>(in.tests.size());
  const std::string why = options_.failure ? options_.failure(in) : std::string();
  // The bias is added apart, so that without one phi keeps its bits (the twin experiments'
  // paths depend on them).
  const auto bias = options_.phi_bias_deg.find(in.fidelity);
  const double phi = (18 + 42 * mu / (mu + 0.5) - 40 * (n - 0.2)) * deg +
                     (bias != options_.phi_bias_deg.end() ? bias->second * deg : 0.0);
  const double c = 0.114 * std::pow(Eb / 0.35, 0.7) * std::pow(coh, 0.3);
  const double Kp = (1 + std::sin(phi)) / (1 - std::sin(phi));
  for (std::size_t j = 0; j < in.tests.size(); ++j) {
    const TestRequest& req = in.tests[j];
    TestOutcome t;
    t.sigma_3 = req.sigma_3;
    if (!why.empty()) {
      t.failure = why;
      r.tests.push_back(t);
      continue;
    }
    const double s3 = req.sigma_3 / 1e6, x = s3 / 0.8;
    const auto noisy = [&](double v, int k) {
      return v * (1 + options_.noise * gaussian(mix(mix(h, j), k)));
    };
    t.ok = true;
    t.q_f = noisy(((Kp - 1) * s3 + 2 * c * std::sqrt(Kp)) * 1e6, 1);
    t.eps_1_f = noisy(0.073 * std::sqrt(200 / E) * std::sqrt(n / 0.2) * std::pow(x, 0.3), 2);
    if (!req.stop_after_peak)
      t.eps_v_end = noisy(-0.04 * std::pow(0.2 / n, 1.5) + 0.01 * (x - 1), 3);
    if (req.cycles)
      t.G =
          noisy(180e6 * std::pow(E / 200, 0.8) * std::pow((1 - n) / 0.8, 2) * std::pow(x, 0.25), 4);
    if (req.want_series) {
      const double ev_end = -0.04 * std::pow(0.2 / n, 1.5) + 0.01 * (x - 1);
      const double k = (0.3 * 0.15 - ev_end) / (0.15 * 0.15);
      for (int i = 0; i <= 150; ++i) {
        const double e = 0.001 * i, s = e / t.eps_1_f;
        t.eps_1.push_back(e);
        t.q.push_back(t.q_f * 2 * s / (1 + s * s));
        t.eps_v.push_back(0.3 * e - k * e * e);
      }
    }
    r.tests.push_back(std::move(t));
  }
  finish_macro(r);
  return r;
}

std::vector<MacroResult> FakeModel::operator()(const std::vector<ModelInput>& inputs) {
  ++batches_;
  std::vector<MacroResult> out;
  for (const auto& in : inputs) {
    ++calls_;
    if (options_.delay_seconds > 0)
      std::this_thread::sleep_for(std::chrono::duration<double>(options_.delay_seconds));
    out.push_back(evaluate(in));
    if (in.on_done) in.on_done(out.back());
  }
  return out;
}

BatchModel as_batch_model(std::shared_ptr<FakeModel> model) {
  return [model](const std::vector<ModelInput>& inputs) { return (*model)(inputs); };
}

void add_fake_jobs(ens::Executor& executor) {
  if (executor.has_kind(kFakeJob)) return;
  executor.add_kind(kFakeJob, [](const ens::Bytes& bytes, int) {
    ens::ByteReader r(bytes);
    const double noise = r.get<double>();
    const double delay = r.get<double>();
    ModelInput in;
    get(r, in);
    if (delay > 0) std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    return encode(FakeModel(FakeModelOptions{.noise = noise, .failure = {}}).evaluate(in));
  });
}

BatchModel make_fake_model(const FakeModelOptions& options, ens::Executor& executor) {
  if (options.failure)
    throw std::invalid_argument("make_fake_model: a failure function cannot be sent to ranks");
  if (!options.phi_bias_deg.empty())
    throw std::invalid_argument("make_fake_model: a per-level bias is not sent to ranks");
  add_fake_jobs(executor);
  const double noise = options.noise, delay = options.delay_seconds;
  return [noise, delay, &executor](const std::vector<ModelInput>& inputs) {
    std::vector<ens::Bytes> jobs;
    for (const auto& in : inputs) {
      ens::ByteWriter w;
      w.put(noise);
      w.put(delay);
      put(w, in);
      jobs.push_back(w.take());
    }
    // Each point is handed on (to the log) as its job finishes, on the root.
    const auto on_done = [&inputs](std::size_t job, const ens::Bytes& bytes) {
      if (inputs[job].on_done) inputs[job].on_done(decode<MacroResult>(bytes));
    };
    std::vector<MacroResult> out;
    for (const auto& bytes : executor.run(kFakeJob, jobs, on_done))
      out.push_back(decode<MacroResult>(bytes));
    return out;
  };
}

}  // namespace demcal::cal
