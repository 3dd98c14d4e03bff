// valve_optimal_control.cpp: trapezoidal direct collocation of the impact with a continuous
// valve opening, solved by Ipopt (valve_optimal_control.h).
#include "optim/valve_optimal_control.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/check.h"

namespace paa {
namespace {

constexpr int kNodeVars = 7;  // m_C, m_D, U_C, U_D, z, v, u
constexpr int kStates = 6;
constexpr int kU = 6;
// The model-layout index of each collocated state.
constexpr int kModelIndex[kStates] = {kMassC, kMassD, kGasC, kGasD, kPosition, kVelocity};

}  // namespace

ValveCollocation::ValveCollocation(const Scenario& sc, const ValveBoundSettings& s)
    : scenario_(sc),
      settings_(s),
      N_(std::max(2, s.intervals)),
      mass_(sc.drive.impact.mass),
      v0_(sc.drive.impact.speed),
      model_(sc.device, sc.effects, sc.options, sc.drive) {
  if (sc.drive.kind != DriveKind::kImpact || sc.options.gas_model != GasModel::kEnergy) {
    throw std::invalid_argument("ValveCollocation: needs an impact drive and the energy model");
  }
  // Assumption: the bound collocates the six gas and motion states only; the wall_heating
  // effect's wall temperatures are not among them (a bound for that device is not computed).
  if (model_.has_walls()) {
    throw std::invalid_argument(
        "ValveCollocation: the wall_heating effect's wall states are not collocated");
  }
  // Scales: the ideal constant deceleration and its stopping time.
  a_ref_ = v0_ * v0_ / (2.0 * s.stroke_limit);
  T_ref_ = v0_ / a_ref_;
  std::fill(y0_, y0_ + kMaxStates, 0.0);
  // An impact starts at z = 0 with the validated device's positive volumes.
  const bool started = model_.initial_state(sc.initial, 0.0, y0_);
  PAA_CHECK(started, "an impact's initial state");
  scale_[0] = y0_[kMassC] + y0_[kMassD];  // [kg] both masses on the total
  scale_[1] = scale_[0];
  scale_[2] = y0_[kGasC] + y0_[kGasD];  // [J] both energies on the total
  scale_[3] = scale_[2];
  scale_[4] = s.stroke_limit;  // [m]
  scale_[5] = v0_;             // [m/s]
}

bool ValveCollocation::node_rhs(const double* xk, double* f) const {
  double y[kMaxStates] = {};
  for (int i = 0; i < kStates; ++i) y[kModelIndex[i]] = xk[i] * scale_[i];
  Mode mode;
  mode.valve_open = true;
  mode.friction_sign = 1;  // assumption: moving in until the stop (v >= 0 is a bound)
  mode.valve_opening = std::clamp(xk[kU], 0.0, 1.0);  // the control u: C_d (u A_v)
  double ydot[kMaxStates] = {};
  if (!model_.rhs(0.0, y, mode, ydot)) return false;
  for (int i = 0; i < kStates; ++i) f[i] = ydot[kModelIndex[i]];
  return std::all_of(f, f + kStates, [](double v) { return std::isfinite(v); });
}

bool ValveCollocation::node_deceleration(const double* xk, double* a) const {
  double y[kMaxStates] = {};
  for (int i = 0; i < kStates; ++i) y[kModelIndex[i]] = xk[i] * scale_[i];
  Mode mode;
  mode.valve_open = true;
  mode.friction_sign = 1;
  const ForceState fs = model_.forces(0.0, y, mode);
  // MODEL.md 6: a = (F_gas + F_f) / M, F_f = +f_f while moving in.
  *a = (fs.F_gas + fs.F_friction) / mass_;
  return std::isfinite(*a);
}

bool ValveCollocation::defects(const double* xk, const double* xk1, double T_hat, double* d) const {
  double fk[kStates], fk1[kStates];
  if (!node_rhs(xk, fk) || !node_rhs(xk1, fk1)) return false;
  const double h = T_hat * T_ref_ / N_;
  for (int i = 0; i < kStates; ++i) {
    // Trapezoidal rule, scaled: (x_{k+1} - x_k - h/2 (f_k + f_{k+1})) / scale_i.
    d[i] = xk1[i] - xk[i] - 0.5 * h * (fk[i] + fk1[i]) / scale_[i];
  }
  return true;
}

void ValveCollocation::bounds(double* xl, double* xu, double* gl, double* gu) const {
  const double inf = 2e19;  // Ipopt's infinity
  for (int k = 0; k <= N_; ++k) {
    double* l = xl + kNodeVars * k;
    double* u = xu + kNodeVars * k;
    for (int i = 0; i < 4; ++i) {
      l[i] = 1e-6;  // masses and energies stay positive
      u[i] = inf;
    }
    l[4] = 0.0;
    u[4] = 1.0;  // z <= stroke_limit
    l[5] = 0.0;  // v >= 0: moving in
    u[5] = 1.5;
    l[kU] = 0.0;
    u[kU] = 1.0;
  }
  for (int i = 0; i < kStates; ++i) xl[i] = xu[i] = y0_[kModelIndex[i]] / scale_[i];
  xl[kNodeVars * N_ + 5] = xu[kNodeVars * N_ + 5] = 0.0;  // stopped at T
  const int iT = kNodeVars * (N_ + 1);
  xl[iT] = 0.05;
  xu[iT] = 50.0;
  xl[iT + 1] = 0.0;
  xu[iT + 1] = 1e3;
  for (int r = 0; r < kStates * N_; ++r) gl[r] = gu[r] = 0.0;
  for (int r = kStates * N_; r < num_constraints(); ++r) {
    gl[r] = -inf;
    gu[r] = 0.0;
  }
}

bool ValveCollocation::initial_guess(double* x, std::string* why) const {
  SimulationOptions opt;
  opt.output_interval = 0.0;
  Trajectory traj;
  const SimulationResult r = simulate(scenario_, opt, &traj);
  if (!r.ok()) {
    *why = std::string("the relay's simulation failed: ") + r.message;
    return false;
  }
  // The stop: the first sample after which zdot <= 0.
  const auto& s = traj.samples;
  size_t stop = s.size() - 1;
  for (size_t i = 1; i < s.size(); ++i) {
    if (s[i].zdot <= 0.0) {
      stop = i;
      break;
    }
  }
  double t_stop = s[stop].t;
  if (stop > 0 && s[stop - 1].zdot > 0 && s[stop].zdot < 0) {
    const double w = s[stop - 1].zdot / (s[stop - 1].zdot - s[stop].zdot);
    t_stop = s[stop - 1].t + w * (s[stop].t - s[stop - 1].t);
  }
  if (!(t_stop > 0)) {
    *why = "the relay's trajectory has no stop";
    return false;
  }
  size_t j = 0;
  double a_max = 0.0;
  for (int k = 0; k <= N_; ++k) {
    const double t = t_stop * k / N_;
    while (j + 1 < s.size() && s[j + 1].t < t) ++j;
    const Sample& a = s[j];
    const Sample& b = s[std::min(j + 1, s.size() - 1)];
    const double w = b.t > a.t ? std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0) : 0.0;
    auto lerp = [w](double p, double q) { return p + w * (q - p); };
    const double m_C = lerp(a.m_C, b.m_C), m_D = lerp(a.m_D, b.m_D);
    const double cv = scenario_.device.gas.cv;
    double* xk = x + kNodeVars * k;
    xk[0] = m_C / scale_[0];
    xk[1] = m_D / scale_[1];
    xk[2] = m_C * cv * lerp(a.T_C, b.T_C) / scale_[2];
    xk[3] = m_D * cv * lerp(a.T_D, b.T_D) / scale_[3];
    xk[4] = std::clamp(lerp(a.z, b.z) / scale_[4], 0.0, 1.0);
    xk[5] = std::clamp(lerp(a.zdot, b.zdot) / scale_[5], 0.0, 1.5);
    xk[kU] = w < 0.5 ? a.valve : b.valve;
    double acc = 0.0;
    if (node_deceleration(xk, &acc)) a_max = std::max(a_max, acc);
  }
  for (int i = 0; i < kStates; ++i) x[i] = y0_[kModelIndex[i]] / scale_[i];
  x[kNodeVars * N_ + 5] = 0.0;
  x[kNodeVars * (N_ + 1)] = t_stop / T_ref_;
  x[kNodeVars * (N_ + 1) + 1] = a_max / a_ref_;
  return true;
}

