// robust_design.cpp: worst-case search, working set, sampling check (robust_design.h).
#include "optim/robust_design.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/check.h"
#include "core/parallel.h"
#include "core/text.h"
#include "optim/evaluation_text.h"

namespace paa {

const char* worst_kind_name(int kind) {
  static const char* const names[kNumWorstKinds] = {"stroke", "deceleration", "pressure",
                                                    "absorbed"};
  return names[kind];
}

double worst_value(const SpeedEvaluation& e, int kind) {
  switch (kind) {
    case kWorstStroke:
      return e.margin_stroke;
    case kWorstDeceleration:
      return e.margin_deceleration;
    case kWorstPressure:
      return e.margin_pressure;
    default:
      return e.figures.absorbed_fraction.value_or(0.0);
  }
}

UncertainCase centre_case(const DesignProblem& p) {
  UncertainCase c;
  for (const UncertainParameter& u : p.uncertainty) c.values.push_back(u.centre());
  return c;
}

namespace {

DesignPoint with_force_ref(DesignPoint x, double force_ref) {
  x[kVarForceRef] = force_ref;
  return x;
}

// The caller's threads for DesignEvaluator::distributed_loop.
LocalFor on_threads(int threads) {
  return
      [threads](long n, const std::function<void(long)>& body) { parallel_for(n, threads, body); };
}

// A SpeedEvaluation from another MPI rank (evaluation_text.h, every field).
void read_speed_or_fail(std::string_view text, SpeedEvaluation* e) {
  PAA_CHECK(read_speed_evaluation(text, true, e),
            "a speed's evaluation from another MPI rank does not read");
}

// One worst case as text for the other MPI ranks, '|' between its fields (the case's values
// ',' between them; the run by evaluation_text.h), and back, bit for bit.
std::string worst_case_text(const WorstCase& w) {
  std::string values;
  for (double v : w.c.values) values += (values.empty() ? "" : ",") + format_number(v);
  return values + "|" + speed_evaluation_text(w.e, true) + "|" + format_number(w.value) + "|" +
         (w.interior ? "1" : "0");
}
void read_worst_case(const std::vector<std::string_view>& f, size_t at, WorstCase* w) {
  w->c.values.clear();
  if (!f.at(at).empty()) {
    for (std::string_view v : split_fields(f[at], ',')) {
      double d = 0;
      PAA_CHECK(read_double_field(v, &d), "a case value from another MPI rank does not read");
      w->c.values.push_back(d);
    }
  }
  read_speed_or_fail(f.at(at + 1), &w->e);
  PAA_CHECK(
      read_double_field(f.at(at + 2), &w->value) && read_flag_field(f.at(at + 3), &w->interior),
      "a worst case from another MPI rank does not read");
}

// The worst-case search at one speed (robust_design.h).
SpeedWorstCases search_speed(const DesignEvaluator& ev, const DesignPoint& x, double speed,
                             int line_points, long* runs) {
  const std::vector<UncertainParameter>& params = ev.problem().uncertainty;
  const size_t n = params.size();
  SpeedWorstCases out;
  out.speed = speed;
  out.force_ref = x[kVarForceRef];
  auto run = [&](const UncertainCase& c) {
    ++*runs;
    return ev.evaluate_case(x, speed, &c);
  };
  // Corners (bit i of k: parameter i at its max) and the centre.
  std::vector<UncertainCase> candidates;
  for (unsigned long k = 0; k < (1ul << n); ++k) {
    UncertainCase c;
    for (size_t i = 0; i < n; ++i) c.values.push_back((k >> i) & 1 ? params[i].max : params[i].min);
    candidates.push_back(std::move(c));
  }
  candidates.push_back(centre_case(ev.problem()));
  std::vector<SpeedEvaluation> results;
  for (const UncertainCase& c : candidates) results.push_back(run(c));
  for (int kind = 0; kind < kNumWorstKinds; ++kind) {
    size_t best = 0;
    for (size_t j = 1; j < results.size(); ++j) {
      if (worst_value(results[j], kind) < worst_value(results[best], kind)) best = j;
    }
    WorstCase w{candidates[best], results[best], worst_value(results[best], kind), false};
    // One coordinate pass of line searches from the worst corner.
    for (size_t i = 0; i < n; ++i) {
      const double lo = params[i].min, hi = params[i].max;
      auto value_at = [&](double v, SpeedEvaluation* e) {
        UncertainCase c = w.c;
        c.values[i] = v;
        *e = run(c);
        return worst_value(*e, kind);
      };
      double best_v = w.c.values[i], best_val = w.value;
      SpeedEvaluation best_e = w.e;
      std::vector<double> ts(line_points + 2), vals(line_points + 2);
      for (int k = 0; k < line_points + 2; ++k) {
        ts[k] = lo + (hi - lo) * k / (line_points + 1);
        SpeedEvaluation e;
        // The ends: the worst point's own value where it lies there, else a run.
        if ((k == 0 || k == line_points + 1) && ts[k] == w.c.values[i]) {
          vals[k] = w.value;
          continue;
        }
        vals[k] = value_at(ts[k], &e);
        if (vals[k] < best_val) {
          best_val = vals[k];
          best_v = ts[k];
          best_e = e;
        }
      }
      // Golden section in the bracket of the smallest interior value.
      const int m = static_cast<int>(std::min_element(vals.begin(), vals.end()) - vals.begin());
      if (m > 0 && m < line_points + 1) {
        const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
        double a = ts[m - 1], c = ts[m + 1];
        for (int it = 0; it < 8; ++it) {
          const double x1 = c - phi * (c - a), x2 = a + phi * (c - a);
          SpeedEvaluation e1, e2;
          const double f1 = value_at(x1, &e1), f2 = value_at(x2, &e2);
          if (f1 < best_val) {
            best_val = f1;
            best_v = x1;
            best_e = e1;
          }
          if (f2 < best_val) {
            best_val = f2;
            best_v = x2;
            best_e = e2;
          }
          if (f1 <= f2) {
            c = x2;
          } else {
            a = x1;
          }
        }
      }
      if (best_val < w.value) {
        w.c.values[i] = best_v;
        w.value = best_val;
        w.e = best_e;
        w.interior = true;
      }
    }
    out.worst[kind] = std::move(w);
  }
  return out;
}

}  // namespace

WorstCaseSearch find_worst_cases(const DesignEvaluator& ev, const DesignPoint& x,
                                 const std::vector<double>& force_refs, int threads,
                                 int line_points) {
  const DesignProblem& p = ev.problem();
  PAA_CHECK(force_refs.size() == p.speeds.size(), "one force_ref per speed");
  WorstCaseSearch s;
  s.speeds.resize(p.speeds.size());
  s.corners = 1 << p.uncertainty.size();
  std::vector<long> runs(p.speeds.size(), 0);
  // Each speed's search on one rank (MPI), its result and run count to every rank: its runs,
  // speed and force_ref, then each kind's worst case ('|' between the fields).
  ev.distributed_loop(
      static_cast<long>(p.speeds.size()), on_threads(threads),
      [&](long i) {
        s.speeds[i] = search_speed(ev, with_force_ref(x, force_refs[i]), p.speeds[i],
                                   std::max(1, line_points), &runs[i]);
      },
      [&](long i) {
        const SpeedWorstCases& sp = s.speeds[i];
        std::string text = std::to_string(runs[i]) + "|" + format_number(sp.speed) + "|" +
                           format_number(sp.force_ref);
        for (const WorstCase& w : sp.worst) text += "|" + worst_case_text(w);
        return text;
      },
      [&](long i, std::string_view text) {
        const std::vector<std::string_view> f = split_fields(text, '|');
        PAA_CHECK(f.size() == 3 + 4 * kNumWorstKinds, "a worst-case search from another rank");
        SpeedWorstCases& sp = s.speeds[i];
        PAA_CHECK(read_long_field(f[0], 0, std::numeric_limits<long>::max(), &runs[i]) &&
                      read_double_field(f[1], &sp.speed) && read_double_field(f[2], &sp.force_ref),
                  "a worst-case search from another MPI rank does not read");
        for (int kind = 0; kind < kNumWorstKinds; ++kind)
          read_worst_case(f, 3 + 4 * kind, &sp.worst[kind]);
      });
  for (long r : runs) s.runs += r;
  return s;
}

bool worst_cases_hold(const WorstCaseSearch& s, double required_margin) {
  for (const SpeedWorstCases& sp : s.speeds) {
    for (int kind = 0; kind < kWorstAbsorbed; ++kind) {
      const SpeedEvaluation& e = sp.worst[kind].e;
      if (e.status != Status::kOk || !stopped_the_body(e.outcome)) return false;
      if (sp.worst[kind].value < required_margin) return false;
    }
    // The switch limit at any of the worst cases.
    for (const WorstCase& w : sp.worst) {
      if (w.e.margin_switches < 0) return false;
    }
  }
  return true;
}

std::vector<UncertainCase> choose_working_set(const DesignProblem& p,
                                              const std::vector<const WorstCaseSearch*>& searches,
                                              const std::vector<UncertainCase>& keep) {
  std::vector<UncertainCase> set = keep;
  auto add = [&](const UncertainCase& c) {
    for (const UncertainCase& d : set) {
      if (d.values == c.values) return;
    }
    set.push_back(c);
  };
  for (const WorstCaseSearch* s : searches) {
    for (int kind = 0; kind < kNumWorstKinds; ++kind) {
      const WorstCase* worst = nullptr;
      for (const SpeedWorstCases& sp : s->speeds) {
        if (!worst || sp.worst[kind].value < worst->value) worst = &sp.worst[kind];
      }
      if (worst) add(worst->c);
    }
  }
  add(centre_case(p));  // last: the evaluator stops at the first infeasible case
  return set;
}

WorstCaseSearch rerun_worst_cases(const DesignEvaluator& ev, const DesignPoint& x,
                                  const WorstCaseSearch& search, int threads) {
  WorstCaseSearch out = search;
  out.runs = 0;
  const long n = static_cast<long>(search.speeds.size()) * kNumWorstKinds;
  auto worst = [&out](long k) -> WorstCase& {
    return out.speeds[k / kNumWorstKinds].worst[k % kNumWorstKinds];
  };
  ev.distributed_loop(
      n, on_threads(threads),
      [&](long k) {
        const SpeedWorstCases& sp = out.speeds[k / kNumWorstKinds];
        WorstCase& w = worst(k);
        w.e = ev.evaluate_case(with_force_ref(x, sp.force_ref), sp.speed, &w.c);
        w.value = worst_value(w.e, static_cast<int>(k % kNumWorstKinds));
      },
      [&](long k) { return speed_evaluation_text(worst(k).e, true); },
      [&](long k, std::string_view text) {
        WorstCase& w = worst(k);
        read_speed_or_fail(text, &w.e);
        w.value = worst_value(w.e, static_cast<int>(k % kNumWorstKinds));
      });
  out.runs = n;
  return out;
}

double clopper_pearson_upper(long failures, long trials, double confidence) {
  PAA_CHECK(trials > 0 && failures >= 0 && failures <= trials, "binomial counts");
  if (failures == trials) return 1.0;
  const double alpha = 1.0 - confidence;
  // P(X <= k | n, p), summed in logs (n up to ~1e6 is fine).
  auto cdf = [&](double p) {
    double sum = 0.0;
    const double lp = std::log(p), lq = std::log1p(-p);
    for (long i = 0; i <= failures; ++i) {
      sum += std::exp(std::lgamma(trials + 1.0) - std::lgamma(i + 1.0) -
                      std::lgamma(trials - i + 1.0) + i * lp + (trials - i) * lq);
    }
    return sum;
  };
  // The cdf falls monotonically in p: bisection to 1e-12.
  double lo = static_cast<double>(failures) / trials, hi = 1.0;
  for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (cdf(mid) > alpha ? lo : hi) = mid;
  }
  return hi;
}

