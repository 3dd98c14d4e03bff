// Tests of optim/least_squares.h: known minima, bounds, the Gauss-Newton covariance, a failed
// evaluation, and the evaluation count against NLopt LN_BOBYQA on the same sum of squares.
#include "optim/least_squares.h"

#include <gtest/gtest.h>
#include <nlopt.h>

#include <cmath>
#include <random>

namespace paa {
namespace {

// Wraps a single-point residual function as a batch.
ResidualBatch batch_of(std::function<bool(const Eigen::VectorXd&, Eigen::VectorXd*)> f) {
  return [f](const std::vector<Eigen::VectorXd>& pts, std::vector<Eigen::VectorXd>* res,
             std::vector<bool>* ok) {
    res->assign(pts.size(), Eigen::VectorXd());
    ok->assign(pts.size(), false);
    for (size_t i = 0; i < pts.size(); ++i) (*ok)[i] = f(pts[i], &(*res)[i]);
  };
}

// y = a exp(-b t) + c sampled with Gaussian noise of sigma 0.01.
struct ExpData {
  std::vector<double> t, y;
  double sigma = 0.01;
  ExpData() {
    std::mt19937_64 rng(3);
    std::normal_distribution<double> g(0.0, 1.0);
    for (int i = 0; i < 200; ++i) {
      t.push_back(i * 0.025);
      y.push_back(2.0 * std::exp(-1.3 * t.back()) + 0.5 + sigma * g(rng));
    }
  }
  bool residual(const Eigen::VectorXd& x, Eigen::VectorXd* r) const {
    r->resize(static_cast<long>(t.size()));
    for (size_t i = 0; i < t.size(); ++i)
      (*r)[static_cast<long>(i)] = (x[0] * std::exp(-x[1] * t[i]) + x[2] - y[i]) / sigma;
    return true;
  }
};

TEST(LeastSquares, FitsAnExponentialWithinItsUncertainty) {
  const ExpData d;
  long calls = 0;
  auto f = batch_of([&](const Eigen::VectorXd& x, Eigen::VectorXd* r) {
    ++calls;
    return d.residual(x, r);
  });
  const LeastSquaresResult res =
      solve_least_squares(f, Eigen::Vector3d(1.0, 0.5, 0.0), Eigen::Vector3d(0.0, 0.0, -5.0),
                          Eigen::Vector3d(10.0, 10.0, 5.0), Eigen::Vector3d(1.0, 1.0, 1.0));
  ASSERT_EQ(res.status, LeastSquaresStatus::kConverged);
  const Eigen::Vector3d truth(2.0, 1.3, 0.5);
  for (int i = 0; i < 3; ++i) {
    EXPECT_GT(res.sigma[i], 0.0);
    EXPECT_LT(std::abs(res.x[i] - truth[i]), 4.0 * res.sigma[i]) << i;  // 4 sigma
  }
  // Residuals scaled by the true noise: chi^2 / (m - n) near 1.
  EXPECT_NEAR(res.cost / (200 - 3), 1.0, 0.25);
  EXPECT_EQ(res.evaluations, calls);
}

TEST(LeastSquares, CovarianceOfALinearProblemIsExact) {
  // r = (A x - b) / s: the covariance is s^2 chi2/(m-n) (A^T A)^-1 in x, exactly.
  Eigen::MatrixXd A(4, 2);
  A << 1, 0, 1, 1, 1, 2, 1, 3;
  const Eigen::Vector4d b(1.0, 2.9, 5.2, 6.8);
  auto f = batch_of([&](const Eigen::VectorXd& x, Eigen::VectorXd* r) {
    *r = A * x - b;
    return true;
  });
  const LeastSquaresResult res =
      solve_least_squares(f, Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(-100.0, -100.0),
                          Eigen::Vector2d(100.0, 100.0), Eigen::Vector2d(1.0, 1.0));
  const Eigen::Vector2d xls = (A.transpose() * A).ldlt().solve(A.transpose() * b);
  EXPECT_NEAR(res.x[0], xls[0], 1e-6);
  EXPECT_NEAR(res.x[1], xls[1], 1e-6);
  const double s2 = (A * xls - b).squaredNorm() / 2.0;
  const Eigen::Matrix2d cov = s2 * (A.transpose() * A).inverse();
  EXPECT_NEAR(res.covariance(0, 0), cov(0, 0), 1e-6 * cov(0, 0));
  EXPECT_NEAR(res.covariance(0, 1), cov(0, 1), 1e-6 * std::abs(cov(0, 1)));
  EXPECT_NEAR(res.covariance(1, 1), cov(1, 1), 1e-6 * cov(1, 1));
}

TEST(LeastSquares, WithoutCovarianceTheSamePointForOneJacobianLess) {
  // covariance = false skips only the Jacobian at the last accepted point: the same path, point
  // and cost to the bit, n evaluations fewer where the fit ends on an accepted step, no
  // uncertainty; a zero-iteration solve from that point gives the full solve's covariance again
  // (how the diagnosis adds it to a candidate it names).
  const ExpData d;
  auto exp_fit =
      batch_of([&](const Eigen::VectorXd& x, Eigen::VectorXd* r) { return d.residual(x, r); });
  Eigen::MatrixXd A(4, 2);
  A << 1, 0, 1, 1, 1, 2, 1, 3;
  const Eigen::Vector4d b(1.0, 2.9, 5.2, 6.8);
  auto line_fit = batch_of([&](const Eigen::VectorXd& x, Eigen::VectorXd* r) {
    *r = A * x - b;
    return true;
  });
  struct Case {
    ResidualBatch f;
    Eigen::VectorXd x0, lo, hi;
  };
  const std::vector<Case> cases{{exp_fit, Eigen::Vector3d(1.0, 0.5, 0.0),
                                 Eigen::Vector3d(0.0, 0.0, -5.0), Eigen::Vector3d(10.0, 10.0, 5.0)},
                                {line_fit, Eigen::Vector2d(0.0, 0.0),
                                 Eigen::Vector2d(-100.0, -100.0), Eigen::Vector2d(100.0, 100.0)}};
  long saved = 0;
  for (const Case& c : cases) {
    const Eigen::VectorXd scale = Eigen::VectorXd::Ones(c.x0.size());
    const LeastSquaresResult full = solve_least_squares(c.f, c.x0, c.lo, c.hi, scale);
    LeastSquaresOptions opt;
    opt.covariance = false;
    const LeastSquaresResult bare = solve_least_squares(c.f, c.x0, c.lo, c.hi, scale, opt);
    ASSERT_EQ(full.status, LeastSquaresStatus::kConverged);
    EXPECT_EQ(bare.status, full.status);
    EXPECT_EQ(bare.x, full.x);
    EXPECT_EQ(bare.cost, full.cost);
    EXPECT_TRUE(bare.evaluations == full.evaluations ||
                bare.evaluations == full.evaluations - c.x0.size());
    saved += full.evaluations - bare.evaluations;
    EXPECT_EQ(bare.sigma.squaredNorm(), 0.0);
    LeastSquaresOptions none;
    none.max_iterations = 0;
    const LeastSquaresResult later = solve_least_squares(c.f, bare.x, c.lo, c.hi, scale, none);
    EXPECT_EQ(later.cost, full.cost);
    EXPECT_EQ(later.covariance, full.covariance);
  }
  EXPECT_GT(saved, 0);  // at least one of the two ends on an accepted step
}

TEST(LeastSquares, StopsOnAnActiveBound) {
  // Minimum at x = (3, -1) outside the box x1 >= 0: the solution is (3, 0), flagged at bound.
  auto f = batch_of([](const Eigen::VectorXd& x, Eigen::VectorXd* r) {
    *r = Eigen::Vector2d(x[0] - 3.0, 10.0 * (x[1] + 1.0));
    return true;
  });
  const LeastSquaresResult res =
      solve_least_squares(f, Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(-10.0, 0.0),
                          Eigen::Vector2d(10.0, 10.0), Eigen::Vector2d(1.0, 1.0));
  EXPECT_NEAR(res.x[0], 3.0, 1e-6);
  EXPECT_EQ(res.x[1], 0.0);
  EXPECT_FALSE(res.at_bound[0]);
  EXPECT_TRUE(res.at_bound[1]);
  EXPECT_EQ(res.sigma[1], 0.0);
}

TEST(LeastSquares, RejectsStepsIntoFailedEvaluations) {
  // Rosenbrock as residuals; evaluations with x0 > 1.5 "fail" (a simulation that broke).
  auto f = batch_of([](const Eigen::VectorXd& x, Eigen::VectorXd* r) {
    if (x[0] > 1.5) return false;
    *r = Eigen::Vector2d(10.0 * (x[1] - x[0] * x[0]), 1.0 - x[0]);
    return true;
  });
  LeastSquaresOptions o;
  o.max_iterations = 200;
  const LeastSquaresResult res =
      solve_least_squares(f, Eigen::Vector2d(-1.2, 1.0), Eigen::Vector2d(-5.0, -5.0),
                          Eigen::Vector2d(5.0, 5.0), Eigen::Vector2d(1.0, 1.0), o);
  EXPECT_NEAR(res.x[0], 1.0, 1e-4);
  EXPECT_NEAR(res.x[1], 1.0, 2e-4);
  // A start that cannot be evaluated is a status, not a throw.
  const LeastSquaresResult bad =
      solve_least_squares(f, Eigen::Vector2d(2.0, 1.0), Eigen::Vector2d(-5.0, -5.0),
                          Eigen::Vector2d(5.0, 5.0), Eigen::Vector2d(1.0, 1.0));
  EXPECT_EQ(bad.status, LeastSquaresStatus::kFailedStart);
}

TEST(LeastSquares, LevenbergMarquardtNeedsFewerEvaluationsThanBobyqa) {
  // The choice of least_squares.h, measured: the same bounded exponential fit, same start.
  const ExpData d;
  long lm_calls = 0;
  auto f = batch_of([&](const Eigen::VectorXd& x, Eigen::VectorXd* r) {
    ++lm_calls;
    return d.residual(x, r);
  });
  const LeastSquaresResult lm =
      solve_least_squares(f, Eigen::Vector3d(1.0, 0.5, 0.0), Eigen::Vector3d(0.0, 0.0, -5.0),
                          Eigen::Vector3d(10.0, 10.0, 5.0), Eigen::Vector3d(1.0, 1.0, 1.0));
  struct Ctx {
    const ExpData* d;
    long calls = 0;
  } ctx{&d};
  nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, 3);
  const double lo[3] = {0.0, 0.0, -5.0}, hi[3] = {10.0, 10.0, 5.0};
  nlopt_set_lower_bounds(opt, lo);
  nlopt_set_upper_bounds(opt, hi);
  nlopt_set_min_objective(
      opt,
      [](unsigned n, const double* x, double*, void* data) {
        Ctx* c = static_cast<Ctx*>(data);
        ++c->calls;
        Eigen::VectorXd r;
        c->d->residual(Eigen::Map<const Eigen::VectorXd>(x, n), &r);
        return r.squaredNorm();
      },
      &ctx);
  // BOBYQA stops when the cost is as low as LM's (to 1e-6 relative).
  nlopt_set_stopval(opt, lm.cost * (1.0 + 1e-6));
  nlopt_set_maxeval(opt, 20000);
  double x[3] = {1.0, 0.5, 0.0}, fmin = 0.0;
  nlopt_optimize(opt, x, &fmin);
  nlopt_destroy(opt);
  std::printf("evaluations to the same cost: LM %ld, BOBYQA %ld\n", lm_calls, ctx.calls);
  EXPECT_LT(lm_calls, ctx.calls);
}

}  // namespace
}  // namespace paa
