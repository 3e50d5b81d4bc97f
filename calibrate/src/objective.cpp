// Cached, batched, budgeted evaluation of residuals (objective.hpp).
#include "demcal/cal/objective.hpp"

#include <cmath>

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

void Objective::prefill(const std::vector<Evaluation>& evaluations) {
  for (const auto& e : evaluations) {
    cache_[evaluation_key(e.x, e.fidelity, e.seed)] = e;
    next_index_ = std::max(next_index_, e.index + 1);
    dem_runs_ += e.macro.dem_runs;
    consider_best(e);
  }
  // The budget is of distinct evaluations: those in the log count once, replays are free.
  points_asked_ = static_cast<long>(cache_.size());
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
    std::vector<ModelInput> inputs;
    for (std::size_t k : todo) inputs.push_back(model_input(clipped[k], seeds[k]));
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<MacroResult> results = model_(inputs);
    const double batch_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<Evaluation> fresh;
    for (std::size_t m = 0; m < todo.size(); ++m) {
      Evaluation e;
      e.index = next_index_++;
      e.x = clipped[todo[m]];
      e.fidelity = options_.fidelity;
      e.seed = seeds[todo[m]];
      e.stage = stage;
      if (m < results.size()) {
        e.macro = std::move(results[m]);
      } else {
        e.macro.failure = "the model returned no result for this point";
      }
      e.residuals = compute_residuals(target_, weights_, e.macro, options_.penalty);
      e.ok = e.macro.ok;
      e.failure = e.macro.failure;
      e.objective = 0;
      for (double r : e.residuals) e.objective += r * r;
      e.wall_seconds =
          e.macro.wall_seconds > 0 ? e.macro.wall_seconds : batch_seconds / double(todo.size());
      for (auto& t : e.macro.tests) {
        t.eps_1.clear();
        t.q.clear();
        t.eps_v.clear();
      }
      ++model_evaluations_;
      dem_runs_ += e.macro.dem_runs;
      consider_best(e);
      cache_[keys[todo[m]]] = e;
      fresh.push_back(e);
    }
    if (log_) log_->append(fresh);
  }
  for (std::size_t k = 0; k < points.size(); ++k) {
    out[k] = cache_.at(keys[k]);
    const bool was_new = pending.count(keys[k]) && pending[keys[k]] == k;
    if (count && was_new) ++points_asked_;  // cache hits (Ceres re-asks points) are free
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
