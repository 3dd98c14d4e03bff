#include "optim/global_sensitivity.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace paa {

UnitRandom::UnitRandom(uint64_t seed) : engine_(seed) {}

double UnitRandom::next() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

uint64_t UnitRandom::below(uint64_t n) {
  if (n == 0) throw std::logic_error("UnitRandom::below(0)");
  // Rejection sampling: no modulo bias, deterministic for a seed.
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t r;
  do r = engine_();
  while (r >= limit);
  return r % n;
}

namespace {
// Fisher-Yates with our own integer draw (std::shuffle is implementation-defined).
void shuffle(std::vector<int>& v, UnitRandom& rng) {
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.below(i)]);
}

// The q-quantile of v, linearly interpolated between order statistics.
double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}
}  // namespace

UnitDesign latin_hypercube(int n, int k, uint64_t seed) {
  if (n < 1 || k < 1) throw std::invalid_argument("latin_hypercube: n and k must be >= 1");
  UnitRandom rng(seed);
  UnitDesign d(n, std::vector<double>(k));
  std::vector<int> perm(n);
  for (int j = 0; j < k; ++j) {
    std::iota(perm.begin(), perm.end(), 0);
    shuffle(perm, rng);
    for (int i = 0; i < n; ++i) d[i][j] = (perm[i] + rng.next()) / n;
  }
  return d;
}

UnitDesign morris_design(int k, const MorrisOptions& o) {
  if (k < 1 || o.trajectories < 2 || o.levels < 2 || o.levels % 2 != 0) {
    throw std::invalid_argument("morris_design: need k >= 1, trajectories >= 2, even levels >= 2");
  }
  UnitRandom rng(o.seed);
  const int p = o.levels;
  const double delta = p / (2.0 * (p - 1));
  // Base values: grid levels l/(p-1) with l in [0, p/2) so that x + delta <= 1.
  UnitDesign d;
  d.reserve(static_cast<size_t>(o.trajectories) * (k + 1));
  std::vector<int> order(k);
  for (int t = 0; t < o.trajectories; ++t) {
    std::vector<double> x(k);
    for (int j = 0; j < k; ++j) x[j] = static_cast<double>(rng.below(p / 2)) / (p - 1);
    // Random direction per factor: start at the base (up) or at base + delta (down).
    std::vector<int> up(k);
    for (int j = 0; j < k; ++j) {
      up[j] = rng.below(2) == 0;
      if (!up[j]) x[j] += delta;
    }
    std::iota(order.begin(), order.end(), 0);
    shuffle(order, rng);
    d.push_back(x);
    for (int j : order) {
      x[j] += up[j] ? delta : -delta;
      d.push_back(x);
    }
  }
  return d;
}

MorrisIndices morris_indices(const UnitDesign& design, const std::vector<double>& y, int k,
                             const MorrisBootstrap& bootstrap) {
  if (design.size() != y.size() || design.size() % (k + 1) != 0) {
    throw std::invalid_argument("morris_indices: design and outputs do not match");
  }
  const size_t r = design.size() / (k + 1);
  // ee[t][j]: the elementary effect of factor j on trajectory t (each step moves one factor,
  // each factor once per trajectory).
  std::vector<std::vector<double>> ee(r, std::vector<double>(k, NAN));
  for (size_t t = 0; t < r; ++t) {
    for (int s = 0; s < k; ++s) {
      const auto& a = design[t * (k + 1) + s];
      const auto& b = design[t * (k + 1) + s + 1];
      int j = -1;
      for (int c = 0; c < k; ++c) {
        if (a[c] != b[c]) j = c;
      }
      if (j < 0) throw std::invalid_argument("morris_indices: a step changes no factor");
      ee[t][j] = (y[t * (k + 1) + s + 1] - y[t * (k + 1) + s]) / (b[j] - a[j]);
    }
  }
  for (const auto& e : ee) {
    for (double v : e) {
      if (std::isnan(v)) throw std::invalid_argument("morris_indices: a factor not moved");
    }
  }
  MorrisIndices m;
  const double n = static_cast<double>(r);
  for (int j = 0; j < k; ++j) {
    double mean = 0, mean_abs = 0;
    for (size_t t = 0; t < r; ++t) mean += ee[t][j], mean_abs += std::abs(ee[t][j]);
    mean /= n;
    mean_abs /= n;
    double ss = 0;
    for (size_t t = 0; t < r; ++t) ss += (ee[t][j] - mean) * (ee[t][j] - mean);
    m.mu.push_back(mean);
    m.mu_star.push_back(mean_abs);
    m.sigma.push_back(n > 1 ? std::sqrt(ss / (n - 1)) : 0.0);
  }
  if (bootstrap.resamples > 0) {
    UnitRandom rng(bootstrap.seed);
    std::vector<std::vector<double>> star(k, std::vector<double>(bootstrap.resamples));
    for (int b = 0; b < bootstrap.resamples; ++b) {
      std::vector<double> sum(k, 0.0);
      for (size_t i = 0; i < r; ++i) {
        const size_t t = rng.below(r);
        for (int j = 0; j < k; ++j) sum[j] += std::abs(ee[t][j]);
      }
      for (int j = 0; j < k; ++j) star[j][b] = sum[j] / n;
    }
    const double a = (1 - bootstrap.confidence) / 2;
    for (int j = 0; j < k; ++j) {
      m.mu_star_low.push_back(percentile(star[j], a));
      m.mu_star_high.push_back(percentile(star[j], 1 - a));
    }
  }
  return m;
}

