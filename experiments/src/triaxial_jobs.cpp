// Triaxial tests through the executor (triaxial_jobs.hpp): the byte encoding of a job and of
// its result, and the per-process specimen cache.
#include "demcal/exp/triaxial_jobs.hpp"

#include <future>
#include <mutex>
#include <stdexcept>

#include "demcal/ens/bytes.hpp"
#include "demcal/exp/scene.hpp"

namespace demcal::exp {
namespace {

void put(ens::ByteWriter& w, const TriaxialJob& j) {
  const TriaxialRequest& r = j.request;
  w.put(j.scene_file)
      .put(j.overrides)
      .put(j.fidelity)
      .put(j.seed.has_value())
      .put(j.seed.value_or(0));
  w.put(r.sigma_3).put(r.cycles).put(r.peak_estimate).put(r.stop_after_peak).put(r.progress);
}

TriaxialJob get_job(const ens::Bytes& bytes) {
  ens::ByteReader in(bytes);
  TriaxialJob j;
  TriaxialRequest& r = j.request;
  in.get(j.scene_file);
  in.get(j.overrides);
  in.get(j.fidelity);
  if (in.get<bool>()) {
    j.seed = in.get<long>();
  } else {
    in.get<long>();
  }
  in.get(r.sigma_3);
  in.get(r.cycles);
  in.get(r.peak_estimate);
  in.get(r.stop_after_peak);
  in.get(r.progress);
  return j;
}

// Every field of the result but the snapshots, in one order for both directions.
template <class IO, class R>
void fields(IO&& io, R& r) {
  auto& s = r.summary;
  io(r.ok, r.failure);
  io(s.sigma_3, s.q_f, s.eps_1_f, s.eps_v_end, s.sigma_3_max_error, s.max_inertial_number);
  io(s.balls, s.steps, s.bonds_installed, s.bonds_broken, s.porosity, s.wall_seconds);
  io(s.rebuilds, s.resorts, s.steps_before_shear);
  io(s.peak_found);
  auto& t = r.series;
  io(t.sigma_3_target, t.time, t.eps_1, t.eps_r, t.eps_v, t.sigma_1, t.sigma_3);
  auto& d = r.diagnostics;
  io(d.coordination, d.bonds_intact, d.bonds_broken, d.unbalanced_force_ratio, d.kinetic_energy);
}

ens::Bytes encode_result(const TriaxialResult& r) {
  ens::ByteWriter w;
  fields([&w](const auto&... v) { (w.put(v), ...); }, r);
  w.put<std::uint64_t>(r.series.loops.size());
  for (const auto& l : r.series.loops)
    w.put<std::uint64_t>(l.unload_begin)
        .put<std::uint64_t>(l.reload_begin)
        .put<std::uint64_t>(l.reload_end);
  return w.take();
}

TriaxialResult decode_result(const ens::Bytes& bytes) {
  ens::ByteReader in(bytes);
  TriaxialResult r;
  fields([&in](auto&... v) { (in.get(v), ...); }, r);
  r.series.loops.resize(in.get<std::uint64_t>());
  for (auto& l : r.series.loops) {
    l.unload_begin = in.get<std::uint64_t>();
    l.reload_begin = in.get<std::uint64_t>();
    l.reload_end = in.get<std::uint64_t>();
  }
  if (!in.done()) throw std::runtime_error("triaxial job: trailing bytes in a result");
  return r;
}

class SpecimenCache {
 public:
  using Ptr = std::shared_ptr<const Specimen>;
  // The specimen under `key`; the first caller generates it, callers meanwhile wait for it.
  Ptr get(const std::string& key, const Scene& scene, int threads) {
    std::promise<Ptr> promise;
    std::shared_future<Ptr> future;
    bool mine = false;
    {
      std::lock_guard lock(mutex_);
      const auto it = specimens_.find(key);
      if (it != specimens_.end()) {
        future = it->second;
      } else {
        if (specimens_.size() >= 16) specimens_.clear();  // porosity sweeps would grow it
        future = promise.get_future().share();
        specimens_.emplace(key, future);
        mine = true;
      }
    }
    if (mine) {
      try {
        Scene g = scene;
        g.numerics.threads = threads;
        promise.set_value(generate_specimen(g));
      } catch (...) {
        promise.set_exception(std::current_exception());
      }
    }
    return future.get();
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_future<Ptr>> specimens_;
};

TriaxialResult run_job(SpecimenCache& cache, const TriaxialJob& job, int threads) {
  TriaxialResult failed;
  failed.summary.sigma_3 = job.request.sigma_3;
  Scene scene;
  try {
    scene = load_scene(job.scene_file, job.overrides);
    if (!job.fidelity.empty()) {
      scene.specimen.fidelity_name = job.fidelity;
      scene.specimen.fidelity = fidelity_level(job.fidelity);
    }
    if (job.seed) scene.numerics.seed = *job.seed;
  } catch (const std::exception& e) {
    failed.failure = std::string("scene: ") + e.what();
    return failed;
  }
  std::shared_ptr<const Specimen> specimen;
  try {
    specimen = cache.get(job.scene_file + "|" + specimen_key(scene), scene, threads);
  } catch (const std::exception& e) {
    failed.failure = std::string("specimen generation: ") + e.what();
    return failed;
  }
  scene.numerics.threads = threads;
  try {
    return run_triaxial(scene, job.request, specimen);
  } catch (const std::exception& e) {
    failed.failure = e.what();
    return failed;
  }
}

}  // namespace

void add_triaxial_jobs(ens::Executor& executor) {
  if (executor.has_kind(kTriaxialJob)) return;
  auto cache = std::make_shared<SpecimenCache>();
  executor.add_kind(kTriaxialJob, [cache](const ens::Bytes& input, int threads) {
    return encode_result(run_job(*cache, get_job(input), threads));
  });
}

std::vector<TriaxialResult> run_triaxial_jobs(ens::Executor& executor,
                                              const std::vector<TriaxialJob>& jobs) {
  add_triaxial_jobs(executor);
  std::vector<ens::Bytes> inputs;
  for (const auto& j : jobs) {
    if (j.request.snapshot_every != 0)
      throw std::invalid_argument("run_triaxial_jobs: snapshots are not sent between ranks");
    ens::ByteWriter w;
    put(w, j);
    inputs.push_back(w.take());
  }
  std::vector<TriaxialResult> out;
  for (const auto& bytes : executor.run(kTriaxialJob, inputs)) out.push_back(decode_result(bytes));
  return out;
}

}  // namespace demcal::exp
