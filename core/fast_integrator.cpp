#include "core/fast_integrator.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "core/event_search.h"

namespace paa {

namespace {

// Dormand-Prince 5(4) tableau (Hairer, Norsett, Wanner, Solving ODEs I, Table 5.2).
constexpr double c2 = 0.2, c3 = 0.3, c4 = 0.8, c5 = 8.0 / 9.0;
constexpr double a21 = 0.2;
constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                 a54 = -212.0 / 729.0;
constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                 a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
constexpr double a71 = 35.0 / 384.0, a73 = 500.0 / 1113.0, a74 = 125.0 / 192.0,
                 a75 = -2187.0 / 6784.0, a76 = 11.0 / 84.0;
// Error coefficients: 5th-order minus embedded 4th-order weights.
constexpr double e1 = 71.0 / 57600.0, e3 = -71.0 / 16695.0, e4 = 71.0 / 1920.0,
                 e5 = -17253.0 / 339200.0, e6 = 22.0 / 525.0, e7 = -1.0 / 40.0;
// Dense output (Hairer's CONTD5).
constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                 d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                 d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

constexpr double kSafety = 0.9;
constexpr double kFacMin = 0.2;   // largest decrease 1/kFacMax... (Hairer's facc1 = 1/fac1)
constexpr double kFacMax = 10.0;  // largest increase
constexpr double kBeta = 0.04;    // PI stabilisation
constexpr double kExpo1 = 0.2 - kBeta * 0.75;
const double kLogErrFloor = std::log(1e-4);  // Hairer's facold >= 1e-4

// How far past a predicted event crossing a step may reach (event_reach()).
constexpr double kEventReach = 1.5;

}  // namespace

FastIntegrator::FastIntegrator(const OdeSystem& system, const IntegratorSettings& settings)
    : system_(system), settings_(settings), n_(system.size()), n_events_(system.num_events()) {
  if (n_ > 16 || n_events_ > 8) throw std::invalid_argument("FastIntegrator: system too large");
  system_.scales(scale_);
  n_event_components_ = system.event_components(event_index_);
}

void FastIntegrator::reset(double t, const double* y) {
  t_ = t_prev_ = t;
  std::memcpy(y_, y, sizeof(double) * n_);
  if (!system_.rhs(t, y_, k1_)) {
    // A restart from a state the model rejects: the step loop will fail on it.
    std::fill(k1_, k1_ + n_, 0.0);
  }
  ++stats_.rhs_evaluations;
  if (n_events_ > 0) {
    system_.events_and_rates(t_, y_, k1_, g0_, gd0_);
    ++stats_.event_evaluations;
  }
  ++stats_.restarts;
  dense_ready_ = false;
  if (!have_h_) initial_step_size();
}

void FastIntegrator::initial_step_size() {
  // Hairer's HINIT: h from ||y||/||f|| and an estimate of the second derivative.
  double d0 = 0, d1s = 0;
  double sc[16];
  for (int i = 0; i < n_; ++i) {
    sc[i] = settings_.rtol * (scale_[i] + std::abs(y_[i]));
    d0 += (y_[i] / sc[i]) * (y_[i] / sc[i]);
    d1s += (k1_[i] / sc[i]) * (k1_[i] / sc[i]);
  }
  d0 = std::sqrt(d0 / n_);
  d1s = std::sqrt(d1s / n_);
  double h0 = (d0 < 1e-10 || d1s < 1e-10) ? 1e-6 : 0.01 * d0 / d1s;
  if (!std::isfinite(h0)) h0 = 1e-6;  // overflowing weights: the step loop decides
  for (int i = 0; i < n_; ++i) ystage_[i] = y_[i] + h0 * k1_[i];
  double d2 = 0;
  if (system_.rhs(t_ + h0, ystage_, k2_)) {
    for (int i = 0; i < n_; ++i) {
      const double d = (k2_[i] - k1_[i]) / sc[i];
      d2 += d * d;
    }
    d2 = std::sqrt(d2 / n_) / h0;
  }
  ++stats_.rhs_evaluations;
  const double dmax = std::max(d1s, d2);
  const double h1 = dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 0.2);
  h_ = std::min(100.0 * h0, h1);
  if (!(h_ > 0.0 && std::isfinite(h_))) h_ = h0;  // NaN or 0 from overflowing weights
  if (settings_.max_step > 0) h_ = std::min(h_, settings_.max_step);
  have_h_ = true;
}