SampleCheck sample_design(const DesignEvaluator& ev, const DesignPoint& x,
                          const std::vector<double>& force_refs, long samples, unsigned long seed,
                          int threads) {
  const DesignProblem& p = ev.problem();
  PAA_CHECK(force_refs.size() == p.speeds.size() && samples > 0, "sample_design arguments");
  // The cases, drawn in order from one generator: the same seed gives the same cases.
  std::mt19937_64 rng(seed);
  std::vector<UncertainCase> cases(samples);
  for (UncertainCase& c : cases) {
    for (const UncertainParameter& u : p.uncertainty) {
      double v;
      if (u.distribution == Distribution::kUniform) {
        v = std::uniform_real_distribution<double>(u.min, u.max)(rng);
      } else {
        std::normal_distribution<double> normal(u.mean, u.sigma);
        do v = normal(rng);
        while (v < u.min || v > u.max);  // truncation by rejection
      }
      c.values.push_back(v);
    }
  }
  const size_t n_speeds = p.speeds.size();
  std::vector<SpeedEvaluation> runs(static_cast<size_t>(samples) * n_speeds);
  ev.distributed_loop(
      static_cast<long>(runs.size()), on_threads(threads),
      [&](long k) {
        const size_t i = static_cast<size_t>(k) % n_speeds;
        runs[k] =
            ev.evaluate_case(with_force_ref(x, force_refs[i]), p.speeds[i], &cases[k / n_speeds]);
      },
      [&](long k) { return speed_evaluation_text(runs[k], true); },
      [&](long k, std::string_view text) { read_speed_or_fail(text, &runs[k]); });
  SampleCheck out;
  out.samples = samples;
  out.seed = seed;
  out.runs = static_cast<long>(runs.size());
  out.min_absorbed = std::numeric_limits<double>::infinity();
  const double r = ev.required_margin();
  double absorbed_sum = 0.0;
  for (long s = 0; s < samples; ++s) {
    std::array<bool, 4> broke = {false, false, false, false};
    bool failed = false;
    for (size_t i = 0; i < n_speeds; ++i) {
      const SpeedEvaluation& e = runs[s * n_speeds + i];
      const double a = e.figures.absorbed_fraction.value_or(0.0);
      absorbed_sum += a;
      out.min_absorbed = std::min(out.min_absorbed, a);
      if (e.status != Status::kOk) {
        failed = true;
        continue;
      }
      broke[0] = broke[0] || e.margin_stroke < r || e.figures.bottomed_out;
      broke[1] = broke[1] || (e.figures.peak_deceleration && e.margin_deceleration < r);
      broke[2] = broke[2] || (e.figures.peak_pressure && e.margin_pressure < r);
      broke[3] = broke[3] || e.margin_switches < 0;
    }
    for (int k = 0; k < 4; ++k) out.breaks[k] += broke[k] ? 1 : 0;
    out.failed += failed ? 1 : 0;
    out.any += (failed || broke[0] || broke[1] || broke[2] || broke[3]) ? 1 : 0;
  }
  for (int k = 0; k < 4; ++k) out.upper[k] = clopper_pearson_upper(out.breaks[k], samples);
  out.any_upper = clopper_pearson_upper(out.any, samples);
  out.mean_absorbed = absorbed_sum / static_cast<double>(runs.size());
  return out;
}

}  // namespace paa

