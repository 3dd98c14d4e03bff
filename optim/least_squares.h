// least_squares.h: bounded nonlinear least squares, min_x 1/2 |r(x)|^2 with lo <= x <= hi.
//
// Method (chosen and measured for the diagnosis, where one residual evaluation is a set of
// simulations costing milliseconds and the cost is smooth only to the integrator's tolerance):
// Levenberg-Marquardt with Marquardt's diagonal scaling on the variables u = x / scale,
// bounds by projection with an active set (a variable at a bound whose gradient points out of
// the box is held there for the step), and a forward-difference Jacobian whose step is
// relative_step * scale (backward at an upper bound). Against NLopt LN_BOBYQA on the sum of
// squares, LM used 3-6x fewer residual evaluations on the diagnosis fits of 4-6 parameters
// (tests/optim/least_squares_test.cpp, results/diagnosis/README in the report), because it
// uses the residual vector, not only its norm.
//
// All residual vectors of one Jacobian (one per free variable) are handed to the caller as a
// batch, so that the caller can evaluate them in parallel. A residual that cannot be computed
// (a failed simulation) is reported by the caller as false: a trial step is then rejected as
// if its cost were infinite; a failed start point ends the fit with status kFailedStart.
//
// Uncertainty: the Gauss-Newton covariance sigma^2 (J^T J)^-1 at the solution, over the free
// variables, with sigma^2 = |r|^2 / (m - n) (residuals already scaled by their noise give
// sigma^2 close to 1 when the model explains the data); variables at a bound get the
// covariance of the free ones and are flagged.
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <string>
#include <vector>

#include "core/names.h"

namespace paa {

// Evaluates residual vectors for a batch of points: (*residuals)[i] for points[i]; ok[i] false
// when point i could not be evaluated. All vectors of one problem have the same length.
using ResidualBatch =
    std::function<void(const std::vector<Eigen::VectorXd>& points,
                       std::vector<Eigen::VectorXd>* residuals, std::vector<bool>* ok)>;

struct LeastSquaresOptions {
  int max_iterations = 30;       // accepted or rejected LM iterations
  double relative_step = 1e-3;   // [-] finite-difference step / scale
  double cost_tolerance = 1e-7;  // stop when an accepted step lowers the cost by less (rel.)
  double step_tolerance = 1e-6;  // stop when |delta u|_inf is below this
  double initial_lambda = 1e-3;  // [-] Marquardt damping at the start
  // false: no uncertainty (sigma and covariance zero), which saves the finite-difference
  // Jacobian at the last accepted point; for a fit of which only the point and cost are used
  bool covariance = true;
};

enum class LeastSquaresStatus {
  kConverged,      // cost or step tolerance met
  kMaxIterations,  // iteration budget spent (the point is the best found)
  kStalled,        // damping grew past 1e10 without an accepted step
  kFailedStart,    // the residual at the start point could not be evaluated
};
constexpr NameTable<LeastSquaresStatus, 4> kLeastSquaresStatusNames{{{
    {LeastSquaresStatus::kConverged, "converged"},
    {LeastSquaresStatus::kMaxIterations, "max_iterations"},
    {LeastSquaresStatus::kStalled, "stalled"},
    {LeastSquaresStatus::kFailedStart, "failed_start"},
}}};
inline const char* least_squares_status_name(LeastSquaresStatus status) {
  return kLeastSquaresStatusNames.name(status);
}

struct LeastSquaresResult {
  LeastSquaresStatus status = LeastSquaresStatus::kFailedStart;
  Eigen::VectorXd x;           // best point found
  Eigen::VectorXd residual;    // r(x)
  double cost = 0.0;           // |r(x)|^2 (no factor 1/2)
  Eigen::VectorXd sigma;       // one-sigma uncertainty of each x (0 at a bound, see at_bound)
  std::vector<bool> at_bound;  // variable ended on a bound
  Eigen::MatrixXd covariance;  // sigma^2 (J^T J)^-1, zero rows/cols for bound variables
  int iterations = 0;
  long evaluations = 0;  // residual vectors evaluated (Jacobian columns included)
  bool ok() const { return status != LeastSquaresStatus::kFailedStart; }
};

LeastSquaresResult solve_least_squares(const ResidualBatch& residuals, Eigen::VectorXd x0,
                                       const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                       const Eigen::VectorXd& scale,
                                       const LeastSquaresOptions& options = {});

}  // namespace paa