StepResult FastIntegrator::step(double t_stop) {
  root_ = -1;
  if (!(settings_.rtol >= kFastRtolFloor && settings_.rtol < 1.0)) {
    return fail(FailureKind::kSettings,
                fmt::format("fast integrator: rtol {:g} is outside [{:g}, 1): below the floor "
                            "(10 units of round-off, as Hairer's DOPRI5) no step can meet it",
                            settings_.rtol, kFastRtolFloor));
  }
  const double span = t_stop - t_;
  if (!(span > 0.0)) return StepResult::kStop;
  const double h_min = 1e-14 * std::max(1.0, std::abs(t_));
  bool rejected = false;  // an attempt of this step was rejected
  const double reach = n_events_ > 0 ? event_reach() : std::numeric_limits<double>::infinity();
  // Attempts until one is accepted; each is counted against the work budget, so the loop ends
  // (and every rejection shrinks h by at least 1/kFacMin... until h_min).
  while (true) {
    if (stats_.steps + stats_.rejected_steps >= settings_.max_steps) {
      return fail(FailureKind::kWorkBudget,
                  fmt::format("fast integrator: work budget of {} steps (rejected ones included) "
                              "used up at t = {:g} s",
                              settings_.max_steps, t_));
    }
    if (stats_.rhs_evaluations >= settings_.max_rhs_evaluations) {
      return fail(FailureKind::kWorkBudget,
                  fmt::format("fast integrator: work budget of {} right-hand-side evaluations "
                              "used up at t = {:g} s",
                              settings_.max_rhs_evaluations, t_));
    }
    double h = settings_.fixed_step > 0.0 ? settings_.fixed_step : h_;
    if (settings_.fixed_step <= 0.0) h = std::min(h, reach);
    bool clamped = false;
    // Step to the stop when it is within reach, or when what would be left after this step is
    // a sliver (rounding of repeated t + h), so no step ever shrinks to nothing.
    if (h >= span || span - h <= 1e-9 * h + h_min) {
      h = span;
      clamped = true;
    } else if (settings_.fixed_step <= 0.0 && h > 0.5 * span && h < span) {
      // Avoid leaving a sliver before the stop: take two halves instead.
      h = 0.5 * span;
    }
    // Written so that NaN fails: a step size that is NaN, infinite or below h_min ends the run.
    if (!(h >= h_min && std::isfinite(h))) {
      return fail(FailureKind::kNumerical,
                  fmt::format("fast integrator: step size {:g} s {} at t = {:g} s", h,
                              std::isfinite(h) ? "too small" : "not finite", t_));
    }
    const double t = t_;
    const double* y = y_;
    const bool physical = stages(t, y, k1_, h, y1_, k7_);
    stats_.rhs_evaluations += 6;
    double err = physical ? error_norm(y, h) : 0.0;
    // A trial state the model calls non-physical, or an error estimate that is not finite
    // (overflow): shrink by 4 and try again; fixed steps cannot, they fail.
    const bool usable = physical && std::isfinite(err);
    if (settings_.fixed_step > 0.0) {
      if (!usable) {
        ++stats_.rejected_steps;
        return fail(FailureKind::kNumerical,
                    fmt::format("fast integrator: fixed step {:g} s reaches a non-physical state "
                                "at t = {:g} s",
                                h, t));
      }
      err = 0.0;  // fixed steps: accept every step
    }
    if (!(usable && err <= 1.0)) {
      ++stats_.rejected_steps;
      rejected = true;
      h_ = usable ? h / std::min(1.0 / kFacMin, std::pow(err, kExpo1) / kSafety) : 0.25 * h;
      continue;
    }
    // Accepted. PI control (Hairer's DOPRI5): h_new = h / (err^expo1 / fac_old^beta / safety).
    // One log and one exp (libm's are faster than any polynomial here without FMA).
    const double log_err = std::log(std::max(err, 1e-16));
    double fac = std::exp(kExpo1 * log_err - kBeta * log_fac_old_);
    fac = std::clamp(fac / kSafety, 1.0 / kFacMax, 1.0 / kFacMin);
    // After a rejection the step does not grow (Hairer's DOPRI5: HNEW = MIN(HNEW, H)).
    const double h_new = rejected ? std::min(h, h / fac) : h / fac;
    log_fac_old_ = std::max(log_err, kLogErrFloor);
    // A step cut short by the stop keeps the controller's own proposal.
    h_ = clamped ? std::max(h_, h_new) : h_new;
    if (settings_.max_step > 0) h_ = std::min(h_, settings_.max_step);
    ++stats_.steps;
    t_prev_ = t;
    t_step0_ = t;
    h_last_ = h;
    std::memcpy(y0_, y_, sizeof(double) * n_);
    // Rotate the derivative buffers: this step's start and end, the next one's start (first
    // same as last) and the buffer its end will go to.
    std::memcpy(kend_, k7_, sizeof(double) * n_);
    double* const spare = kstart_;
    kstart_ = k1_;
    k1_ = k7_;
    k7_ = spare;
    ydot_end_ = kend_;
    t_ = clamped ? t_stop : t + h;
    std::memcpy(y_, y1_, sizeof(double) * n_);
    dense_ready_ = false;
    if (n_events_ > 0 && find_root()) return StepResult::kRoot;
    return clamped ? StepResult::kStop : StepResult::kStep;
  }
}

