// Cached, batched, budgeted evaluation of residuals (objective.hpp).
#include "demcal/cal/objective.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>
#include <optional>

namespace demcal::cal {

Objective::Objective(ParameterSpace space, Target target, ResidualWeights weights, BatchModel model,
                     ObjectiveOptions options)
    : space_(std::move(space)),
      target_(std::move(target)),
      weights_(weights),
      model_(std::move(model)),
      options_(std::move(options)),
      residual_names_(cal::residual_names(target_, weights_)),
      requests_(test_requests(target_, weights_)),
      started_(std::chrono::steady_clock::now()) {}

double Objective::elapsed_seconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
}

bool Objective::budget_exhausted() const {
  return points_asked_ >= options_.max_evaluations || seconds_left() <= 0;
}

ModelInput Objective::model_input(const Point& x, long seed) const {
  ModelInput in;
  in.overrides = options_.fixed;
  for (std::size_t i = 0; i < space_.size(); ++i) {
    in.values[space_[i].path] = x[i];
    in.overrides[space_[i].path] = space_.scene_text(i, x[i]);
  }
  in.fidelity = options_.fidelity;
  in.seed = seed;
  in.tests = requests_;
  return in;
}

void Objective::consider_best(const Evaluation& e) {
  if (!e.ok || e.seed != options_.seed || e.fidelity != options_.fidelity) return;
  if (!has_best_ || e.objective < best_.objective) {
    best_ = e;
    has_best_ = true;
  }
}

void Objective::set_fidelity(const std::string& fidelity) {
  options_.fidelity = fidelity;
  // best() starts again with the points asked for at the new fidelity: the cache may hold
  // later points of a resumed run's log, which its path has not reached yet.
  has_best_ = false;
}

void Objective::prefill(const std::vector<Evaluation>& evaluations) {
  for (const auto& e : evaluations) {
    cache_[evaluation_key(e.x, e.fidelity, e.seed)] = e;
    next_index_ = std::max(next_index_, e.index + 1);
    dem_runs_ += e.macro.dem_runs;
  }
  // Not best(): it follows the points as they are asked for again (run_batch), so that it is
  // at every step what it was in the uninterrupted run. Set from the whole log, a global
  // stage would hand a later stage's best point to the next stage (session 27's review).

  // The budget is not charged here: a resumed run replays the optimizer from the start, and
  // each point is charged when it is first asked for (logged or not), as in the uninterrupted
  // run. So both have the same budget left at every step and take the same path; the replayed
  // points cost no model run.
  points_asked_ = 0;
}

