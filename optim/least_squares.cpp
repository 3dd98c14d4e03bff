#include "optim/least_squares.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace paa {

namespace {

struct Evaluator {
  const ResidualBatch& batch;
  long count = 0;
  bool one(const Eigen::VectorXd& x, Eigen::VectorXd* r) {
    std::vector<Eigen::VectorXd> pts{x}, res;
    std::vector<bool> ok;
    batch(pts, &res, &ok);
    ++count;
    if (!ok[0]) return false;
    *r = std::move(res[0]);
    return r->allFinite();
  }
};

}  // namespace

LeastSquaresResult solve_least_squares(const ResidualBatch& residuals, Eigen::VectorXd x,
                                       const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                                       const Eigen::VectorXd& scale,
                                       const LeastSquaresOptions& opt) {
  const int n = static_cast<int>(x.size());
  LeastSquaresResult res;
  for (int i = 0; i < n; ++i) x[i] = std::clamp(x[i], lower[i], upper[i]);
  Evaluator ev{residuals};
  Eigen::VectorXd r;
  if (!ev.one(x, &r)) {
    res.x = x;
    res.evaluations = ev.count;
    res.status = LeastSquaresStatus::kFailedStart;
    return res;
  }
  double cost = r.squaredNorm();
  const long m = r.size();
  double lambda = opt.initial_lambda;
  Eigen::MatrixXd J(m, n);
  bool need_jacobian = true;
  res.status = LeastSquaresStatus::kMaxIterations;

  // Jacobian in scaled variables u = x / scale: column i is dr/du_i.
  auto jacobian = [&](const Eigen::VectorXd& xc, const Eigen::VectorXd& rc) {
    std::vector<Eigen::VectorXd> pts(n, xc), out;
    std::vector<double> step(n);
    for (int i = 0; i < n; ++i) {
      double h = opt.relative_step * scale[i];
      if (xc[i] + h > upper[i]) h = -h;  // backward difference at an upper bound
      pts[i][i] = xc[i] + h;
      step[i] = h;
    }
    std::vector<bool> ok;
    residuals(pts, &out, &ok);
    ev.count += n;
    for (int i = 0; i < n; ++i) {
      if (!ok[i] || out[i].size() != m || !out[i].allFinite()) {
        // Try the other side once; a column that fails both ways is zero (variable frozen).
        Eigen::VectorXd alt;
        Eigen::VectorXd xp = xc;
        xp[i] = std::clamp(xc[i] - step[i], lower[i], upper[i]);
        if (xp[i] != xc[i] && ev.one(xp, &alt) && alt.size() == m) {
          J.col(i) = (alt - rc) / ((xp[i] - xc[i]) / scale[i]);
        } else {
          J.col(i).setZero();
        }
        continue;
      }
      J.col(i) = (out[i] - rc) / (step[i] / scale[i]);
    }
  };

  int iter = 0;
  for (; iter < opt.max_iterations; ++iter) {
    if (need_jacobian) {
      jacobian(x, r);
      need_jacobian = false;
    }
    const Eigen::VectorXd g = J.transpose() * r;  // gradient of cost/2 in u
    // Active set: a variable on a bound whose descent direction (-g) points outward is held.
    std::vector<int> free;
    for (int i = 0; i < n; ++i) {
      const bool at_lo = x[i] <= lower[i] && g[i] > 0.0;
      const bool at_hi = x[i] >= upper[i] && g[i] < 0.0;
      if (!at_lo && !at_hi) free.push_back(i);
    }
    if (free.empty()) {
      res.status = LeastSquaresStatus::kConverged;
      break;
    }
    const int nf = static_cast<int>(free.size());
    Eigen::MatrixXd A(nf, nf);
    Eigen::VectorXd b(nf);
    const Eigen::MatrixXd JtJ = J.transpose() * J;
    for (int a = 0; a < nf; ++a) {
      b[a] = -g[free[a]];
      for (int c = 0; c < nf; ++c) A(a, c) = JtJ(free[a], free[c]);
    }
    Eigen::VectorXd diag = A.diagonal().cwiseMax(1e-12 * std::max(1.0, A.diagonal().maxCoeff()));
    Eigen::MatrixXd Ad = A;
    Ad.diagonal() += lambda * diag;
    const Eigen::VectorXd du = Ad.ldlt().solve(b);
    Eigen::VectorXd xt = x;
    double max_du = 0.0;
    for (int a = 0; a < nf; ++a) {
      const int i = free[a];
      xt[i] = std::clamp(x[i] + du[a] * scale[i], lower[i], upper[i]);
      max_du = std::max(max_du, std::abs(xt[i] - x[i]) / scale[i]);
    }
    if (max_du < opt.step_tolerance) {
      res.status = LeastSquaresStatus::kConverged;
      break;
    }
    Eigen::VectorXd rt;
    const bool ok = ev.one(xt, &rt) && rt.size() == m;
    const double ct = ok ? rt.squaredNorm() : std::numeric_limits<double>::infinity();
    if (ct < cost) {
      const double gain = (cost - ct) / std::max(cost, 1e-300);
      x = xt;
      r = rt;
      cost = ct;
      lambda = std::max(lambda / 3.0, 1e-9);
      need_jacobian = true;
      if (gain < opt.cost_tolerance) {
        res.status = LeastSquaresStatus::kConverged;
        ++iter;
        break;
      }
    } else {
      lambda *= 4.0;
      if (lambda > 1e10) {
        res.status = LeastSquaresStatus::kStalled;
        break;
      }
    }
  }
  if (need_jacobian && opt.covariance) jacobian(x, r);

  // Gauss-Newton covariance over the free variables (not on a bound).
  res.at_bound.assign(n, false);
  std::vector<int> free;
  for (int i = 0; i < n; ++i) {
    const bool bound = x[i] <= lower[i] || x[i] >= upper[i];
    res.at_bound[i] = bound;
    if (opt.covariance && !bound && J.col(i).squaredNorm() > 0.0) free.push_back(i);
  }
  res.covariance = Eigen::MatrixXd::Zero(n, n);
  res.sigma = Eigen::VectorXd::Zero(n);
  const long dof = std::max<long>(1, m - static_cast<long>(free.size()));
  const double sigma2 = cost / static_cast<double>(dof);
  if (!free.empty()) {
    const int nf = static_cast<int>(free.size());
    Eigen::MatrixXd Jf(m, nf);
    for (int a = 0; a < nf; ++a) Jf.col(a) = J.col(free[a]) / scale[free[a]];  // dr/dx
    const Eigen::MatrixXd cov =
        sigma2 * (Jf.transpose() * Jf).completeOrthogonalDecomposition().pseudoInverse();
    for (int a = 0; a < nf; ++a)
      for (int c = 0; c < nf; ++c) res.covariance(free[a], free[c]) = cov(a, c);
    for (int a = 0; a < nf; ++a) res.sigma[free[a]] = std::sqrt(std::max(0.0, cov(a, a)));
  }
  res.x = x;
  res.residual = r;
  res.cost = cost;
  res.iterations = iter;
  res.evaluations = ev.count;
  return res;
}

}  // namespace paa