double FastIntegrator::event_reach() const {
  // An event function rising towards zero (g < 0, dg/dt > 0) is predicted to cross after
  // -g / (dg/dt). A step far longer than that would be cut there by the root anyway: the
  // work past the root is lost, and its error test (over the whole step) fails more often
  // than the dynamics up to the root need (a chattering relay: one step per valve phase).
  // So the step reaches kEventReach times the predicted crossing, no further.
  double reach = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n_events_; ++i) {
    if (g0_[i] < 0.0 && gd0_[i] > 0.0) reach = std::min(reach, -kEventReach * g0_[i] / gd0_[i]);
  }
  return reach;
}

bool FastIntegrator::find_root() {
  // Events: the first rising crossing inside the step, sign changes and grazing ones.
  system_.events_and_rates(t_, y_, kend_, g1_, gd1_);
  ++stats_.event_evaluations;
  double t_root = t_;
  // Scratch for the interpolated event components; the others stay at their initial zeros.
  double* const ys = event_y_;
  double* const yds = event_ydot_;
  const auto interp = [&](double t, double* y, double* ydot) {
    interpolate_events((t - t_step0_) / h_last_, y, ydot);
  };
  root_ = first_rising_crossing(system_, interp, t_prev_, t_, EventEnds{g0_, g1_, gd0_, gd1_},
                                CrossingSearch::kAll, event_time_tolerance(settings_.rtol), ys, yds,
                                &t_root, &stats_.event_evaluations);
  if (root_ >= 0) {
    // Shorten the step to the root: the state there comes from the dense output.
    // (Measured: recomputing it by a Runge-Kutta step of the shortened length cuts the error of
    // a run with 400 switches about tenfold at equal rtol, but costs 6 more right-hand sides
    // per switch: no gain at equal cost, so it is not done.) The caller resets after handling
    // the event.
    evaluate_dense((t_root - t_step0_) / h_last_, y_, root_ydot_);
    ydot_end_ = root_ydot_;
    t_ = t_root;
    return true;
  }
  std::memcpy(g0_, g1_, sizeof(double) * n_events_);
  std::memcpy(gd0_, gd1_, sizeof(double) * n_events_);
  return false;
}

template <int N>
bool FastIntegrator::stages_n(double t, const double* y, const double* k1, double h, double* y1,
                              double* k7) {
  const int n = N > 0 ? N : n_;  // a compile-time size lets the compiler unroll and vectorise
  for (int i = 0; i < n; ++i) ystage_[i] = y[i] + h * a21 * k1[i];
  if (!system_.rhs(t + c2 * h, ystage_, k2_)) return false;
  for (int i = 0; i < n; ++i) ystage_[i] = y[i] + h * (a31 * k1[i] + a32 * k2_[i]);
  if (!system_.rhs(t + c3 * h, ystage_, k3_)) return false;
  for (int i = 0; i < n; ++i) ystage_[i] = y[i] + h * (a41 * k1[i] + a42 * k2_[i] + a43 * k3_[i]);
  if (!system_.rhs(t + c4 * h, ystage_, k4_)) return false;
  for (int i = 0; i < n; ++i)
    ystage_[i] = y[i] + h * (a51 * k1[i] + a52 * k2_[i] + a53 * k3_[i] + a54 * k4_[i]);
  if (!system_.rhs(t + c5 * h, ystage_, k5_)) return false;
  for (int i = 0; i < n; ++i)
    ystage_[i] =
        y[i] + h * (a61 * k1[i] + a62 * k2_[i] + a63 * k3_[i] + a64 * k4_[i] + a65 * k5_[i]);
  if (!system_.rhs(t + h, ystage_, k6_)) return false;
  for (int i = 0; i < n; ++i)
    y1[i] = y[i] + h * (a71 * k1[i] + a73 * k3_[i] + a74 * k4_[i] + a75 * k5_[i] + a76 * k6_[i]);
  return system_.rhs(t + h, y1, k7);
}