std::vector<Evaluation> Objective::run_batch(const std::vector<Point>& points,
                                             const std::vector<long>& seeds,
                                             const std::string& stage, bool count) {
  std::vector<Evaluation> out(points.size());
  std::vector<Point> clipped(points.size());
  std::vector<std::size_t> todo;  // first occurrence of each uncached key
  std::unordered_map<std::string, std::size_t> pending;
  std::vector<std::string> keys(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    clipped[k] = space_.clip(points[k]);
    keys[k] = evaluation_key(clipped[k], options_.fidelity, seeds[k]);
    if (!cache_.count(keys[k]) && !pending.count(keys[k])) {
      pending[keys[k]] = k;
      todo.push_back(k);
    }
  }
  if (!todo.empty()) {
    // Indices are reserved in input order, so they do not depend on which point finishes first.
    const long first_index = next_index_;
    next_index_ += static_cast<long>(todo.size());
    const auto t0 = std::chrono::steady_clock::now();
    const auto make = [&](std::size_t m, MacroResult macro, double wall_seconds) {
      Evaluation e;
      e.index = first_index + static_cast<long>(m);
      e.x = clipped[todo[m]];
      e.fidelity = options_.fidelity;
      e.seed = seeds[todo[m]];
      e.stage = stage;
      e.counted = count;
      e.macro = std::move(macro);
      e.residuals = compute_residuals(target_, weights_, e.macro, options_.penalty);
      e.ok = e.macro.ok;
      e.failure = e.macro.failure;
      e.objective = 0;
      for (double r : e.residuals) e.objective += r * r;
      e.wall_seconds = e.macro.wall_seconds > 0 ? e.macro.wall_seconds : wall_seconds;
      for (auto& t : e.macro.tests) {
        t.eps_1.clear();
        t.q.clear();
        t.eps_v.clear();
      }
      return e;
    };
    // Each point goes to the log as soon as the model has finished it (no lost work if the
    // process is killed during a long batch); the model calls back from its threads.
    std::vector<std::optional<Evaluation>> done(todo.size());
    std::mutex done_mutex;
    std::exception_ptr log_error;
    std::vector<ModelInput> inputs;
    for (std::size_t m = 0; m < todo.size(); ++m) {
      inputs.push_back(model_input(clipped[todo[m]], seeds[todo[m]]));
      inputs.back().on_done = [&, m](const MacroResult& r) {
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        Evaluation e = make(m, r, seconds);
        std::lock_guard lock(done_mutex);
        try {
          if (log_ && !log_error) log_->append({e});
        } catch (...) {
          log_error = std::current_exception();  // rethrown below, not from a model thread
        }
        done[m] = std::move(e);
      };
    }
    std::vector<MacroResult> results;
    std::string model_error;
    try {
      results = model_(inputs);
    } catch (const std::exception& e) {
      // A model that throws (a DemError the model did not catch, a bad override) fails the
      // points of this batch it had not finished: they are logged and penalised, and the
      // calibration goes on.
      results.clear();
      model_error = std::string("the model failed: ") + e.what();
    }
    if (log_error) std::rethrow_exception(log_error);
    const double batch_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<Evaluation> fresh;  // finished without a callback: logged together
    for (std::size_t m = 0; m < todo.size(); ++m) {
      if (!done[m]) {
        MacroResult macro;
        if (m < results.size()) {
          macro = std::move(results[m]);
        } else {
          macro.failure =
              model_error.empty() ? "the model returned no result for this point" : model_error;
          macro.tests.resize(inputs[m].tests.size());
          for (std::size_t j = 0; j < inputs[m].tests.size(); ++j) {
            macro.tests[j].sigma_3 = inputs[m].tests[j].sigma_3;
            macro.tests[j].failure = macro.failure;
          }
        }
        done[m] = make(m, std::move(macro), batch_seconds / double(todo.size()));
        fresh.push_back(*done[m]);
      }
      const Evaluation& e = *done[m];
      ++model_evaluations_;
      dem_runs_ += e.macro.dem_runs;
      cache_[keys[todo[m]]] = e;
    }
    if (log_ && !fresh.empty()) log_->append(fresh);
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    out[k] = cache_.at(keys[k]);
    const bool was_new = pending.count(keys[k]) && pending[keys[k]] == k;
    // Each distinct point is charged once per process (Ceres re-asking a point is free).
    if (count && charged_.insert(keys[k]).second) ++points_asked_;
    // In input order, whatever the completion order; cached points too (a resumed run's).
    consider_best(out[k]);
    if (observer_) observer_(out[k], !was_new);
  }
  return out;
}

std::vector<Evaluation> Objective::evaluate_batch(const std::vector<Point>& points,
                                                  const std::string& stage) {
  return run_batch(points, std::vector<long>(points.size(), options_.seed), stage, true);
}

std::vector<Evaluation> Objective::evaluate_batch_uncounted(const std::vector<Point>& points,
                                                            const std::string& stage) {
  return run_batch(points, std::vector<long>(points.size(), options_.seed), stage, false);
}

Evaluation Objective::evaluate(const Point& point, const std::string& stage) {
  return run_batch({point}, {options_.seed}, stage, true).front();
}

Evaluation Objective::evaluate_at_seed(const Point& point, long seed, const std::string& stage) {
  return run_batch({point}, {seed}, stage, false).front();
}

std::vector<Evaluation> Objective::evaluate_at_seeds(const Point& point,
                                                     const std::vector<long>& seeds,
                                                     const std::string& stage) {
  return run_batch(std::vector<Point>(seeds.size(), point), seeds, stage, false);
}

}  // namespace demcal::cal