double ValveCollocation::objective(const double* x) const { return x[kNodeVars * (N_ + 1) + 1]; }

void ValveCollocation::objective_gradient(const double* x, double* grad) const {
  std::fill(grad, grad + num_variables(), 0.0);
  grad[kNodeVars * (N_ + 1) + 1] = 1.0;
}

bool ValveCollocation::constraints(const double* x, double* g) const {
  const double T_hat = x[kNodeVars * (N_ + 1)];
  const double a_hat = x[kNodeVars * (N_ + 1) + 1];
  for (int k = 0; k < N_; ++k) {
    if (!defects(x + kNodeVars * k, x + kNodeVars * (k + 1), T_hat, g + kStates * k)) return false;
  }
  for (int k = 0; k <= N_; ++k) {
    double a = 0.0;
    if (!node_deceleration(x + kNodeVars * k, &a)) return false;
    g[kStates * N_ + k] = a / a_ref_ - a_hat;
  }
  return true;
}

void ValveCollocation::jacobian_structure(std::vector<int>* rows, std::vector<int>* cols) const {
  rows->clear();
  cols->clear();
  const int iT = kNodeVars * (N_ + 1);
  for (int k = 0; k < N_; ++k) {
    for (int i = 0; i < kStates; ++i) {
      for (int c = 0; c < 2 * kNodeVars; ++c) {
        rows->push_back(kStates * k + i);
        cols->push_back(kNodeVars * k + c);
      }
      rows->push_back(kStates * k + i);
      cols->push_back(iT);
    }
  }
  for (int k = 0; k <= N_; ++k) {
    for (int c = 0; c < kStates; ++c) {  // u does not enter the deceleration
      rows->push_back(kStates * N_ + k);
      cols->push_back(kNodeVars * k + c);
    }
    rows->push_back(kStates * N_ + k);
    cols->push_back(iT + 1);
  }
}