UnitDesign saltelli_design(int k, const SaltelliOptions& o) {
  if (k < 1 || o.base_samples < 2) {
    throw std::invalid_argument("saltelli_design: need k >= 1 and base_samples >= 2");
  }
  const int n = o.base_samples;
  UnitRandom rng(o.seed);
  UnitDesign a(n, std::vector<double>(k)), b(n, std::vector<double>(k));
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < k; ++j) a[i][j] = rng.next();
    for (int j = 0; j < k; ++j) b[i][j] = rng.next();
  }
  UnitDesign d;
  d.reserve(static_cast<size_t>(n) * (k + 2));
  for (auto& row : a) d.push_back(row);
  for (auto& row : b) d.push_back(row);
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i < n; ++i) {
      std::vector<double> row = a[i];
      row[j] = b[i][j];
      d.push_back(std::move(row));
    }
  }
  return d;
}

namespace {
// Estimates on a list of row indices (the bootstrap resamples them).
void sobol_estimate(const std::vector<double>& y, int k, int n, const std::vector<int>& rows,
                    std::vector<double>* first, std::vector<double>* total, double* variance) {
  const double m = static_cast<double>(rows.size());
  double mean = 0;
  for (int i : rows) mean += y[i] + y[n + i];
  mean /= 2 * m;
  double var = 0;
  for (int i : rows) {
    var += (y[i] - mean) * (y[i] - mean) + (y[n + i] - mean) * (y[n + i] - mean);
  }
  var /= 2 * m - 1;
  first->assign(k, 0.0);
  total->assign(k, 0.0);
  for (int j = 0; j < k; ++j) {
    const double* fab = &y[static_cast<size_t>(n) * (2 + j)];
    double s1 = 0, st = 0;
    for (int i : rows) {
      // Saltelli 2010 with f_B centred on the sample mean: the same expectation (the mean of
      // f_ABi - f_A is zero), far less variance when |mean| >> std of the output.
      s1 += (y[n + i] - mean) * (fab[i] - y[i]);
      st += (y[i] - fab[i]) * (y[i] - fab[i]);  // Jansen 1999
    }
    (*first)[j] = var > 0 ? s1 / m / var : 0.0;
    (*total)[j] = var > 0 ? st / (2 * m) / var : 0.0;
  }
  *variance = var;
}

}  // namespace

SobolIndices sobol_indices(const std::vector<double>& y, int k, const SaltelliOptions& o) {
  const int n = o.base_samples;
  if (y.size() != static_cast<size_t>(n) * (k + 2)) {
    throw std::invalid_argument("sobol_indices: outputs do not match the Saltelli design");
  }
  SobolIndices s;
  std::vector<int> rows(n);
  std::iota(rows.begin(), rows.end(), 0);
  sobol_estimate(y, k, n, rows, &s.first, &s.total, &s.variance);
  s.first_low = s.first_high = s.first;
  s.total_low = s.total_high = s.total;
  if (o.bootstrap > 0) {
    // The bootstrap stream is seeded apart from the design's (seed + 1 would overlap nothing
    // anyway: mt19937_64 streams of different seeds are unrelated).
    UnitRandom rng(o.seed ^ 0x9E3779B97F4A7C15ull);
    std::vector<std::vector<double>> f(k), t(k);
    std::vector<double> fi, ti;
    double v;
    for (int b = 0; b < o.bootstrap; ++b) {
      for (int& r : rows) r = static_cast<int>(rng.below(n));
      sobol_estimate(y, k, n, rows, &fi, &ti, &v);
      for (int j = 0; j < k; ++j) f[j].push_back(fi[j]), t[j].push_back(ti[j]);
    }
    const double a = (1 - o.confidence) / 2;
    for (int j = 0; j < k; ++j) {
      s.first_low[j] = percentile(f[j], a);
      s.first_high[j] = percentile(f[j], 1 - a);
      s.total_low[j] = percentile(t[j], a);
      s.total_high[j] = percentile(t[j], 1 - a);
    }
  }
  return s;
}

}  // namespace paa
