// valve_optimal_control.h: the Ipopt bound of issue 3 on what any valve controller could do.
//
// For one device and one impact (a Scenario with an impact drive), the valve opening is a
// continuous control u(t) in [0, 1] (A_v(t) = u(t) A_v, MODEL.md 3) instead of the relay, and
// the optimal-control problem
//     minimise  a_max
//     subject to  MODEL.md 2-4 dynamics of (m_C, m_D, U_C, U_D, z, v), v(0) = v0, z(0) = 0,
//                 gas at the initial state; (F_gas + F_f) / M <= a_max at every node;
//                 v(T) = 0 (the body stopped), 0 <= z <= stroke_limit, v >= 0 (moving in);
//                 T free
// is solved by direct collocation (trapezoidal rule on N uniform intervals of [0, T]) with
// Ipopt (limited-memory Hessian). Every relay is one admissible u(t) (u in {0, 1}), so the
// optimum (up to the collocation error) is a lower bound on any relay's peak deceleration on
// that hardware; the ideal rectangular force v0^2 / (2 stroke_limit) bounds it from below.
// Assumptions: friction is +f_f throughout (the body moves in until it stops, v >= 0); the
// problem ends at the stop (what the gas gives back afterwards is not part of the bound); the
// right-hand side is core/model.h's, with the valve area scaled by u (the one right-hand side).
// The Jacobian is sparse (one 6 x 15 block per interval, one row per node for the
// deceleration) and computed by central differences per block; ValveCollocation exposes it so
// that a test can check it against differences of the whole constraint vector.
// Initial guess: the relay's own trajectory (the scenario simulated on the fast path) up to
// its stop, resampled at the nodes.
#pragma once

#include <string>
#include <vector>

#include "core/model.h"
#include "core/simulate.h"

namespace paa {

struct ValveBoundSettings {
  int intervals = 60;          // [-] N, collocation intervals
  double stroke_limit = 0.09;  // [m] z(T) and every z_k <= this
  int max_iterations = 1500;   // [-] Ipopt max_iter
  double tolerance = 1e-7;     // [-] Ipopt tol (scaled problem)
  int print_level = 0;         // [-] Ipopt print_level
};

struct ValveBoundResult {
  bool solved = false;           // Ipopt converged (Solve_Succeeded or Solved_To_Acceptable)
  std::string status;            // Ipopt's return status, or why no solve was attempted
  double peak_deceleration = 0;  // [m/s^2] a_max at the optimum
  double final_time = 0;         // [s] T
  double final_stroke = 0;       // [m] z(T)
  int iterations = 0;            // [-]
  std::vector<double> t, z, v, u, deceleration;  // [s], [m], [m/s], [-], [m/s^2] at nodes
  double guess_peak_deceleration = 0;            // [m/s^2] of the relay's initial guess
};

ValveBoundResult valve_control_bound(const Scenario& impact, const ValveBoundSettings& settings);

// The discretised problem in scaled variables (what Ipopt sees), for tests.
// Variable layout: node k (0..N) holds [m_C, m_D, U_C, U_D, z, v, u] at 7 k .. 7 k + 6, each
// divided by its scale; then T / T_ref and a_max / a_ref. Constraints: 6 N defects (scaled by
// the state scales), then N + 1 deceleration rows (F_gas + F_f) / (M a_ref) - a_max / a_ref.
class ValveCollocation {
 public:
  ValveCollocation(const Scenario& impact, const ValveBoundSettings& settings);

  int num_variables() const { return 7 * (N_ + 1) + 2; }
  int num_constraints() const { return 6 * N_ + N_ + 1; }
  int intervals() const { return N_; }
  void bounds(double* x_lower, double* x_upper, double* g_lower, double* g_upper) const;
  // The relay's trajectory as the initial point; false (with `why`) when it cannot be made.
  bool initial_guess(double* x, std::string* why) const;
  double objective(const double* x) const;
  void objective_gradient(const double* x, double* grad) const;
  // Returns false for a non-physical state (Ipopt shortens its step).
  bool constraints(const double* x, double* g) const;
  // Sparsity: row and column of every nonzero (fixed order), and their values at x.
  void jacobian_structure(std::vector<int>* rows, std::vector<int>* cols) const;
  bool jacobian_values(const double* x, double* values) const;

  // Unscaling helpers.
  double time_scale() const { return T_ref_; }          // [s]
  double deceleration_scale() const { return a_ref_; }  // [m/s^2]
  double state_scale(int i) const { return scale_[i]; }

 private:
  bool node_rhs(const double* xk, double* f) const;           // 6 unscaled derivatives
  bool node_deceleration(const double* xk, double* a) const;  // [m/s^2]
  bool defects(const double* xk, const double* xk1, double T_hat, double* d) const;

  Scenario scenario_;
  ValveBoundSettings settings_;
  int N_;
  double mass_;            // [kg]
  double v0_;              // [m/s]
  double T_ref_, a_ref_;   // [s], [m/s^2]
  double scale_[6];        // state scales
  double y0_[kMaxStates];  // initial state (unscaled, model layout)
  Model model_;            // the control enters as Mode::valve_opening per evaluation
};

}  // namespace paa