bool ValveCollocation::jacobian_values(const double* x, double* values) const {
  // Central differences per block, in the order of jacobian_structure().
  const int iT = kNodeVars * (N_ + 1);
  size_t n = 0;
  double block[2 * kNodeVars + 1];
  for (int k = 0; k < N_; ++k) {
    double jac[kStates][2 * kNodeVars + 1];
    std::copy(x + kNodeVars * k, x + kNodeVars * (k + 2), block);
    block[2 * kNodeVars] = x[iT];
    for (int c = 0; c <= 2 * kNodeVars; ++c) {
      const double x0 = block[c];
      const double h = 1e-7 * std::max(1.0, std::abs(x0));
      double dp[kStates], dm[kStates];
      block[c] = x0 + h;
      if (!defects(block, block + kNodeVars, block[2 * kNodeVars], dp)) return false;
      block[c] = x0 - h;
      if (!defects(block, block + kNodeVars, block[2 * kNodeVars], dm)) return false;
      block[c] = x0;
      for (int i = 0; i < kStates; ++i) jac[i][c] = (dp[i] - dm[i]) / (2 * h);
    }
    for (int i = 0; i < kStates; ++i) {
      for (int c = 0; c <= 2 * kNodeVars; ++c) values[n++] = jac[i][c];
    }
  }
  for (int k = 0; k <= N_; ++k) {
    double node[kNodeVars];
    std::copy(x + kNodeVars * k, x + kNodeVars * (k + 1), node);
    for (int c = 0; c < kStates; ++c) {
      const double x0 = node[c];
      const double h = 1e-7 * std::max(1.0, std::abs(x0));
      double ap = 0.0, am = 0.0;
      node[c] = x0 + h;
      if (!node_deceleration(node, &ap)) return false;
      node[c] = x0 - h;
      if (!node_deceleration(node, &am)) return false;
      node[c] = x0;
      values[n++] = (ap - am) / (2 * h) / a_ref_;
    }
    values[n++] = -1.0;
  }
  return true;
}

