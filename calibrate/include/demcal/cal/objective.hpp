// The calibration objective: a point of the parameter space -> weighted residuals against the
// target, through a BatchModel. Owns the cache (exact parameters + fidelity + seed), the
// budget, the best point seen and the hand-off of every finished batch to the log. The
// optimizer drivers only ever see this class.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <unordered_map>
#include <unordered_set>

#include "demcal/cal/evaluation.hpp"
#include "demcal/cal/evaluation_log.hpp"
#include "demcal/cal/residuals.hpp"

namespace demcal::cal {

struct ObjectiveOptions {
  std::string fidelity = "ci";
  long seed = 1;
  double penalty = 1e3;                      // residual of a failed run (each component)
  long max_evaluations = 100;                // budget: distinct evaluations (cache hits free)
  double max_wall_seconds = 3600;            // budget: wall time of this process
  std::map<std::string, std::string> fixed;  // scene overrides applied to every point
};

class Objective {
 public:
  Objective(ParameterSpace space, Target target, ResidualWeights weights, BatchModel model,
            ObjectiveOptions options);

  // Evaluates the points (clipped to the bounds) as one batch: cached ones come from the
  // cache, the rest go to the model together and then to the log. Returns one evaluation per
  // point, in order. Every point counts against the evaluation budget.
  std::vector<Evaluation> evaluate_batch(const std::vector<Point>& points,
                                         const std::string& stage);
  // The same, not counted against the budget (uncertainty analysis after the fit).
  std::vector<Evaluation> evaluate_batch_uncounted(const std::vector<Point>& points,
                                                   const std::string& stage);
  Evaluation evaluate(const Point& point, const std::string& stage);
  // The same at another seed (for the seed-to-seed spread); not counted against the budget.
  Evaluation evaluate_at_seed(const Point& point, long seed, const std::string& stage);
  // One point at several seeds as one batch (their runs spread over the executor together);
  // one evaluation per seed, in order; not counted against the budget.
  std::vector<Evaluation> evaluate_at_seeds(const Point& point, const std::vector<long>& seeds,
                                            const std::string& stage);

  // Fills the cache with evaluations of an earlier run (resume). Their indices continue. The
  // budget is charged as the optimizer asks for them again, so a resumed run replays the
  // uninterrupted run's path (and its budget) exactly, without running the model for them.
  void prefill(const std::vector<Evaluation>& evaluations);
  void set_log(std::shared_ptr<EvaluationLog> log) { log_ = std::move(log); }
  // Called after each evaluation, new or cached (progress output).
  void set_observer(std::function<void(const Evaluation&, bool cached)> f) {
    observer_ = std::move(f);
  }

  // Evaluates at another fidelity from now on (the refine stage): the cache keeps both, and
  // best() starts again, with the points asked for from now on at the new fidelity.
  void set_fidelity(const std::string& fidelity);

  bool budget_exhausted() const;
  long points_asked() const { return points_asked_; }
  long model_evaluations() const { return model_evaluations_; }  // new ones, this process
  long dem_runs() const { return dem_runs_; }                    // over the whole log
  double elapsed_seconds() const;
  double seconds_left() const { return options_.max_wall_seconds - elapsed_seconds(); }

  // The best ok evaluation at the objective's seed and fidelity (lowest sum of squares) of the
  // points asked for so far, cached or new; if any.
  const Evaluation* best() const { return has_best_ ? &best_ : nullptr; }

  const ParameterSpace& space() const { return space_; }
  const Target& target() const { return target_; }
  const ResidualWeights& weights() const { return weights_; }
  const ObjectiveOptions& options() const { return options_; }
  std::size_t residual_count() const { return residual_names_.size(); }
  const std::vector<std::string>& residual_names() const { return residual_names_; }

 private:
  // seeds: one per point.
  std::vector<Evaluation> run_batch(const std::vector<Point>& points,
                                    const std::vector<long>& seeds, const std::string& stage,
                                    bool count);
  ModelInput model_input(const Point& x, long seed) const;
  void consider_best(const Evaluation& e);

  ParameterSpace space_;
  Target target_;
  ResidualWeights weights_;
  BatchModel model_;
  ObjectiveOptions options_;
  std::vector<std::string> residual_names_;
  std::vector<TestRequest> requests_;
  std::unordered_map<std::string, Evaluation> cache_;
  std::unordered_set<std::string> charged_;  // keys charged to the budget in this process
  std::shared_ptr<EvaluationLog> log_;
  std::function<void(const Evaluation&, bool)> observer_;
  std::chrono::steady_clock::time_point started_;
  long next_index_ = 0;
  long points_asked_ = 0;
  long model_evaluations_ = 0;
  long dem_runs_ = 0;
  bool has_best_ = false;
  Evaluation best_;
};

}  // namespace demcal::cal
