// The NLopt stages: derivative-free minimisation of the sum of squares on the unit cube.
#include <limits>
#include <stdexcept>
#include <string>
#include <nlopt.hpp>

#include "demcal/cal/optimizer_stage.hpp"

namespace demcal::cal {
namespace {

struct Context {
  Objective* objective;
  nlopt::opt* opt;
  std::string stage;
  long max_points;
  long asked_before;
  double last = std::numeric_limits<double>::max();
};

double nlopt_objective(const std::vector<double>& u, std::vector<double>&, void* data) {
  auto* ctx = static_cast<Context*>(data);
  if (ctx->objective->budget_exhausted() ||
      ctx->objective->points_asked() - ctx->asked_before >= ctx->max_points) {
    ctx->opt->force_stop();
    return ctx->last;
  }
  const Evaluation e = ctx->objective->evaluate(ctx->objective->space().from_unit(u), ctx->stage);
  ctx->last = e.objective;
  return e.objective;
}

nlopt::algorithm algorithm_of(const std::string& method) {
  if (method == "bobyqa") return nlopt::LN_BOBYQA;
  if (method == "sbplx") return nlopt::LN_SBPLX;
  if (method == "crs2") return nlopt::GN_CRS2_LM;
  if (method == "direct_l") return nlopt::GN_DIRECT_L;
  throw std::invalid_argument("unknown NLopt method \"" + method +
                              "\" (allowed: bobyqa, sbplx, crs2, direct_l)");
}

}  // namespace

StageResult run_nlopt_stage(Objective& objective, const std::vector<double>& unit_start,
                            const std::string& method, long max_points,
                            const OptimizerOptions& options, long seed) {
  const std::size_t n = objective.space().size();
  nlopt::opt opt(algorithm_of(method), static_cast<unsigned>(n));
  nlopt::srand(static_cast<unsigned long>(seed));  // CRS2's population: seeded, reproducible
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  Context ctx{&objective, &opt, method, max_points, objective.points_asked()};
  opt.set_min_objective(nlopt_objective, &ctx);
  opt.set_maxeval(static_cast<int>(std::max<long>(1, max_points)));
  opt.set_xtol_abs(options.xtol);
  opt.set_ftol_rel(1e-10);
  if (method == "bobyqa" || method == "sbplx") opt.set_initial_step(options.initial_step);
  if (method == "crs2") opt.set_population(static_cast<unsigned>(10 * (n + 1)));
  if (unit_start.size() != n)
    throw std::invalid_argument("run_nlopt_stage: the start has " +
                                std::to_string(unit_start.size()) + " unit coordinates, the "
                                "space " + std::to_string(n) + " parameters");
  std::vector<double> u = unit_start;
  double f = 0;
  StageResult r;
  r.method = method;
  try {
    const nlopt::result res = opt.optimize(u, f);
    r.message = "nlopt result " + std::to_string(static_cast<int>(res));
  } catch (const nlopt::forced_stop&) {
    r.message = "stopped at the evaluation budget";
  } catch (const std::exception& e) {
    r.message = std::string("nlopt: ") + e.what();
  }
  r.x = objective.space().from_unit(u);
  r.objective = f;
  r.points = objective.points_asked() - ctx.asked_before;
  return r;
}

}  // namespace demcal::cal