namespace paa {

DesignProblem with_schedule(const DesignProblem& problem, const OptimizationResult& adaptive) {
  DesignProblem p = problem;
  p.base.controller.schedule_speed = problem.speeds;
  p.base.controller.schedule_force_ref = adaptive.force_refs;
  return p;
}

RobustOptimization optimize_robust(const DesignProblem& problem, const OptimizerSettings& fixed_s,
                                   const OptimizerSettings& adaptive_s, unsigned threads,
                                   const ModeOptimizer& optimize, int max_rounds,
                                   int robust_scan_points) {
  RobustOptimization out;
  out.problem = problem;
  out.problem.cases.clear();
  out.robust = !problem.uncertainty.empty();
  const int n_threads = static_cast<int>(threads);
  auto searches = [&](const DesignEvaluator& ev) {
    out.fixed_worst = find_worst_cases(ev, out.fixed.point, out.fixed.force_refs, n_threads);
    // The adaptive design as built: its schedule read at the measured speed, so that an
    // uncertain controller.speed_error acts (the fixed design has no schedule).
    DesignProblem scheduled = with_schedule(ev.problem(), out.adaptive);
    scheduled.cases.clear();
    const DesignEvaluator sev(scheduled, 1, IntegratorKind::kFast);
    out.adaptive_worst =
        find_worst_cases(sev, out.adaptive.point, out.adaptive.force_refs, n_threads);
    out.simulations += out.fixed_worst.runs + out.adaptive_worst.runs;
    out.fixed_holds = worst_cases_hold(out.fixed_worst, ev.required_margin());
    out.adaptive_holds = worst_cases_hold(out.adaptive_worst, ev.required_margin());
  };
  if (!out.robust) {
    DesignEvaluator ev(out.problem, threads, IntegratorKind::kFast);
    out.fixed = optimize("fixed threshold", ev, ThresholdMode::kFixed, fixed_s);
    out.adaptive = optimize("adaptive threshold", ev, ThresholdMode::kAdaptive, adaptive_s);
    out.simulations += ev.counters().simulations;
    out.fixed_holds = out.fixed.evaluation.feasible;
    out.adaptive_holds = out.adaptive.evaluation.feasible;
    return out;
  }
  {
    // Round 0: the fixed mode only (the adaptive one costs ~70x more per evaluation); the worst
    // cases of its optimum start the working set of both modes.
    DesignEvaluator ev(out.problem, threads, IntegratorKind::kFast);
    out.nominal_fixed = optimize("nominal, fixed threshold", ev, ThresholdMode::kFixed, fixed_s);
    out.fixed_worst =
        find_worst_cases(ev, out.nominal_fixed.point, out.nominal_fixed.force_refs, n_threads);
    out.simulations += ev.counters().simulations + out.fixed_worst.runs;
    out.nominal_worst = out.fixed_worst;
  }
  for (int round = 1; round <= std::max(1, max_rounds); ++round) {
    std::vector<const WorstCaseSearch*> found = {&out.fixed_worst};
    if (round > 1) found.push_back(&out.adaptive_worst);
    out.problem.cases = choose_working_set(out.problem, found, out.problem.cases);
    out.cases_per_round.push_back(static_cast<int>(out.problem.cases.size()));
    DesignEvaluator ev(out.problem, threads, IntegratorKind::kFast);
    // Assumption: half the inner scan of the adaptive mode (12 points per half instead of 24)
    // on the working set; the refinement rounds and the golden section stay (measured: the
    // default problem within its minute).
    ev.scan_points = robust_scan_points;
    const std::string tag = "robust round " + std::to_string(round) + ", ";
    out.fixed = optimize(tag + "fixed threshold", ev, ThresholdMode::kFixed, fixed_s);
    out.adaptive = optimize(tag + "adaptive threshold", ev, ThresholdMode::kAdaptive, adaptive_s);
    out.simulations += ev.counters().simulations;
    searches(ev);
    if (out.fixed_holds && out.adaptive_holds) break;
  }
  return out;
}

}  // namespace paa