namespace {

class CollocationTNLP : public Ipopt::TNLP {
 public:
  CollocationTNLP(const ValveCollocation& p, std::vector<double> x0)
      : p_(p), x0_(std::move(x0)), x_(x0_) {
    p_.jacobian_structure(&rows_, &cols_);
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = p_.num_variables();
    m = p_.num_constraints();
    nnz_jac = static_cast<Ipopt::Index>(rows_.size());
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index,
                       Ipopt::Number* gl, Ipopt::Number* gu) override {
    p_.bounds(xl, xu, gl, gu);
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    if (init_x) std::copy(x0_.begin(), x0_.end(), x);
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = p_.objective(x);
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    p_.objective_gradient(x, g);
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    return p_.constraints(x, g);
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (size_t i = 0; i < rows_.size(); ++i) {
        iRow[i] = rows_[i];
        jCol[i] = cols_[i];
      }
      return true;
    }
    return p_.jacobian_values(x, values);
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_.assign(x, x + n);
  }
  const std::vector<double>& solution() const { return x_; }

 private:
  const ValveCollocation& p_;
  std::vector<double> x0_, x_;
  std::vector<int> rows_, cols_;
};

const char* ipopt_status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates:
      return "Diverging_Iterates";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed:
      return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation:
      return "Error_In_Step_Computation";
    case Ipopt::Invalid_Number_Detected:
      return "Invalid_Number_Detected";
    default:
      return "Ipopt_Error";
  }
}

}  // namespace

ValveBoundResult valve_control_bound(const Scenario& sc, const ValveBoundSettings& s) {
  ValveBoundResult res;
  ValveCollocation problem(sc, s);
  std::vector<double> x0(problem.num_variables());
  std::string why;
  if (!problem.initial_guess(x0.data(), &why)) {
    res.status = why;
    return res;
  }
  const int N = problem.intervals();
  const int iT = kNodeVars * (N + 1);
  res.guess_peak_deceleration = x0[iT + 1] * problem.deceleration_scale();

  Ipopt::SmartPtr<CollocationTNLP> nlp = new CollocationTNLP(problem, x0);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("print_level", s.print_level);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("max_iter", s.max_iterations);
  app->Options()->SetNumericValue("tol", s.tolerance);
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  // Stop at "acceptable" when the tolerance cannot be reached (the flow law's kinks at r_cr
  // and at the linear segment make the last digits hard): 10 iterations within 1e-5.
  app->Options()->SetNumericValue("acceptable_tol", 1e-5);
  app->Options()->SetIntegerValue("acceptable_iter", 10);
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    res.status = "Ipopt initialisation failed";
    return res;
  }
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(nlp);
  res.status = ipopt_status_name(status);
  res.solved = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  if (IsValid(app->Statistics())) res.iterations = app->Statistics()->IterationCount();
  const std::vector<double>& x = nlp->solution();
  if (x.size() != x0.size()) {
    res.solved = false;
    return res;
  }
  res.peak_deceleration = x[iT + 1] * problem.deceleration_scale();
  res.final_time = x[iT] * problem.time_scale();
  res.final_stroke = x[kNodeVars * N + 4] * problem.state_scale(4);
  std::vector<double> g(problem.num_constraints());
  const bool ok = problem.constraints(x.data(), g.data());
  for (int k = 0; k <= N; ++k) {
    res.t.push_back(res.final_time * k / N);
    res.z.push_back(x[kNodeVars * k + 4] * problem.state_scale(4));
    res.v.push_back(x[kNodeVars * k + 5] * problem.state_scale(5));
    res.u.push_back(x[kNodeVars * k + kU]);
    res.deceleration.push_back(ok ? (g[kStates * N + k] + x[iT + 1]) * problem.deceleration_scale()
                                  : 0.0);
  }
  return res;
}

}  // namespace paa