template <int N>
double FastIntegrator::error_norm_n(const double* y, double h) const {
  const int n = N > 0 ? N : n_;
  double err = 0.0;
  for (int i = 0; i < n; ++i) {
    const double sc = settings_.rtol * (scale_[i] + std::max(std::abs(y[i]), std::abs(y1_[i])));
    const double e =
        h * (e1 * k1_[i] + e3 * k3_[i] + e4 * k4_[i] + e5 * k5_[i] + e6 * k6_[i] + e7 * k7_[i]) /
        sc;
    err += e * e;
  }
  return std::sqrt(err / n);
}

bool FastIntegrator::stages(double t, const double* y, const double* k1, double h, double* y1,
                            double* k7) {
  // The absorber's two state sizes (kinematic, impact) at compile time, others at run time.
  switch (n_) {
    case 7:
      return stages_n<7>(t, y, k1, h, y1, k7);
    case 9:
      return stages_n<9>(t, y, k1, h, y1, k7);
    default:
      return stages_n<0>(t, y, k1, h, y1, k7);
  }
}

double FastIntegrator::error_norm(const double* y, double h) const {
  switch (n_) {
    case 7:
      return error_norm_n<7>(y, h);
    case 9:
      return error_norm_n<9>(y, h);
    default:
      return error_norm_n<0>(y, h);
  }
}

void FastIntegrator::build_dense() const {
  // Hairer's CONTD5 coefficients of the 4th-order continuous extension.
  const double h = h_last_;
  for (int i = 0; i < n_; ++i) {
    const double ydiff = y1_[i] - y0_[i];
    const double bspl = h * kstart_[i] - ydiff;
    dense_[0][i] = y0_[i];
    dense_[1][i] = ydiff;
    dense_[2][i] = bspl;
    dense_[3][i] = ydiff - h * kend_[i] - bspl;
    dense_[4][i] = h * (d1 * kstart_[i] + d3 * k3_[i] + d4 * k4_[i] + d5 * k5_[i] + d6 * k6_[i] +
                        d7 * kend_[i]);
  }
  dense_ready_ = true;
}

void FastIntegrator::evaluate_dense(double theta, double* y, double* ydot) const {
  if (!dense_ready_) build_dense();
  const double s = 1.0 - theta;
  for (int i = 0; i < n_; ++i) {
    const double A = dense_[1][i], B = dense_[2][i], C = dense_[3][i], D = dense_[4][i];
    const double inner = C + s * D;
    const double mid = B + theta * inner;
    const double outer = A + s * mid;
    if (y) y[i] = dense_[0][i] + theta * outer;
    if (ydot) {
      const double dmid = C + (1.0 - 2.0 * theta) * D;
      const double douter = -mid + s * dmid;
      ydot[i] = (outer + theta * douter) / h_last_;
    }
  }
}

void FastIntegrator::interpolate(double t, double* y, double* ydot) const {
  const double theta = h_last_ > 0.0 ? (t - t_step0_) / h_last_ : 0.0;
  evaluate_dense(std::clamp(theta, 0.0, 1.0), y, ydot);
}

void FastIntegrator::end_derivatives(double* ydot_start, double* ydot_end) const {
  if (ydot_start) std::memcpy(ydot_start, kstart_, sizeof(double) * n_);
  if (ydot_end) std::memcpy(ydot_end, ydot_end_, sizeof(double) * n_);
}

void FastIntegrator::interpolate_events(double theta, double* y, double* ydot) const {
  if (n_event_components_ < 0) {
    evaluate_dense(theta, y, ydot);
    return;
  }
  if (!dense_ready_) build_dense();
  const double s = 1.0 - theta;
  for (int k = 0; k < n_event_components_; ++k) {
    const int i = event_index_[k];
    const double A = dense_[1][i], B = dense_[2][i], C = dense_[3][i], D = dense_[4][i];
    const double inner = C + s * D;
    const double mid = B + theta * inner;
    const double outer = A + s * mid;
    y[i] = dense_[0][i] + theta * outer;
    if (ydot) {
      const double dmid = C + (1.0 - 2.0 * theta) * D;
      ydot[i] = (outer + theta * (-mid + s * dmid)) / h_last_;
    }
  }
}

}  // namespace paa