namespace paa {

DesignCheck check_design(const DesignProblem& problem, const DesignPoint& x,
                         const std::vector<double>& force_refs, const WorstCaseSearch& fast_worst,
                         long samples, unsigned long seed, int threads) {
  DesignCheck out;
  DesignProblem p = problem;
  p.cases.clear();
  DesignEvaluator cvode(p, 1, IntegratorKind::kCvode);
  out.cvode_worst = rerun_worst_cases(cvode, x, fast_worst, threads);
  out.worst_holds = worst_cases_hold(out.cvode_worst, 0.0);
  if (samples > 0 && !p.uncertainty.empty()) {
    out.samples = sample_design(cvode, x, force_refs, samples, seed, threads);
  }
  return out;
}

DesignProblem ideal_relay_problem(const DesignProblem& problem) {
  DesignProblem p = problem;
  p.base.controller.sample_period = 0.0;
  p.base.controller.delay = 0.0;
  p.base.controller.min_dwell = 0.0;
  return p;
}

IdealComparison compare_ideal_relay(const DesignProblem& problem, const OptimizationResult& fixed,
                                    const OptimizationResult& adaptive,
                                    const OptimizerSettings& fixed_s,
                                    const OptimizerSettings& adaptive_s, unsigned threads,
                                    const ModeOptimizer& optimize) {
  IdealComparison out;
  const Controller& c = problem.base.controller;
  if (c.sample_period == 0.0 && c.delay == 0.0 && c.min_dwell == 0.0) {
    return out;
  }
  out.done = true;
  const DesignProblem ideal = ideal_relay_problem(problem);
  {
    DesignEvaluator ev(ideal, threads, IntegratorKind::kFast);
    out.fixed_ideal = ev.evaluate_fixed(fixed.point);
    out.adaptive_ideal = ev.evaluate_schedule(adaptive.point, adaptive.force_refs);
    out.simulations += ev.counters().simulations;
  }
  DesignProblem nominal_ideal = ideal;
  nominal_ideal.cases.clear();
  DesignEvaluator ideal_ev(nominal_ideal, threads, IntegratorKind::kFast);
  out.ideal_fixed =
      optimize("ideal relay, nominal, fixed threshold", ideal_ev, ThresholdMode::kFixed, fixed_s);
  // A third of the adaptive budget (assumption: enough for a comparison, keeps the default run
  // within its minute).
  OptimizerSettings third = adaptive_s;
  third.global_evaluations = std::max<long>(1, adaptive_s.global_evaluations / 3);
  third.local_evaluations = std::max<long>(1, adaptive_s.local_evaluations / 3);
  out.ideal_adaptive = optimize("ideal relay, nominal, adaptive threshold", ideal_ev,
                                ThresholdMode::kAdaptive, third);
  out.simulations += ideal_ev.counters().simulations;
  DesignProblem nominal = problem;
  nominal.cases.clear();
  DesignEvaluator real_ev(nominal, threads, IntegratorKind::kFast);
  out.ideal_fixed_real = real_ev.evaluate_fixed(out.ideal_fixed.point);
  out.ideal_adaptive_real =
      real_ev.evaluate_schedule(out.ideal_adaptive.point, out.ideal_adaptive.force_refs);
  out.simulations += real_ev.counters().simulations;
  if (!problem.cases.empty()) {
    DesignEvaluator cases_ev(problem, threads, IntegratorKind::kFast);
    out.ideal_fixed_real_cases = cases_ev.evaluate_fixed(out.ideal_fixed.point);
    out.ideal_adaptive_real_cases =
        cases_ev.evaluate_schedule(out.ideal_adaptive.point, out.ideal_adaptive.force_refs);
    out.simulations += cases_ev.counters().simulations;
  } else {
    out.ideal_fixed_real_cases = out.ideal_fixed_real;
    out.ideal_adaptive_real_cases = out.ideal_adaptive_real;
  }
  return out;
}

}  // namespace paa
