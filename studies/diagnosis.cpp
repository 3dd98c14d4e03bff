#include "studies/diagnosis.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <filesystem>
#include <limits>
#include <memory>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <thread>

#include "core/check.h"
#include "core/effects.h"
#include "core/measurement.h"
#include "core/parallel.h"
#include "core/parameters.h"
#include "core/scenario.h"
#include "core/simulate.h"
#include "core/text.h"
#include "core/timer.h"
#include "optim/least_squares.h"

namespace paa {

// ------------------------------------------------------------------------------------------
// Noise and windows
// ------------------------------------------------------------------------------------------

double estimate_noise(const std::vector<double>& t, const std::vector<double>& x) {
  // 5 consecutive samples, local quadratic: measured on the proof recordings against 3-point
  // linear, 7-point quadratic, 9-point cubic and 7-point quartic stencils, the narrowest
  // quadratic is least inflated by the real fast content of F and p (relay switching) and of
  // the 100 Hz temperatures, and it is unbiased on white noise (leverage correction).
  constexpr int kHalf = 2;
  constexpr int kDegree = 2;
  const int n = static_cast<int>(x.size());
  if (n < 2 * kHalf + 1 || t.size() != x.size()) return 0.0;
  std::vector<double> scaled;
  scaled.reserve(n);
  using Mat = Eigen::Matrix<double, kDegree + 1, kDegree + 1>;
  using Vec = Eigen::Matrix<double, kDegree + 1, 1>;
  for (int i = kHalf; i < n - kHalf; ++i) {
    // Least-squares polynomial in s = (t - t_i) / span through the 5 samples; residual at i.
    const double span = std::max(t[i + kHalf] - t[i - kHalf], 1e-300);
    Mat A = Mat::Zero();
    Vec b = Vec::Zero();
    for (int j = i - kHalf; j <= i + kHalf; ++j) {
      const double s = (t[j] - t[i]) / span;
      Vec phi;
      double p = 1.0;
      for (int d = 0; d <= kDegree; ++d, p *= s) phi[d] = p;
      A += phi * phi.transpose();
      b += phi * x[j];
    }
    const Mat Ainv = A.inverse();
    const Vec coef = Ainv * b;
    const double leverage = Ainv(0, 0);  // phi(t_i) = (1, 0, ...): h_ii = (A^-1)_00
    if (!(leverage < 1.0)) continue;
    scaled.push_back((x[i] - coef[0]) / std::sqrt(1.0 - leverage));
  }
  if (scaled.empty()) return 0.0;
  for (double& v : scaled) v = std::abs(v);
  std::nth_element(scaled.begin(), scaled.begin() + scaled.size() / 2, scaled.end());
  return 1.4826 * scaled[scaled.size() / 2];  // MAD of a normal variable -> sigma
}

std::vector<double> smooth_quadratic(const std::vector<double>& t, const std::vector<double>& x,
                                     int points) {
  const int n = static_cast<int>(x.size());
  const int half = points / 2;
  if (half < 1 || n < 2 * half + 1) return x;
  std::vector<double> out(n);
  for (int i = 0; i < n; ++i) {
    const int a = std::clamp(i - half, 0, n - 2 * half - 1), b = a + 2 * half;
    const double span = std::max(t[b] - t[a], 1e-300);
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (int j = a; j <= b; ++j) {
      const double s = (t[j] - t[i]) / span;
      const Eigen::Vector3d phi(1.0, s, s * s);
      A += phi * phi.transpose();
      rhs += phi * x[j];
    }
    out[i] = A.ldlt().solve(rhs)[0];
  }
  return out;
}

namespace {

// Variance about zero of differences, with the largest 1 % left out (relay switching and
// sensor spikes are rare and large; trimming a normal sample's top 1 % of |x| scales its mean
// square by kTrim1, corrected here). Assumption: 1 % trimming keeps the efficiency of the mean
// square (a MAD-based variance measured 17 % high at rho 0.7 on 20000 samples: too noisy).
double trimmed_mean_square(std::vector<double> v) {
  if (v.size() < 8) return 0.0;
  for (double& x : v) x = x * x;
  const size_t keep = v.size() - v.size() / 100;
  std::nth_element(v.begin(), v.begin() + (keep - 1), v.end());
  double sum = 0.0;
  for (size_t i = 0; i < keep; ++i) sum += v[i];
  // E[x^2 | |x| < z sigma] / sigma^2 for a normal x, z = 2.5758 (the 99.5 % point):
  // 1 - 2 z phi(z) / 0.99 = 0.92476.
  constexpr double kTrim1 = 0.92476;
  return sum / static_cast<double>(keep) / kTrim1;
}

}  // namespace

double smoothed_noise_sd(const std::vector<double>& residual, int w) {
  const size_t n = residual.size();
  if (n < 16 || w < 1) return 0.0;
  std::vector<double> d1, d2;
  d1.reserve(n);
  d2.reserve(n);
  for (size_t i = 2; i < n; ++i) {
    d1.push_back(residual[i] - residual[i - 1]);
    d2.push_back(residual[i] - residual[i - 2]);
  }
  const double v1 = trimmed_mean_square(std::move(d1)), v2 = trimmed_mean_square(std::move(d2));
  if (!(v1 > 0.0)) return 0.0;
  const double rho = std::clamp(v2 / v1 - 1.0, 0.0, 0.95);  // 1 + rho = v2 / v1
  const double sigma2 = v1 / (2.0 * (1.0 - rho));
  // Variance of the mean of w consecutive AR(1) samples: sigma^2 / w * F_w.
  const double wd = static_cast<double>(w);
  const double f = (1.0 + rho) / (1.0 - rho) -
                   2.0 * rho * (1.0 - std::pow(rho, wd)) / (wd * (1.0 - rho) * (1.0 - rho));
  return std::sqrt(sigma2 * std::max(f, 1.0) / wd);
}

std::vector<MismatchWindow> find_windows(const std::vector<double>& t,
                                         const std::vector<double>& residual, double noise,
                                         const WindowOptions& opt) {
  std::vector<MismatchWindow> out;
  const int n = static_cast<int>(residual.size());
  const int w = std::max(1, opt.smoothing_points);
  if (n < w || noise <= 0.0) return out;
  // Centred moving average over w samples (truncated at the ends).
  std::vector<double> prefix(n + 1, 0.0);
  for (int i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + residual[i];
  std::vector<double> smooth(n);
  for (int i = 0; i < n; ++i) {
    const int a = std::max(0, i - w / 2), b = std::min(n, a + w);
    const int a2 = std::max(0, b - w);
    smooth[i] = (prefix[b] - prefix[a2]) / (b - a2);
  }
  // The smoothed residual's standard deviation where the model is right: noise / sqrt(w) for
  // white noise, more for coloured noise (a real stand's filters and drifts; the proof's AR(1)
  // noise). The noise's lag-1 correlation rho and its marginal sigma are read from the lag-1 and
  // lag-2 differences of the residual, which a slow mismatch (the structure looked for, at
  // least w samples long) hardly enters: for AR(1) noise var(r_i - r_i-1) = 2 sigma^2 (1 - rho),
  // var(r_i - r_i-2) = 2 sigma^2 (1 - rho^2) (robust variances: MAD). Assumption: the noise is
  // AR(1)-like at the smoothing's scale; the correction only ever raises the level (rho < 0 or
  // a sigma below `noise` count as white noise at `noise`).
  const double white = noise / std::sqrt(static_cast<double>(w));
  const double smoothed_sd = std::max(white, smoothed_noise_sd(residual, w));
  // A window starts where |smooth| exceeds `level` (white noise: the smoothed residual has
  // standard deviation noise / sqrt(w)), extends (hysteresis) while it stays above level / 2
  // with the same sign, and windows of one sign closer than w samples are merged. The search
  // for effects keeps the white-noise level (a coloured-noise level measured 7 of 20 right
  // names against 18 of 20 on results/diagnosis/fdr.md's sets); the verdict counts the colour
  // (MismatchWindow::size_in_smoothed_noise).
  const double level = opt.threshold * white;
  const double noise_equivalent = smoothed_sd * std::sqrt(static_cast<double>(w));
  struct Run {
    int a, b, sign;
  };
  std::vector<Run> runs;
  int i = 0;
  while (i < n) {
    if (std::abs(smooth[i]) <= level) {
      ++i;
      continue;
    }
    const int sign = smooth[i] > 0 ? 1 : -1;
    int a = i, b = i;
    while (a > 0 && sign * smooth[a - 1] > 0.5 * level) --a;
    while (b + 1 < n && sign * smooth[b + 1] > 0.5 * level) ++b;
    if (!runs.empty() && runs.back().sign == sign && a - runs.back().b <= w) {
      runs.back().b = std::max(runs.back().b, b);
    } else {
      runs.push_back({a, b, sign});
    }
    i = b + 1;
  }
  for (const Run& r : runs) {
    if (r.b - r.a + 1 < w) continue;  // structured: at least as long as the smoothing itself
    double peak = 0.0, energy = 0.0;
    for (int k = r.a; k <= r.b; ++k) {
      peak = std::max(peak, std::abs(smooth[k]));
      energy += (smooth[k] / noise) * (smooth[k] / noise);
    }
    MismatchWindow win;
    win.mismatch = energy;
    win.t_start = t[r.a];
    win.t_end = t[r.b];
    win.size = peak;
    win.size_in_noise = peak / noise;
    win.size_in_smoothed_noise = peak / noise_equivalent;
    out.push_back(win);
  }
  return out;
}

double chi_squared_tail(double dof, double x) {
  PAA_CHECK(dof > 0.0 && x >= 0.0, "chi_squared_tail: dof > 0 and x >= 0");
  const double a = 0.5 * dof, y = 0.5 * x;
  if (y == 0.0) return 1.0;
  const double log_front = a * std::log(y) - y - std::lgamma(a);
  constexpr double kEps = 1e-15;
  if (y < a + 1.0) {
    // P(a, y) = e^-y y^a / Gamma(a) sum y^n / (a (a+1) ... (a+n)).
    double term = 1.0 / a, sum = term;
    for (int n = 1; n < 1000 && std::abs(term) > kEps * std::abs(sum); ++n) {
      term *= y / (a + n);
      sum += term;
    }
    return std::clamp(1.0 - sum * std::exp(log_front), 0.0, 1.0);
  }
  // Q(a, y) by its continued fraction (modified Lentz).
  constexpr double kTiny = 1e-300;
  double b = y + 1.0 - a, c = 1.0 / kTiny, d = 1.0 / b, h = d;
  for (int n = 1; n < 1000; ++n) {
    const double an = -n * (n - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kEps) break;
  }
  return std::clamp(std::exp(log_front) * h, 0.0, 1.0);
}

double chi_squared_quantile(double dof, double p) {
  PAA_CHECK(dof > 0.0 && p > 0.0 && p < 1.0, "chi_squared_quantile: dof > 0, 0 < p < 1");
  double lo = 0.0, hi = std::max(1.0, dof);
  while (chi_squared_tail(dof, hi) > p) hi *= 2.0;
  while (hi - lo > 1e-10 * hi) {
    const double mid = 0.5 * (lo + hi);
    (chi_squared_tail(dof, mid) > p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ShortEvents short_events(const std::vector<ShortEventSeries>& series, int smoothing_points,
                         double alpha) {
  // The signature: per series, the runs of |after - before| > 1 shorter than the smoothing.
  std::vector<std::vector<char>> on(series.size());
  ShortEvents out;
  for (size_t k = 0; k < series.size(); ++k) {
    const ShortEventSeries& s = series[k];
    PAA_CHECK(s.after.size() == s.before.size(), "short_events: before and after of one length");
    const size_t n = s.before.size();
    on[k].assign(n, 0);
    for (size_t i = 0; i < n;) {
      if (!(std::abs(s.after[i] - s.before[i]) > 1.0)) {
        ++i;
        continue;
      }
      size_t e = i;
      while (e < n && std::abs(s.after[e] - s.before[e]) > 1.0) ++e;
      if (static_cast<long>(e - i) < smoothing_points) {
        std::fill(on[k].begin() + static_cast<long>(i), on[k].begin() + static_cast<long>(e), 1);
        ++out.runs;
      }
      i = e;
    }
  }
  // Each group's marginal noise from the candidate's residual off the signature.
  std::map<std::string, std::pair<double, long>> off;
  for (size_t k = 0; k < series.size(); ++k)
    for (size_t i = 0; i < on[k].size(); ++i)
      if (!on[k][i]) {
        off[series[k].group].first += series[k].after[i] * series[k].after[i];
        off[series[k].group].second += 1;
      }
  for (size_t k = 0; k < series.size(); ++k) {
    const auto it = off.find(series[k].group);
    const double marginal =
        it == off.end() || it->second.second == 0
            ? 1.0
            : std::max(1.0, it->second.first / static_cast<double>(it->second.second));
    for (size_t i = 0; i < on[k].size(); ++i) {
      if (!on[k][i]) continue;
      ++out.samples;
      out.before += series[k].before[i] * series[k].before[i] / marginal;
      out.after += series[k].after[i] * series[k].after[i] / marginal;
    }
  }
  if (out.samples > 0) out.level = chi_squared_quantile(static_cast<double>(out.samples), alpha);
  return out;
}

long short_mismatch_samples(const std::vector<ShortEventSeries>& series, double alpha) {
  std::map<std::string, std::vector<double>> magnitudes;
  long n = 0;
  for (const ShortEventSeries& s : series) {
    for (double r : s.before) magnitudes[s.group].push_back(std::abs(r));
    n += static_cast<long>(s.before.size());
  }
  if (n == 0) return 0;
  std::map<std::string, double> marginal;
  for (auto& [group, v] : magnitudes) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    marginal[group] = std::max(1.0, 1.4826 * v[v.size() / 2]);
  }
  // Two-sided: |r| / marginal beyond z with P(|Z| > z) = alpha / N, i.e. z^2 the chi^2(1)
  // quantile.
  const double z = std::sqrt(chi_squared_quantile(1.0, alpha / static_cast<double>(n)));
  long count = 0;
  for (const ShortEventSeries& s : series)
    for (double r : s.before) count += std::abs(r) / marginal[s.group] > z;
  return count;
}

// ------------------------------------------------------------------------------------------
// The effects and the parameters of a fit
// ------------------------------------------------------------------------------------------

namespace {
// The registry's effects (core/effects.h), stage 0 first (timing before gas physics).
std::vector<std::string> effects_in_order(bool with_withheld) {
  std::vector<std::string> v;
  for (int stage : {0, 1})
    for (const EffectSpec& e : kEffects)
      if (e.stage == stage && (with_withheld || !e.withheld)) v.emplace_back(e.id);
  return v;
}
}  // namespace

const std::vector<std::string>& effect_ids() {
  static const std::vector<std::string> ids = effects_in_order(false);
  return ids;
}

const std::vector<std::string>& all_effect_ids() {
  static const std::vector<std::string> ids = effects_in_order(true);
  return ids;
}

namespace {

// The piston_inertia effect's mass: its force comes from the recorded z (acceleration_at).
constexpr int kPistonMass = effect_parameter("piston_inertia.mass");

// One fitted parameter: a registry key (core/parameters.h) set on every recording's model or
// on one recording's only.
struct Param {
  std::string effect;  // "" for a nominal parameter
  std::string name;    // the report's name: RECORDINGS.md parameter name, or the nominal key's
  const ParameterSpec* spec;  // the registry entry it sets
  double lower, upper;        // bounds, SI
  double scale;               // typical size, SI (LM variable scaling and difference step)
  int recording = -1;         // per-recording parameter (initial temperatures), -1: all
  // An acquisition-domain parameter (core/effects.h EffectDomain::kAcquisition) of one
  // acquisition: the recordings it is set on (empty: see `recording`).
  std::vector<int> group = {};
  // The nominal parameter it is fitted over (EffectParameterSpec::fitted_over), or nullptr: the
  // fit variable is then the excess over that parameter's value at the same model point, and
  // the model gets that value plus it (set_value).
  const ParameterSpec* over = nullptr;
  bool acts_on(int k) const {
    if (!group.empty()) return std::find(group.begin(), group.end(), k) != group.end();
    return recording < 0 || recording == k;
  }
};

const ParameterSpec* registry_entry(const std::string& key) {
  const ParameterSpec* spec = find_parameter(key);
  PAA_CHECK(spec != nullptr, "diagnosis: a fitted key without a registry entry: " + key);
  return spec;
}

struct ChannelData {
  Quantity q;
  std::string name;
  std::vector<double> t, y;
  double noise = 1.0;
  // [same unit as y] the standard deviation of each sample's error, sqrt(noise^2 + (sigma_t
  // slope)^2) with the recording's timing noise sigma_t (Problem::refine_timing); empty: `noise`
  // for every sample.
  std::vector<double> sigma;
  double sd(size_t s) const { return sigma.empty() ? noise : sigma[s]; }
  // Force channel: the recorded z's acceleration at the samples [m/s^2] (local quadratic fit,
  // see acceleration_at), for the piston_inertia effect's m z''.
  std::vector<double> accel;
};

// z'' at each time of `at` from a least-squares quadratic through the `points` rows of the
// recorded z nearest to it. Assumed: the inertia force of piston_inertia is m times this
// estimate rather than the second derivative of the drive's spline, which follows the
// recording's noise (20 um at 1 kHz gives ~50 m/s^2 of noise there, against ~1.4 m/s^2 from
// an 11-row fit;
// the rows span DiagnosisOptions::drive_smoothing_span, at least 3).
std::vector<double> acceleration_at(const std::vector<double>& t, const std::vector<double>& z,
                                    const std::vector<double>& at, int points) {
  const int n = static_cast<int>(t.size());
  const int half = std::max(1, points / 2);
  std::vector<double> out(at.size(), 0.0);
  if (n < 2 * half + 1) return out;
  for (size_t k = 0; k < at.size(); ++k) {
    const int i = static_cast<int>(std::lower_bound(t.begin(), t.end(), at[k]) - t.begin());
    const int a = std::clamp(i - half, 0, n - 2 * half - 1), b = a + 2 * half;
    const double span = std::max(t[b] - t[a], 1e-300);
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    for (int j = a; j <= b; ++j) {
      const double s = (t[j] - at[k]) / span;
      const Eigen::Vector3d phi(1.0, s, s * s);
      A += phi * phi.transpose();
      rhs += phi * z[j];
    }
    out[k] = 2.0 * A.ldlt().solve(rhs)[2] / (span * span);
  }
  return out;
}

// The odd row count 2 round(span / 2h) + 1 of the rows `t` at their median period h: the
// drive's smoothing (DiagnosisOptions::drive_smoothing_span), 11 rows for 10 ms at 1 kHz, 1
// (raw z) at 50 Hz; 1 for fewer than 2 rows. Assumed: the recorded z's row period is regular
// enough that its median stands for it (a logger's jitter of a few per cent is).
int drive_smoothing_rows(const std::vector<double>& t, double span) {
  if (t.size() < 2 || !(span > 0.0)) return 1;
  std::vector<double> dt(t.size() - 1);
  for (size_t i = 0; i + 1 < t.size(); ++i) dt[i] = t[i + 1] - t[i];
  std::nth_element(dt.begin(), dt.begin() + static_cast<long>(dt.size() / 2), dt.end());
  const double h = dt[dt.size() / 2];
  if (!(h > 0.0)) return 1;
  // (smooth_quadratic and acceleration_at fall back themselves on a recording shorter than it)
  return static_cast<int>(2 * std::lround(0.5 * span / h) + 1);
}

struct Prepared {
  std::string file;
  Scenario scenario;
  std::vector<ChannelData> channels;
  double t0 = 0.0, t_end = 0.0;
  bool fit_temperature = false;
  std::vector<double> rz_t, zdot;  // smoothed speed at the rows, for phases
  std::vector<double> rz;          // [m] the recorded z at the rows (plots)
  double zdot_max = 0.0;           // max |zdot| (computed once: phase_label runs per window)
  Channel valve;                   // recorded command (may be empty)
  long samples = 0;
  double timing_noise = 0.0;  // [s] sigma_t of the sample times (Problem::refine_timing)
};

// The model a parameter vector describes: per recording, a Config of which only the device,
// the effects and the initial state are used (the drive is the recording's own).
struct ModelPoint {
  std::vector<Config> recordings;
};

// Sets parameter p at fit value v on config c: v itself, or for a parameter fitted over another
// (Param::over) that one's value in c plus v (the breakaway force f_f + excess).
void set_value(const Param& p, double v, Config* c) {
  p.spec->set(c, p.over ? p.over->get(*c) + v : v);
}

// Calls f(i) for the parameters in the order they are set on a model: every parameter without
// an `over` first, so that one fitted over a parameter of the same fit (friction, recalibrated
// jointly) is set over its new value.
template <class F>
void in_setting_order(const std::vector<Param>& params, F&& f) {
  for (const bool second : {false, true})
    for (size_t i = 0; i < params.size(); ++i)
      if ((params[i].over != nullptr) == second) f(i);
}

// The fit point x on the model (in_setting_order).
void apply(const std::vector<Param>& params, const Eigen::VectorXd& x, ModelPoint* m) {
  in_setting_order(params, [&](size_t i) {
    for (size_t k = 0; k < m->recordings.size(); ++k)
      if (params[i].acts_on(static_cast<int>(k)))
        set_value(params[i], x[static_cast<long>(i)], &m->recordings[k]);
  });
}

// The model's value of parameter i at fit point x (its fit variable, or for one fitted over
// another the sum, Param::over) and its one-sigma uncertainty from the fit's covariance
// (var a + var b + 2 cov(a, b) with the parameter it is fitted over when that is fitted too,
// else its own sigma). `sigma`, `covariance` may be empty (no uncertainty: 0).
struct ModelValue {
  double value = 0.0, sigma = 0.0;
};
ModelValue model_value(const std::vector<Param>& ps, const Eigen::VectorXd& x,
                       const Eigen::VectorXd& sigma, const Eigen::MatrixXd& covariance,
                       const ModelPoint& base, size_t i) {
  const long li = static_cast<long>(i);
  ModelValue out{x[li], sigma.size() > li ? sigma[li] : 0.0};
  const Param& p = ps[i];
  if (!p.over) return out;
  ModelPoint m = base;
  apply(ps, x, &m);
  int k = 0;
  while (k < static_cast<int>(m.recordings.size()) && !p.acts_on(k)) ++k;
  PAA_CHECK(k < static_cast<int>(m.recordings.size()), "a fitted parameter acts on a recording");
  out.value = p.spec->get(m.recordings[static_cast<size_t>(k)]);
  for (size_t j = 0; j < ps.size(); ++j) {
    const long lj = static_cast<long>(j);
    if (ps[j].spec != p.over || !ps[j].acts_on(k) || covariance.rows() <= std::max(li, lj))
      continue;
    const double var = covariance(li, li) + covariance(lj, lj) + 2.0 * covariance(li, lj);
    out.sigma = std::sqrt(std::max(var, 0.0));
  }
  return out;
}

struct Evaluation {
  bool ok = false;
  std::string failure;                          // why not ok: the simulation's status and message
  std::vector<std::vector<double>> prediction;  // per channel, at its sample times
  std::vector<int> valve;                       // simulated valve at the rows (phases)
};

// refine_timing's estimate: tau = sigma_t^2 [s^2] of recording `p` from the residual of `ev`
// (an evaluation without timing noise), and each channel's slope proxy y'_i in `slopes`.
// The variance model of the lag products, E q_i = a_c + tau y'_i^2, is fitted jointly for the
// channels' independent variances a_c and tau >= 0 by iteratively reweighted least squares
// (weights 1 / v_i^2, v_i = a_c + tau y'_i^2, q_i / v_i clipped to [-20, 20]; from a_c the
// median of the channel's q, tau = 0, to 1e-12 relative or 100 iterations): the estimate
// depends on the model and the recording only, not on the noise estimated before it, so that a
// replay of the final model (replay_recording) finds the diagnosis's final sigma_t again.
double timing_variance(const Prepared& p, const Evaluation& ev,
                       std::vector<std::vector<double>>* slopes) {
  constexpr double kClip = 20.0;
  const size_t nc = p.channels.size();
  std::vector<std::vector<double>> q(nc), u2(nc);
  slopes->assign(nc, {});
  for (size_t ci = 0; ci < nc; ++ci) {
    const ChannelData& ch = p.channels[ci];
    const std::vector<double>& m = ev.prediction[ci];
    const size_t n = ch.y.size();
    std::vector<double>& slope = (*slopes)[ci];
    slope.assign(n, 0.0);
    for (size_t s = 0; s < n; ++s) {
      if (s > 0 && ch.t[s] > ch.t[s - 1])
        slope[s] = std::abs(m[s] - m[s - 1]) / (ch.t[s] - ch.t[s - 1]);
      if (s + 1 < n && ch.t[s + 1] > ch.t[s])
        slope[s] = std::max(slope[s], std::abs(m[s + 1] - m[s]) / (ch.t[s + 1] - ch.t[s]));
    }
    for (size_t s = 1; s + 1 < n; ++s) {
      const double before = (m[s] - ch.y[s]) - (m[s - 1] - ch.y[s - 1]);
      const double after = (m[s + 1] - ch.y[s + 1]) - (m[s] - ch.y[s]);
      if (!std::isfinite(before * after)) continue;
      q[ci].push_back(-before * after);
      u2[ci].push_back(slope[s] * slope[s]);
    }
  }
  // Start: a_c the median of q (its mean where tau = 0 and q has no mismatch), tau = 0. a_c is
  // kept above 1e-6 of the channel's mean |q| (v_i > 0 on a plateau; a channel without any
  // difference, q = 0 throughout, is left out).
  std::vector<double> a(nc, 0.0), floor(nc, 0.0);
  for (size_t ci = 0; ci < nc; ++ci) {
    double scale = 0.0;
    for (double v : q[ci]) scale += std::abs(v);
    if (q[ci].empty() || !(scale > 0.0)) {
      q[ci].clear();
      u2[ci].clear();
      continue;
    }
    floor[ci] = 1e-6 * scale / static_cast<double>(q[ci].size());
    std::vector<double> sorted = q[ci];
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    a[ci] = std::max(sorted[sorted.size() / 2], floor[ci]);
  }
  double tau = 0.0;
  for (int it = 0; it < 100; ++it) {
    // Normal equations of min sum w_i (qc_i - a_c - tau u_i)^2: per channel the sums S, Su,
    // Suu, Sq, Suq; a_c eliminated channel by channel, then tau >= 0.
    double num = 0.0, den = 0.0;
    std::vector<double> sw(nc, 0.0), swu(nc, 0.0), swq(nc, 0.0);
    std::vector<std::vector<double>> qc(nc);
    for (size_t ci = 0; ci < nc; ++ci) {
      double suu = 0.0, suq = 0.0;
      qc[ci].resize(q[ci].size());
      for (size_t i = 0; i < q[ci].size(); ++i) {
        const double v = a[ci] + tau * u2[ci][i];
        const double w = 1.0 / (v * v);
        qc[ci][i] = v * std::clamp(q[ci][i] / v, -kClip, kClip);
        sw[ci] += w;
        swu[ci] += w * u2[ci][i];
        swq[ci] += w * qc[ci][i];
        suu += w * u2[ci][i] * u2[ci][i];
        suq += w * u2[ci][i] * qc[ci][i];
      }
      if (sw[ci] <= 0.0) continue;
      num += suq - swu[ci] * swq[ci] / sw[ci];
      den += suu - swu[ci] * swu[ci] / sw[ci];
    }
    const double next_tau = den > 0.0 ? std::max(num / den, 0.0) : 0.0;
    bool settled = std::abs(next_tau - tau) <= 1e-12 * std::max(next_tau, 1e-300);
    for (size_t ci = 0; ci < nc; ++ci) {
      if (sw[ci] <= 0.0) continue;
      const double next_a = std::max((swq[ci] - next_tau * swu[ci]) / sw[ci], floor[ci]);
      settled = settled && std::abs(next_a - a[ci]) <= 1e-12 * std::max(next_a, 1e-300);
      a[ci] = next_a;
    }
    tau = next_tau;
    if (settled) break;
  }
  return tau;
}

class Problem {
 public:
  Problem(const std::vector<Recording>& recs, const DiagnosisOptions& opt) : opt_(opt) {
    for (const Recording& r : recs) prepare(r);
    for (const Prepared& p : prep_) samples_ += p.samples;
    group_acquisitions(recs);
  }

  // The acquisitions of the set (issue 11 item 1): recordings whose toml names the same
  // [test] acquisition were made together and share one; any other recording has its own.
  struct Acquisition {
    std::string label;  // the toml's name, or the recording's file when it names none
    std::vector<int> members;
  };
  const std::vector<Acquisition>& acquisitions() const { return acquisitions_; }

  const std::vector<Prepared>& prepared() const { return prep_; }
  long samples() const { return samples_; }
  long simulations() const { return simulations_.load(); }
  int size() const { return static_cast<int>(prep_.size()); }
  bool has_temperature() const {
    for (const Prepared& p : prep_)
      for (const ChannelData& c : p.channels)
        if (c.q == Quantity::kTemperatureC || c.q == Quantity::kTemperatureD) return true;
    return false;
  }
  // A channel of the group is recorded (kAll: always).
  bool has_group(ChannelGroup g) const {
    if (g == ChannelGroup::kAll) return true;
    for (const Prepared& p : prep_)
      for (const ChannelData& c : p.channels)
        if (in_group(g, c.q)) return true;
    return false;
  }
  bool has_valve() const { return prep_.front().scenario.device.valve_area > 0.0; }

  // The nominal device of the first recording's toml for every recording (one device), each
  // recording's own initial state.
  ModelPoint nominal() const {
    ModelPoint m;
    for (const Prepared& p : prep_) {
      Config c;
      c.device = prep_.front().scenario.device;
      // A recording's toml has no effects (RECORDINGS.md); a replay's model (replay_recording)
      // brings its calibrated ones.
      c.effects = prep_.front().scenario.effects;
      c.initial = p.scenario.initial;
      m.recordings.push_back(c);
    }
    return m;
  }

  // One simulation of recording k at a model point; extra_times are also output (scans).
  Evaluation evaluate(int k, const ModelPoint& m, const std::vector<double>& extra_times = {},
                      std::vector<Sample>* dense = nullptr) const {
    ++simulations_;
    const Prepared& p = prep_[k];
    Scenario sc = p.scenario;
    const Config& mk = m.recordings[k];
    sc.device = mk.device;
    sc.effects = mk.effects;
    sc.effects.set(kPistonMass, 0.0);  // m z'' is added to the force below, from the recorded z
    sc.initial = mk.initial;
    // Every list is sorted: merged, not sorted (this runs at every evaluation).
    PAA_CHECK(std::is_sorted(extra_times.begin(), extra_times.end()), "sorted extra times");
    std::vector<double> times = merge_times({}, extra_times);  // without duplicates
    for (const ChannelData& c : p.channels) {
      times =
          merge_times(times, measurement_times(c.t, channel_delay(mk.effects, c.q), p.t0, p.t_end));
    }
    // Timing noise (refine_timing): each channel also at its rows shifted by -+ sqrt(3) sigma_t.
    const double shift = std::sqrt(3.0) * p.timing_noise;
    const auto shifted_rows = [&](const ChannelData& c, double by) {
      std::vector<double> out(c.t.size());
      for (size_t s = 0; s < c.t.size(); ++s) out[s] = std::clamp(c.t[s] + by, p.t0, p.t_end);
      return out;
    };
    if (shift > 0.0) {
      for (const ChannelData& c : p.channels)
        for (const double by : {-shift, shift})
          times =
              merge_times(times, measurement_times(shifted_rows(c, by),
                                                   channel_delay(mk.effects, c.q), p.t0, p.t_end));
    }
    times = merge_times(times, measurement_times(p.rz_t, 0.0, p.t0, p.t_end));
    while (!times.empty() && times.front() <= p.t0) times.erase(times.begin());
    SimulationOptions so;
    so.integrator = IntegratorKind::kFast;
    so.settings.rtol = opt_.rtol;
    if (opt_.max_steps > 0) so.settings.max_steps = opt_.max_steps;
    so.output_times = times;
    Trajectory traj;
    Evaluation ev;
    const SimulationResult res = simulate(sc, so, &traj);
    if (!res.ok()) {
      ev.failure = std::string(status_name(res.status)) + ": " + res.message;
      return ev;
    }
    if (traj.samples.size() != times.size() + 1) {
      ev.failure = fmt::format("the run gave {} samples at the {} measurement times",
                               traj.samples.size(), times.size() + 1);
      return ev;
    }
    ev.prediction.resize(p.channels.size());
    for (size_t c = 0; c < p.channels.size(); ++c) {
      ev.prediction[c] =
          measure_channel(traj.samples, p.channels[c].q, p.channels[c].t, mk.effects);
      if (shift > 0.0) {
        // What a sensor read at a time jittered by N(0, sigma_t^2) shows on average: 3-point
        // Gauss-Hermite, weights 2/3, 1/6, 1/6 at 0, -+ sqrt(3) sigma_t (exact for a signal
        // quadratic in time, E = y + sigma_t^2 y''/2; at a kink of slopes a -> b, as a relay stand
        // has at the ticks where the valve switches, 0.29 sigma_t (b - a) against the exact
        // 0.40 sigma_t (b - a): the mean shift a small channel_delay otherwise fits).
        const std::vector<double> early = measure_channel(
            traj.samples, p.channels[c].q, shifted_rows(p.channels[c], -shift), mk.effects);
        const std::vector<double> late = measure_channel(
            traj.samples, p.channels[c].q, shifted_rows(p.channels[c], shift), mk.effects);
        for (size_t s = 0; s < early.size(); ++s)
          ev.prediction[c][s] = (4.0 * ev.prediction[c][s] + early[s] + late[s]) / 6.0;
      }
      if (p.channels[c].q == Quantity::kForce && mk.effects[kPistonMass] != 0.0)
        for (size_t s = 0; s < ev.prediction[c].size(); ++s)
          ev.prediction[c][s] += mk.effects[kPistonMass] * p.channels[c].accel[s];
      for (double v : ev.prediction[c]) {
        if (!std::isfinite(v)) {
          ev.failure = "a non-finite model value in channel " + p.channels[c].name;
          return ev;
        }
      }
    }
    // The simulated valve at the rows (for phases when no valve channel was recorded).
    ev.valve.reserve(p.rz_t.size());
    size_t j = 0;
    for (double tr : p.rz_t) {
      while (j + 1 < traj.samples.size() && traj.samples[j + 1].t <= tr) ++j;
      ev.valve.push_back(traj.samples[j].valve);
    }
    if (dense) *dense = std::move(traj.samples);
    ev.ok = true;
    return ev;
  }

  // Step 2, refined (issue 11): each channel's noise re-estimated by the same estimator
  // (estimate_noise) on the residual of a model of the recordings, `evs` (model - measured), and
  // the smaller of the two estimates kept. The residual's local quadratic is the same linear
  // filter of the same noise samples as the raw channel's, so on a signal the model follows, and
  // on a smooth one, the two estimates are the same number (no bias on white noise); they differ
  // only by the fast content each leaves: the raw channel's real fast content (relay switching,
  // a 50 Hz stand's few samples per valve transient: 8-14x the true sigma on p_C) is what the
  // model reproduces (the recorded valve command replayed), and the model's smooth mismatch is
  // what the local quadratic removes. Where the model itself is wrong fast (a valve delay, a
  // channel delay), its residual may hold more fast content than the channel: hence the smaller.
  // Assumed: a failed evaluation leaves the recording's raw estimates.
  // Returns whether any channel's noise changed.
  bool refine_noise(const std::vector<Evaluation>& evs) {
    PAA_CHECK(evs.size() == prep_.size(), "one evaluation per recording");
    bool changed = false;
    for (size_t k = 0; k < prep_.size(); ++k) {
      if (!evs[k].ok) continue;
      for (size_t c = 0; c < prep_[k].channels.size(); ++c) {
        ChannelData& ch = prep_[k].channels[c];
        std::vector<double> r(ch.y.size());
        for (size_t s = 0; s < r.size(); ++s) r[s] = evs[k].prediction[c][s] - ch.y[s];
        const double from_residual = estimate_noise(ch.t, r);
        if (from_residual > 0.0 && from_residual < ch.noise) {
          ch.noise = from_residual;
          changed = true;
        }
      }
    }
    return changed;
  }

  // Step 2, timing (issue 11): errors in the time variable. A logger's sample times are off by
  // a random few per cent of a row (RECORDINGS.md: channels lag the displacement; the timing
  // belongs to the acquisition), so a sample of slope y' carries an error sigma_t y' besides the
  // sensor's noise: large where the signal is steep (valve transients on a 50 Hz stand), nil on
  // a plateau. Unmodelled, it is structure a small channel_delay fits (BIC gains of some 400 on
  // 50 Hz no-effect sets). One sigma_t per recording (one clock for its channels), estimated on
  // the residual r of `evs` (model - measured) pooled over the channels.
  //
  // Only error that is independent from sample to sample is counted (the model's mismatch is
  // not, and must not read as timing): the lag product q_i = -(r_{i+1} - r_i)(r_i - r_{i-1}) has
  // the mean v_i = a_c + sigma_t^2 y'_i^2 where r is independent error u_i of variance v_i
  // (E[(u_{i+1} - u_i)(u_i - u_{i-1})] = -E[u_i^2]), whatever the spacing of the rows; a
  // mismatch m adds -(m_{i+1} - m_i)(m_i - m_{i-1}), which is <= 0 wherever m is monotone over
  // the three samples (a delay, a leak, a mis-set parameter: each sample's neighbours lie on
  // either side of it), so that mismatch lowers the estimate instead of raising it; only a
  // mismatch that turns within one row (a spike) raises it. a_c (the channel's independent
  // variance) and tau = sigma_t^2 >= 0 are fitted together by timing_variance (weights of the
  // variance of q_i, about 5 v_i^2 for Gaussian u; q_i / v_i clipped to [-20, 20], 9 standard
  // deviations of q / v, so that one sample the model misses does not dominate). y'_i is the
  // model's slope at sample i, the larger one-sided difference (a sample beside a kink sees the
  // steeper side). `evs` must be evaluations without timing noise (clear_timing): sigma_t is
  // then a function of the model and the recordings alone. Assumed: the timing error is
  // independent from sample to sample (a constant offset is channel_delay, an effect the
  // diagnosis names) and shared by the channels of a recording.
  // Each sample's sigma becomes sqrt(noise^2 + (sigma_t y'_i)^2) (noise: the channel's robust
  // estimate of step 2), and evaluate() compares it with the model's mean over the jittered
  // time (its mean shift at a kink is what the variance alone leaves to a channel_delay).
  // Returns whether any changed.
  bool refine_timing(const std::vector<Evaluation>& evs) {
    PAA_CHECK(evs.size() == prep_.size(), "one evaluation per recording");
    bool changed = false;
    for (size_t k = 0; k < prep_.size(); ++k) {
      if (!evs[k].ok) continue;
      std::vector<std::vector<double>> slopes;
      const double tau = timing_variance(prep_[k], evs[k], &slopes);
      prep_[k].timing_noise = std::sqrt(tau);
      for (size_t ci = 0; ci < prep_[k].channels.size(); ++ci) {
        ChannelData& ch = prep_[k].channels[ci];
        if (tau <= 0.0) {
          // No timing noise: the channel keeps its (robust) noise alone.
          changed = changed || !ch.sigma.empty();
          ch.sigma.clear();
          continue;
        }
        ch.sigma.resize(ch.y.size());
        for (size_t s = 0; s < ch.y.size(); ++s)
          ch.sigma[s] = std::sqrt(ch.noise * ch.noise + tau * slopes[ci][s] * slopes[ci][s]);
        changed = true;
      }
    }
    return changed;
  }

  // No timing noise on any recording (the model predicted at the row times, every sample weighed
  // by its channel's noise): what refine_timing estimates from.
  void clear_timing() {
    for (Prepared& p : prep_) {
      p.timing_noise = 0.0;
      for (ChannelData& ch : p.channels) ch.sigma.clear();
    }
  }

  // Noise-scaled residuals of recording k (model - measured) / each sample's sigma.
  void scaled_residual(int k, const Evaluation& ev, Eigen::VectorXd* r) const {
    const Prepared& p = prep_[k];
    r->resize(p.samples);
    long i = 0;
    for (size_t c = 0; c < p.channels.size(); ++c)
      for (size_t s = 0; s < p.channels[c].t.size(); ++s)
        (*r)[i++] = (ev.prediction[c][s] - p.channels[c].y[s]) / p.channels[c].sd(s);
  }

  // Batch residuals over a subset of recordings, in parallel over (point, recording).
  //
  // A recording's residual depends only on the values of the parameters that act on it
  // (Param::acts_on) at the batch's one base model: a (point, recording) whose values of those
  // equal those of a pair evaluated before (in this call or in one of the batch's recent calls)
  // takes that residual instead of simulating again. The simulation is deterministic, so the
  // residual is the same to the bit; what it saves is every column of a finite-difference
  // Jacobian of a parameter that acts on other recordings only (a per-acquisition delay, the
  // initial temperatures of a recording), for which the recording's residual is the base
  // point's, evaluated just before. Assumed: the batch is called by one thread at a time (the
  // least-squares solver's; the simulations inside run in parallel).
  ResidualBatch batch(const std::vector<Param>& params, const ModelPoint& base,
                      const std::vector<int>& subset) const {
    auto memory = std::make_shared<BatchMemory>();
    memory->per_recording.resize(subset.size());
    return [this, params, base, subset, memory](const std::vector<Eigen::VectorXd>& pts,
                                                std::vector<Eigen::VectorXd>* res,
                                                std::vector<bool>* ok) {
      const int np = static_cast<int>(pts.size()), nr = static_cast<int>(subset.size());
      std::vector<Eigen::VectorXd> parts(np * nr);
      std::vector<char> good(np * nr, 0);
      // The key of each (point, recording); where it is known already, or a job of this call
      // with the same key (-1: none), else it is simulated.
      std::vector<std::vector<double>> keys(np * nr);
      std::vector<const BatchMemory::Entry*> known(np * nr, nullptr);
      std::vector<int> same_as(np * nr, -1);
      std::vector<int> todo;
      for (int ip = 0; ip < np; ++ip) {
        for (int ir = 0; ir < nr; ++ir) {
          const int job = ip * nr + ir;
          for (size_t i = 0; i < params.size(); ++i)
            if (params[i].acts_on(subset[ir])) keys[job].push_back(pts[ip][static_cast<long>(i)]);
          for (const BatchMemory::Entry& e : memory->per_recording[ir])
            if (e.key == keys[job]) known[job] = &e;
          if (known[job]) continue;
          for (int jp = 0; jp < ip && same_as[job] < 0; ++jp) {
            const int other = jp * nr + ir;
            if (!known[other] && same_as[other] < 0 && keys[other] == keys[job])
              same_as[job] = other;
          }
          if (same_as[job] < 0) todo.push_back(job);
        }
      }
      parallel_for(static_cast<long>(todo.size()), opt_.threads, [&](long t) {
        const int job = todo[static_cast<size_t>(t)];
        const int ip = job / nr, ir = job % nr;
        ModelPoint m = base;
        apply(params, pts[ip], &m);
        const Evaluation ev = evaluate(subset[ir], m);
        if (!ev.ok) return;
        scaled_residual(subset[ir], ev, &parts[job]);
        good[job] = 1;
      });
      for (int job = 0; job < np * nr; ++job) {
        if (known[job]) {
          parts[job] = known[job]->residual;
          good[job] = known[job]->ok;
        } else if (same_as[job] >= 0) {
          parts[job] = parts[same_as[job]];
          good[job] = good[same_as[job]];
        }
      }
      for (int job : todo) {
        std::deque<BatchMemory::Entry>& list = memory->per_recording[job % nr];
        list.push_front({keys[job], parts[job], good[job] != 0});
        if (list.size() > BatchMemory::kCapacity) list.pop_back();
      }
      res->assign(np, Eigen::VectorXd());
      ok->assign(np, true);
      for (int ip = 0; ip < np; ++ip) {
        long total = 0;
        for (int ir = 0; ir < nr; ++ir) {
          if (!good[ip * nr + ir]) (*ok)[ip] = false;
          total += parts[ip * nr + ir].size();
        }
        if (!(*ok)[ip]) continue;
        (*res)[ip].resize(total);
        long off = 0;
        for (int ir = 0; ir < nr; ++ir) {
          const Eigen::VectorXd& v = parts[ip * nr + ir];
          (*res)[ip].segment(off, v.size()) = v;
          off += v.size();
        }
      }
    };
  }

 private:
  // The residuals a batch evaluated last, per recording of its subset, newest first (batch()).
  struct BatchMemory {
    // Enough for the accepted point and a rejected trial after it (the solver evaluates its
    // point, then its Jacobian there).
    static constexpr size_t kCapacity = 2;
    struct Entry {
      std::vector<double> key;  // the values of the parameters that act on the recording
      Eigen::VectorXd residual;
      bool ok = false;
    };
    std::vector<std::deque<Entry>> per_recording;
  };

  void prepare(const Recording& r) {
    Prepared p;
    p.file = r.name + ".csv";
    p.scenario = make_scenario(r.config);
    if (r.has("valve")) {
      // Replay the controller's recorded command (zero-order hold, RECORDINGS.md).
      const Channel& v = r.channels.at("valve");
      ValveSchedule vs;
      vs.t = v.t;
      for (double c : v.value) vs.command.push_back(c > 0.5 ? 1 : 0);
      p.scenario.valve_replay = vs;
      p.valve = v;
    }
    // Assumed (DiagnosisOptions): the recorded z is smoothed before it drives the model, and
    // Coulomb friction is smoothed, since the noisy z's speed has a random sign at standstill.
    p.scenario.options.friction_smoothing_speed = opt_.friction_smoothing_speed;
    const int drive_rows = drive_smoothing_rows(r.t, opt_.drive_smoothing_span);
    if (drive_rows > 1) p.scenario.drive.table.z = smooth_quadratic(r.t, r.z, drive_rows);
    p.t0 = r.t.front();
    p.t_end = r.t.back();
    p.rz_t = r.t;
    p.rz = r.z;
    // Speed for phase labels: central difference over +-5 rows (noise of z averaged out).
    const size_t n = r.t.size();
    p.zdot.assign(n, 0.0);
    for (size_t i = 0; i < n; ++i) {
      const size_t a = i >= 5 ? i - 5 : 0, b = std::min(n - 1, i + 5);
      if (b > a) p.zdot[i] = (r.z[b] - r.z[a]) / (r.t[b] - r.t[a]);
      p.zdot_max = std::max(p.zdot_max, std::abs(p.zdot[i]));
    }
    bool has_t = false;
    for (const char* name : {"F", "p_C", "p_D", "T_C", "T_D"}) {
      if (!r.has(name)) continue;
      ChannelData c;
      c.q = *kQuantityNames.find(name);
      c.name = name;
      const Channel& ch = r.channels.at(name);
      // The first sample is the simulation's initial state, which the fit cannot move.
      for (size_t i = 0; i < ch.t.size(); ++i) {
        if (ch.t[i] < p.t0 || ch.t[i] > p.t_end) continue;
        c.t.push_back(ch.t[i]);
        c.y.push_back(ch.value[i]);
      }
      if (c.t.size() < 8) continue;
      if (c.q == Quantity::kForce) c.accel = acceleration_at(r.t, r.z, c.t, drive_rows);
      c.noise = estimate_noise(c.t, c.y);
      if (!(c.noise > 0.0)) {
        // A noiseless (or quantised to a constant) channel: assumed resolution 1e-6 of its
        // range so that the scaled residuals stay finite.
        const auto [lo, hi] = std::minmax_element(c.y.begin(), c.y.end());
        c.noise = std::max(1e-6 * (*hi - *lo), 1e-12);
      }
      if (c.q == Quantity::kTemperatureC || c.q == Quantity::kTemperatureD) has_t = true;
      p.samples += static_cast<long>(c.t.size());
      p.channels.push_back(std::move(c));
    }
    if (p.channels.empty())
      throw std::invalid_argument(r.csv_path + ": no measured channel (F, p_C, p_D, T_C, T_D)");
    // RECORDINGS.md: without a temperature channel the initial chamber temperatures are unknown.
    p.fit_temperature = !has_t;
    prep_.push_back(std::move(p));
  }

  void group_acquisitions(const std::vector<Recording>& recs) {
    for (size_t k = 0; k < recs.size(); ++k) {
      const std::string& name = recs[k].config.acquisition;
      auto same =
          std::find_if(acquisitions_.begin(), acquisitions_.end(),
                       [&](const Acquisition& a) { return !name.empty() && a.label == name; });
      if (same != acquisitions_.end()) {
        same->members.push_back(static_cast<int>(k));
      } else {
        acquisitions_.push_back({name.empty() ? prep_[k].file : name, {static_cast<int>(k)}});
      }
    }
  }

  const DiagnosisOptions& opt_;
  std::vector<Acquisition> acquisitions_;
  std::vector<Prepared> prep_;
  long samples_ = 0;
  mutable std::atomic<long> simulations_{0};
};

std::vector<Param> nominal_params(const Problem& pb) {
  const Device& d = pb.prepared().front().scenario.device;
  std::vector<Param> ps;
  // name: kDiagnosisNominals; recording: -1 for a device parameter, else it is "name:<file>".
  auto nominal = [&](const std::string& name, double lower, double upper, double scale,
                     int recording = -1) {
    const ParameterSpec* spec = &diagnosis_parameter("", name);
    const std::string shown = recording < 0 ? name : name + ":" + pb.prepared()[recording].file;
    ps.push_back({"", shown, spec, lower, upper, scale, recording});
  };
  // Bounds: physically plausible ranges around any device (assumed): alpha 0..500,
  // C_d 0.05..1, friction 0..20 times nominal + 200 N.
  nominal("heat_transfer_coefficient", 0.0, 500.0, std::max(5.0, d.heat_transfer_coefficient));
  if (pb.has_valve()) nominal("discharge_coefficient", 0.05, 1.0, 0.1);
  nominal("friction", 0.0, 20.0 * d.friction + 200.0, std::max(2.0, 0.5 * d.friction));
  for (int k = 0; k < pb.size(); ++k) {
    if (!pb.prepared()[k].fit_temperature) continue;
    const double Ta = d.ambient.temperature;
    nominal("temperature_C0", Ta - 60.0, Ta + 120.0, 5.0, k);
    nominal("temperature_D0", Ta - 60.0, Ta + 120.0, 5.0, k);
  }
  return ps;
}

// The parameters of an effect and a few starting sizes (each a vector over those params).
struct CandidateEffect {
  std::vector<Param> params;
  std::vector<std::vector<double>> starts;
  bool scan_delays = false;  // channel_delay: starts from a delay scan instead
};

// The fit of effect `id` on this set, from the registry (core/effects.h): its parameters whose
// channels the set records, their bounds and starting sizes relative to the nominal device and
// the shortest recording. False when it does not apply to the set (no valve, no channel).
bool candidate_effect(const std::string& id, const Problem& pb, CandidateEffect* out) {
  const int e = find_effect(id);
  if (e < 0) {
    throw std::invalid_argument("unknown effect id '" + id + "' (RECORDINGS.md effect table)");
  }
  const EffectSpec& effect = kEffects[e];
  if (effect.needs_valve && !pb.has_valve()) return false;
  const Device& d = pb.prepared().front().scenario.device;
  SizeReferences refs;
  refs.duration = 1e9;
  for (const Prepared& p : pb.prepared()) refs.duration = std::min(refs.duration, p.t_end - p.t0);
  refs.valve_area = std::max(d.valve_area, 1e-6);
  refs.volume_C0 = d.geometry.volume_C0;
  refs.volume_D0 = d.geometry.volume_D0;
  refs.friction = d.friction;
  const ParameterSpan span = effect_parameters(e);
  // A device effect has one value for the set; an acquisition effect one per acquisition
  // (named "<parameter>:<acquisition>" when the set has more than one).
  const bool per_acquisition =
      effect.domain == EffectDomain::kAcquisition && pb.acquisitions().size() > 1;
  std::vector<int> used;
  for (int i = span.first; i < span.first + span.count; ++i) {
    const EffectParameterSpec& ps = kEffectParameters[i];
    if (!pb.has_group(ps.group)) continue;
    const Param p{id,
                  ps.name,
                  registry_entry(fmt::format("effects.{}.{}", ps.effect, ps.name)),
                  fit_size(ps.lower, refs),
                  fit_size(ps.upper, refs),
                  fit_size(ps.scale, refs),
                  -1,
                  {},
                  ps.fitted_over ? registry_entry(ps.fitted_over) : nullptr};
    if (!per_acquisition) {
      used.push_back(i);
      out->params.push_back(p);
      continue;
    }
    for (const Problem::Acquisition& a : pb.acquisitions()) {
      used.push_back(i);
      out->params.push_back(p);
      out->params.back().name += ":" + a.label;
      out->params.back().group = a.members;
    }
  }
  out->scan_delays = effect.start_from_delay_scan;
  for (int k = 0; k < effect.starts; ++k) {
    std::vector<double> start;
    for (int i : used) start.push_back(fit_size(kEffectParameters[i].starts[k], refs));
    out->starts.push_back(start);
  }
  return !out->params.empty();
}

struct Fit {
  std::vector<Param> params;
  Eigen::VectorXd x, sigma;
  Eigen::MatrixXd covariance;  // Gauss-Newton, zero rows/cols for bound variables
  double cost = std::numeric_limits<double>::infinity();
  std::string status = "failed";
  bool ok = false;
  bool has_covariance = false;  // sigma and covariance computed (run_fit, with_covariance)
  double bic(long N) const {
    return cost + static_cast<double>(params.size()) * std::log(static_cast<double>(N));
  }
  double aic() const { return cost + 2.0 * static_cast<double>(params.size()); }
};

std::vector<int> all_recordings(const Problem& pb) {
  std::vector<int> v(pb.size());
  std::iota(v.begin(), v.end(), 0);
  return v;
}

Eigen::VectorXd vec(const std::vector<Param>& ps, double Param::*field) {
  Eigen::VectorXd v(static_cast<long>(ps.size()));
  for (size_t i = 0; i < ps.size(); ++i) v[static_cast<long>(i)] = ps[i].*field;
  return v;
}

// The fit of `params` from x0 over a subset; with its uncertainty unless `covariance` is false
// (a fit of which only the point and the cost are used: a candidate until it is named
// (with_covariance), a held-out fit), which saves the Jacobian at its last point.
Fit run_fit(const Problem& pb, const ModelPoint& base, const std::vector<Param>& params,
            const Eigen::VectorXd& x0, const std::vector<int>& subset, int iterations,
            const DiagnosisOptions& opt, bool covariance = true) {
  Fit f;
  f.params = params;
  f.has_covariance = covariance;
  LeastSquaresOptions lo;
  lo.max_iterations = iterations;
  lo.relative_step = opt.relative_step;
  lo.covariance = covariance;
  const LeastSquaresResult r =
      solve_least_squares(pb.batch(params, base, subset), x0, vec(params, &Param::lower),
                          vec(params, &Param::upper), vec(params, &Param::scale), lo);
  f.status = least_squares_status_name(r.status);
  if (!r.ok()) return f;
  f.ok = true;
  f.x = r.x;
  f.sigma = r.sigma;
  f.covariance = r.covariance;
  f.cost = r.cost;
  return f;
}

// A fit of all recordings made without its uncertainty, given it: the Jacobian at its point (the
// same finite differences from the same residual as the fit's own last one would have been, so
// the same covariance to the bit).
void with_covariance(const Problem& pb, const ModelPoint& base, const DiagnosisOptions& opt,
                     Fit* f) {
  if (f->has_covariance || !f->ok) return;
  const Fit c = run_fit(pb, base, f->params, f->x, all_recordings(pb), 0, opt);
  PAA_CHECK(c.ok && c.cost == f->cost, "diagnosis: the covariance of a fit at a different point");
  f->sigma = c.sigma;
  f->covariance = c.covariance;
  f->has_covariance = true;
}

// Cost (chi^2) of each point over a subset, in one parallel batch (infinity when failed).
std::vector<double> costs(const Problem& pb, const ModelPoint& base,
                          const std::vector<Param>& params, const std::vector<Eigen::VectorXd>& pts,
                          const std::vector<int>& subset) {
  std::vector<Eigen::VectorXd> res;
  std::vector<bool> ok;
  pb.batch(params, base, subset)(pts, &res, &ok);
  std::vector<double> c(pts.size(), std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < pts.size(); ++i)
    if (ok[i]) c[i] = res[i].squaredNorm();
  return c;
}

// Per-channel RMSE over the set [channel unit] and the chi^2 of a model point.
std::map<std::string, double> rmse_of(const Problem& pb, const std::vector<Evaluation>& evs,
                                      double* chi2) {
  std::map<std::string, double> sum;
  std::map<std::string, long> count;
  double c2 = 0.0;
  for (int k = 0; k < pb.size(); ++k) {
    const Prepared& p = pb.prepared()[k];
    if (!evs[k].ok) continue;
    for (size_t c = 0; c < p.channels.size(); ++c) {
      const ChannelData& ch = p.channels[c];
      for (size_t s = 0; s < ch.t.size(); ++s) {
        const double e = evs[k].prediction[c][s] - ch.y[s];
        sum[ch.name] += e * e;
        count[ch.name] += 1;
        c2 += (e / ch.sd(s)) * (e / ch.sd(s));
      }
    }
  }
  if (chi2) *chi2 = c2;
  std::map<std::string, double> out;
  for (auto& [name, s] : sum) out[name] = std::sqrt(s / static_cast<double>(count[name]));
  return out;
}

std::vector<Evaluation> evaluate_all(const Problem& pb, const ModelPoint& m, int threads) {
  std::vector<Evaluation> evs(pb.size());
  parallel_for(pb.size(), threads, [&](int k) { evs[k] = pb.evaluate(k, m); });
  return evs;
}

std::string phase_label(const Prepared& p, const Evaluation& ev, double ta, double tb) {
  const auto& t = p.rz_t;
  const size_t a = static_cast<size_t>(std::lower_bound(t.begin(), t.end(), ta) - t.begin());
  size_t b = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), tb) - t.begin());
  if (b <= a) b = std::min(t.size(), a + 1);
  const double vmax = p.zdot_max;
  int open = 0, total = 0, pos = 0, neg = 0, still = 0;
  for (size_t i = a; i < b && i < t.size(); ++i) {
    int valve = 0;
    if (!p.valve.t.empty()) {
      valve = interpolate_linear(p.valve.t, p.valve.value, t[i]) > 0.5 ? 1 : 0;
    } else if (i < ev.valve.size()) {
      valve = ev.valve[i];
    }
    open += valve;
    ++total;
    const double v = p.zdot[i];
    if (std::abs(v) < 0.05 * vmax) {
      ++still;
    } else if (v > 0) {
      ++pos;
    } else {
      ++neg;
    }
  }
  std::string label;
  if (p.scenario.device.valve_area > 0.0) {
    if (open == 0)
      label = "valve closed";
    else if (open == total)
      label = "valve open";
    else
      label = 2 * open > total ? "valve mostly open" : "valve mostly closed";
    label += ", ";
  }
  // z increasing shrinks chamber C (V_C = V_C0 - A1 z): compression.
  if (still * 2 > total)
    label += "dwell";
  else if (pos > 0 && neg > 0)
    label += "reversal";
  else
    label += pos > 0 ? "compression" : "expansion";
  return label;
}

std::vector<MismatchWindow> windows_of(const Problem& pb, const std::vector<Evaluation>& evs,
                                       const WindowOptions& wo) {
  std::vector<MismatchWindow> all;
  for (int k = 0; k < pb.size(); ++k) {
    const Prepared& p = pb.prepared()[k];
    if (!evs[k].ok) continue;
    for (size_t c = 0; c < p.channels.size(); ++c) {
      const ChannelData& ch = p.channels[c];
      std::vector<double> r(ch.t.size());
      for (size_t s = 0; s < r.size(); ++s) r[s] = evs[k].prediction[c][s] - ch.y[s];
      for (MismatchWindow w : find_windows(ch.t, r, ch.noise, wo)) {
        w.recording = p.file;
        w.channel = ch.name;
        w.phase = phase_label(p, evs[k], w.t_start, w.t_end);
        all.push_back(w);
      }
    }
  }
  std::sort(all.begin(), all.end(), [](const MismatchWindow& a, const MismatchWindow& b) {
    return a.size_in_noise > b.size_in_noise;
  });
  return all;
}

// Starting delays from a scan of the calibrated model's dense trajectory: the measurement
// effects need no new simulation, only a shifted interpolation (grid step 0.5 ms).
std::vector<double> scan_delays(const Problem& pb, const ModelPoint& m,
                                const std::vector<Param>& delay_params, int threads) {
  std::vector<std::vector<Sample>> dense(pb.size());
  parallel_for(pb.size(), threads, [&](int k) {
    const Prepared& p = pb.prepared()[k];
    std::vector<double> grid;
    for (double t = p.t0 + 5e-4; t < p.t_end; t += 5e-4) grid.push_back(t);
    pb.evaluate(k, m, grid, &dense[k]);
  });
  // Each channel's lagged signal does not depend on the delay: made once, read at every delay.
  std::vector<std::vector<SensorSignal>> signals(pb.size());
  for (int k = 0; k < pb.size(); ++k) {
    if (dense[k].empty()) continue;
    for (const ChannelData& ch : pb.prepared()[k].channels)
      signals[k].push_back(sensor_signal(dense[k], ch.q, m.recordings[k].effects));
  }
  std::vector<double> out;
  for (const Param& dp : delay_params) {
    // The grid as the scan steps it (d += 0.5 ms, the same doubles), each delay's cost
    // computed on its own (in parallel, each sum in its fixed order), the first smallest kept.
    std::vector<double> grid;
    for (double d = 0.0; d <= dp.upper + 1e-12; d += 5e-4) grid.push_back(d);
    std::vector<double> grid_cost(grid.size(), 0.0);
    parallel_for(static_cast<long>(grid.size()), threads, [&](long g) {
      const double d = grid[static_cast<size_t>(g)];
      double cost = 0.0;
      for (int k = 0; k < pb.size(); ++k) {
        if (dense[k].empty() || !dp.acts_on(k)) continue;
        // Every time-shift parameter at d (the scan of one group reads only its channels).
        EffectValues e = m.recordings[k].effects;
        for (int i = 0; i < kEffectParameterCount; ++i)
          if (kEffects[find_effect(kEffectParameters[i].effect)].hook == EffectHook::kTimeShift)
            e.set(i, d);
        const ChannelGroup group = kEffectParameters[dp.spec->effect_parameter].group;
        const std::vector<ChannelData>& channels = pb.prepared()[k].channels;
        for (size_t c = 0; c < channels.size(); ++c) {
          const ChannelData& ch = channels[c];
          if (!in_group(group, ch.q)) continue;
          const std::vector<double> y = read_delayed(signals[k][c], ch.t, channel_delay(e, ch.q));
          for (size_t s = 0; s < y.size(); ++s) {
            const double r = (y[s] - ch.y[s]) / ch.sd(s);
            cost += r * r;
          }
        }
      }
      grid_cost[static_cast<size_t>(g)] = cost;
    });
    double best = 0.0, best_cost = std::numeric_limits<double>::infinity();
    for (size_t g = 0; g < grid.size(); ++g) {
      if (grid_cost[g] < best_cost) {
        best_cost = grid_cost[g];
        best = grid[g];
      }
    }
    out.push_back(best);
  }
  return out;
}

// Leave-one-out held-out cost (chi^2) of each recording j for a parameter set, warm-started
// from its full-set fit f (issue 11 item 1): the parameters that act on another recording (the
// device, and an acquisition shared with another recording) are fitted on the others; those
// that act on j alone (its own acquisition's channel delays and sensor lags, its initial
// temperatures without a temperature channel) are not determined by them and are then fitted
// on j alone with the rest held. Infinity where a fit or simulation failed.
std::vector<double> heldout_cost(const Problem& pb, const ModelPoint& nominal, const Fit& f,
                                 const DiagnosisOptions& opt) {
  std::vector<double> out(pb.size(), std::numeric_limits<double>::infinity());
  ModelPoint full = nominal;
  apply(f.params, f.x, &full);
  for (int j = 0; j < pb.size(); ++j) {
    std::vector<int> train;
    for (int k = 0; k < pb.size(); ++k)
      if (k != j) train.push_back(k);
    std::vector<Param> shared, own;
    std::vector<double> x_shared, x_own;
    for (size_t i = 0; i < f.params.size(); ++i) {
      bool elsewhere = false;
      for (int k : train) elsewhere = elsewhere || f.params[i].acts_on(k);
      (elsewhere ? shared : own).push_back(f.params[i]);
      (elsewhere ? x_shared : x_own).push_back(f.x[static_cast<long>(i)]);
    }
    auto as_vector = [](const std::vector<double>& v) {
      return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<long>(v.size())).eval();
    };
    ModelPoint m = full;
    if (!shared.empty()) {
      const Fit ft = run_fit(pb, full, shared, as_vector(x_shared), train,
                             opt.validation_iterations, opt, false);
      if (!ft.ok) continue;
      apply(shared, ft.x, &m);
    }
    if (!own.empty()) {
      // The fit on j alone ends with its cost at the point it returns: that is j's held-out
      // cost (the same simulation, not run again).
      const Fit fo =
          run_fit(pb, m, own, as_vector(x_own), {j}, opt.validation_iterations, opt, false);
      if (fo.ok) out[j] = fo.cost;
      continue;
    }
    out[j] = costs(pb, m, {}, {Eigen::VectorXd()}, {j})[0];
  }
  return out;
}

}  // namespace

// A number of a Markdown table (core/text.h table_number, `significant` figures); "-" for a
// value that is not finite (a failed candidate's cost).
std::string finite_cell(double v, int significant) {
  return std::isfinite(v) ? table_number(v, significant) : std::string("-");
}

namespace {

// Channel c of a recording as measured (the model columns left empty).
ChannelTrace measured_trace(const Prepared& p, size_t c) {
  ChannelTrace tr;
  tr.recording = p.file;
  tr.channel = p.channels[c].name;
  tr.noise = p.channels[c].noise;
  tr.t = p.channels[c].t;
  tr.measured = p.channels[c].y;
  return tr;
}

// A recording's z and valve command, and the valve of the model evaluated as `ev` (plots).
DriveTrace drive_trace(const Prepared& p, const Evaluation& ev) {
  DriveTrace d;
  d.recording = p.file;
  d.t = p.rz_t;
  d.z = p.rz;
  d.command_t = p.valve.t;
  d.command = p.valve.value;
  if (ev.ok) d.model_valve = ev.valve;
  return d;
}

// The values of effect fe->id in fit f, and per recording for a per-acquisition parameter.
// The model's values (model_value: the breakaway force itself, not its fitted excess).
void fill_values(const Problem& pb, const ModelPoint& nominal, const Fit& f, FittedEffect* fe) {
  fe->parameters.clear();
  fe->uncertainty.clear();
  fe->per_recording.clear();
  for (size_t i = 0; i < f.params.size(); ++i) {
    const Param& p = f.params[i];
    if (p.effect != fe->id) continue;
    const ModelValue v = model_value(f.params, f.x, f.sigma, f.covariance, nominal, i);
    fe->parameters[p.name] = v.value;
    fe->uncertainty[p.name] = v.sigma;
    const std::string base = p.name.substr(0, p.name.find(':'));
    for (int k : p.group) fe->per_recording[pb.prepared()[k].file][base] = v.value;
  }
}

// The calibrated model (issue 11 item 5): the set's nominal config (the first recording's toml;
// one device) with the final fit's values of every parameter that holds for the whole set: the
// nominal ones and the named device effects, and the acquisition effects when the set has one
// acquisition. Per-recording values (an acquisition of several, initial temperatures) stay in
// the report.
void set_calibrated_model(const Problem& pb, const Config& nominal, const Fit& f,
                          DiagnosisReport* rep) {
  Config c = nominal;
  c.effects = EffectValues{};
  c.acquisition.clear();
  c.note.clear();
  c.warnings.clear();
  in_setting_order(f.params, [&](size_t i) {
    const Param& p = f.params[i];
    if (p.recording < 0 && p.group.empty()) set_value(p, f.x[static_cast<long>(i)], &c);
  });
  rep->calibrated_model = c;
  rep->calibrated_from = pb.prepared().front().file;
  rep->single_acquisition = pb.acquisitions().size() == 1;
}

// The model's values of a fit point by the report's names (model_value).
std::map<std::string, double> named_values(const std::vector<Param>& ps, const Eigen::VectorXd& x,
                                           const ModelPoint& nominal) {
  std::map<std::string, double> out;
  for (size_t i = 0; i < ps.size(); ++i)
    out[ps[i].name] = model_value(ps, x, {}, {}, nominal, i).value;
  return out;
}

const char* effect_phrase(const std::string& id) {
  const int e = find_effect(id);
  if (e >= 0) return kEffects[e].phrase;
  return "?";
}

}  // namespace

const ParameterSpec& diagnosis_parameter(const std::string& effect, const std::string& name) {
  const std::string base = name.substr(0, name.find(':'));
  if (!effect.empty()) return *registry_entry(fmt::format("effects.{}.{}", effect, base));
  for (const NominalParameterName& n : kDiagnosisNominals)
    if (base == n.name) return *registry_entry(n.key);
  PAA_CHECK(false, "diagnosis: a nominal parameter without a registry key: " + name);
  return parameter_registry().front();  // not reached
}

std::string unit_of(const std::string& effect, const std::string& name) {
  return diagnosis_parameter(effect, name).unit;
}

namespace {

// ---- What the data cannot tell apart (issue 11 item 3) ----

std::vector<std::string> split_words(const char* text) {
  std::vector<std::string> out;
  std::string w;
  for (const char* c = text; *c; ++c) {
    if (*c == ' ') {
      if (!w.empty()) out.push_back(w);
      w.clear();
    } else {
      w += *c;
    }
  }
  if (!w.empty()) out.push_back(w);
  return out;
}

bool lists(const char* rivals, const std::string& id) {
  const std::vector<std::string> ws = split_words(rivals);
  return std::find(ws.begin(), ws.end(), id) != ws.end();
}

// The registry's rivals of effect `id`: those its entry lists, and the effects that list it.
std::vector<std::string> registry_rivals(const std::string& id) {
  std::vector<std::string> out = split_words(kEffects[find_effect(id)].rivals);
  for (const EffectSpec& e : kEffects)
    if (lists(e.rivals, id) && std::find(out.begin(), out.end(), e.id) == out.end())
      out.push_back(e.id);
  return out;
}

// The test that separates effect `id` from `rival`: the hint of whichever entry lists the
// other, else a generic sentence (a pair the data confounded that the registry did not foresee).
std::string separating_test(const std::string& id, const std::string& rival) {
  const EffectSpec& e = kEffects[find_effect(id)];
  if (lists(e.rivals, rival)) return e.separating_test;
  const int r = find_effect(rival);
  if (r >= 0 && lists(kEffects[r].rivals, id)) return kEffects[r].separating_test;
  return fmt::format(
      "a test program on which the two predict different signals (none is known to the "
      "registry for this pair: {} is separated by {})",
      id, e.separating_test);
}

// Share of the information on one fitted variable that the variables `rival` carry as well:
// R^2 = C_iR C_RR^-1 C_Ri / C_ii of the Gauss-Newton covariance C (the squared multiple
// correlation; the effect's variance with the rivals held fixed is (1 - R^2) C_ii). 0 when a
// variable sits at a bound (zero variance: no information to share).
double shared_information(const Eigen::MatrixXd& C, long i, const std::vector<long>& rival) {
  std::vector<long> r;
  for (long j : rival)
    if (C(j, j) > 0.0) r.push_back(j);
  if (!(C(i, i) > 0.0) || r.empty()) return 0.0;
  const long n = static_cast<long>(r.size());
  Eigen::MatrixXd Crr(n, n);
  Eigen::VectorXd cir(n);
  for (long a = 0; a < n; ++a) {
    cir[a] = C(i, r[a]);
    for (long b = 0; b < n; ++b) Crr(a, b) = C(r[a], r[b]);
  }
  const double explained = cir.dot(Crr.ldlt().solve(cir));
  return std::clamp(explained / C(i, i), 0.0, 1.0);
}

// Principle of the nominal-rival rule: the effect and the rival are confounded when at least
// 90 % of the information on the effect's size is shared with the rival (variance inflation
// factor 1 / (1 - R^2) >= 10, the usual threshold of serious collinearity): the effect's value
// then rests mostly on what a different nominal value could explain as well, and its own
// signature (what only it predicts) is a small part of the data, where model-form error of
// the stand weighs most.
constexpr double kConfoundedShare = 0.9;

// The verdict sentence, built from what was actually checked: the BIC test always; the held-out
// check per effect when it ran (else the reason nothing was validated); the confounds found.
std::string build_verdict(const DiagnosisReport& rep, const DiagnosisOptions& opt) {
  const double N = static_cast<double>(std::max(rep.samples, 1L));
  const std::string unvalidated =
      rep.not_validated_reason.empty()
          ? std::string()
          : "; nothing was validated on held-out data (" + rep.not_validated_reason + ")";
  auto remaining = [&] {
    return fmt::format(
        "{} structured mismatch windows remain unexplained (largest {:.3g} noise "
        "sigmas, {} of {} in {})",
        rep.remaining.size(), rep.remaining.front().size_in_noise, rep.remaining.front().channel,
        rep.remaining.front().recording, rep.remaining.front().phase);
  };
  if (rep.effects.empty()) {
    if (rep.unexplained)
      return fmt::format(
          "Unexplained: after recalibration {} and no candidate effect removes "
          "them significantly{}.",
          remaining(), unvalidated);
    std::string cal;
    for (const auto& [name, v] : rep.calibrated_parameters) {
      if (name.rfind("temperature_", 0) == 0) continue;
      if (!cal.empty()) cal += ", ";
      const std::string u = unit_of("", name);
      cal += fmt::format("{} = {:.3g}{}", name, v, u == "-" ? "" : " " + u);
    }
    // (Windows below unexplained_size may remain; they are listed in the report.)
    return fmt::format(
        "No missing effect: the baseline with its nominal parameters recalibrated ({}) leaves "
        "no structured mismatch above {} noise sigmas in the recordings (chi2/N = {:.3f} at the "
        "noise estimated from them){}.",
        cal, opt.windows.unexplained_size, rep.final_chi2 / N, unvalidated);
  }
  std::string what, confounds;
  int checked = 0;
  for (size_t i = 0; i < rep.effects.size(); ++i) {
    const FittedEffect& e = rep.effects[i];
    if (i) what += "; and ";
    what += fmt::format("{} ({}:", e.id, effect_phrase(e.id));
    bool first = true;
    for (const auto& [name, v] : e.parameters) {
      what += fmt::format("{} {} = {:.3g} +- {:.2g} {}", first ? "" : ",", name, v,
                          e.uncertainty.at(name), unit_of(e.id, name));
      first = false;
    }
    if (e.validated) {
      ++checked;
      what += fmt::format("; held out, it predicts the recordings left out better by {:.4g}",
                          e.heldout_gain);
    }
    what += ")";
    for (const Confound& c : e.confounded)
      if (!c.settled)
        confounds += fmt::format("; the data cannot tell {} from {} ({}): {} would separate them",
                                 e.id, c.rival, c.evidence, c.test);
  }
  const std::string checks = checked == static_cast<int>(rep.effects.size())
                                 ? std::string(" and it predicts held-out recordings better")
                             : checked > 0
                                 ? fmt::format(" ({} of them also on held-out recordings)", checked)
                                 : std::string();
  std::string changes;
  for (const auto& [ch, v] : rep.improvement)
    changes += fmt::format("{}{} {:.0f} %", changes.empty() ? "" : ", ", ch, 100.0 * v);
  return fmt::format(
      "Missing from the model: {}; named because it lowers the BIC by more than {}{}; with it "
      "the RMSE falls against the nominal baseline by {}{}{}{}.",
      what, opt.significance, checks, changes, rep.unexplained ? ", but " + remaining() : "",
      confounds, unvalidated);
}

}  // namespace

// ------------------------------------------------------------------------------------------
// The pipeline
// ------------------------------------------------------------------------------------------

std::vector<RecordingFiles> recording_inputs(const std::vector<Recording>& recordings) {
  std::vector<RecordingFiles> files;
  for (const Recording& r : recordings)
    files.push_back({r.csv_path.empty() ? r.name + ".csv" : r.csv_path, r.csv_hash,
                     r.toml_path.empty() ? r.name + ".toml" : r.toml_path, r.toml_hash});
  return files;
}

std::string recording_set_name(const std::vector<Recording>& recordings) {
  std::optional<std::string> folder;
  for (const Recording& r : recordings) {
    const std::string dir = std::filesystem::path(r.csv_path).parent_path().string();
    if (folder && *folder != dir) return "recording set";
    folder = dir;
  }
  return folder && !folder->empty() ? *folder : "recording set";
}

namespace {

// The diagnosis of one recording set (diagnose() in diagnosis.h), its steps as methods over the
// state they share: the problem, the report being filled, the current model and what is named.
class Diagnoser {
 public:
  // `recordings`, `opt` and `log_fn` are referenced, not copied: they outlive the Diagnoser.
  Diagnoser(const std::vector<Recording>& recordings, const DiagnosisOptions& opt,
            const std::function<void(const std::string&)>& log_fn)
      : recordings_(recordings),
        opt_(opt),
        log_fn_(log_fn),
        ids_(checked_candidates(recordings, opt)),
        pb_(recordings, opt),
        N_(pb_.samples()),
        everyone_(all_recordings(pb_)),
        nominal_(pb_.nominal()),
        can_validate_(opt.validate && pb_.size() >= 2),
        smallest_window_(opt.windows.unexplained_size * opt.windows.unexplained_size *
                         static_cast<double>(std::max(1, opt.windows.smoothing_points))),
        family_alpha_(std::min(0.5, std::exp(-0.5 * opt.significance))),
        candidate_alpha_(family_alpha_ /
                         static_cast<double>(
                             ids_.size() * static_cast<size_t>(std::max(0, opt.max_effects) + 1))) {
  }

  DiagnosisReport run() {
    baseline();
    recalibrate();
    report_baseline();
    current_windows_ = decisive_windows(current_);
    select_effects();
    eliminate_backward();
    // The named effects' sizes and uncertainties from the final joint fit.
    for (FittedEffect& fe : effects_) fill_values(pb_, nominal_, current_, &fe);
    for (FittedEffect& fe : effects_) find_confounds(fe);
    finish();
    return std::move(rep_);
  }

 private:
  // Located mismatch of a model: the decisive windows and their summed mismatch (squared
  // smoothed residual in noise units over their samples).
  struct Located {
    int windows = 0;
    double mismatch = 0.0;
  };
  // The model each named effect was added to, and the effects named before it (confounds).
  struct NamedOn {
    Fit base;
    std::vector<std::string> before;
  };

  // The candidate ids (all of the registry when the options name none), each checked; the
  // options' rules. Throws std::invalid_argument.
  static std::vector<std::string> checked_candidates(const std::vector<Recording>& recordings,
                                                     const DiagnosisOptions& opt) {
    if (recordings.empty()) throw std::invalid_argument("diagnose: the recording set is empty");
    if (!(opt.significance >= 0 && std::isfinite(opt.significance))) {
      throw std::invalid_argument(
          fmt::format("diagnose: significance = {}: must be a finite number >= 0 (BIC units)",
                      opt.significance));
    }
    if (opt.threads < 1) throw std::invalid_argument("diagnose: threads must be >= 1");
    std::vector<std::string> ids = opt.candidates.empty() ? effect_ids() : opt.candidates;
    for (const std::string& id : ids)
      if (std::find(all_effect_ids().begin(), all_effect_ids().end(), id) == all_effect_ids().end())
        throw std::invalid_argument("diagnose: unknown effect id '" + id +
                                    "' (RECORDINGS.md effect table)");
    return ids;
  }

  void log(const std::string& s) const {
    if (log_fn_) log_fn_(s);
  }

  // 1.-3. The set's description, the baseline (the nominal device of the toml) and its
  // mismatch windows.
  void baseline() {
    rep_.input = recording_set_name(recordings_);
    rep_.inputs = recording_inputs(recordings_);
    rep_.overrides = recordings_.front().config.overrides;
    for (const Recording& r : recordings_) {
      rep_.warnings.insert(rep_.warnings.end(), r.warnings.begin(), r.warnings.end());
      rep_.warnings.insert(rep_.warnings.end(), r.config.warnings.begin(), r.config.warnings.end());
    }
    rep_.samples = pb_.samples();
    for (const Problem::Acquisition& a : pb_.acquisitions())
      for (int k : a.members) rep_.acquisition[pb_.prepared()[k].file] = a.label;
    // 2. Baseline: the nominal device of the toml.
    base_ev_ = evaluate_all(pb_, nominal_, opt_.threads);
    for (size_t k = 0; k < base_ev_.size(); ++k) {
      if (!base_ev_[k].ok) {
        throw std::runtime_error(fmt::format(
            "diagnose: the baseline simulation of recording {} (its toml's nominal device) failed: "
            "{}",
            pb_.prepared()[k].file, base_ev_[k].failure));
      }
    }
    // The noise from the baseline's residual (Problem::refine_noise), before any fit weighs a
    // channel by it: the relay structure the replayed valve command reproduces is not noise.
    pb_.refine_noise(base_ev_);
  }

  // The baseline's figures, on the noise of the recalibrated model (after recalibrate()).
  void report_baseline() {
    for (const Prepared& p : pb_.prepared()) {
      rep_.recordings.push_back(p.file);
      for (const ChannelData& c : p.channels) rep_.noise[p.file][c.name] = c.noise;
    }
    rep_.baseline_rmse = rmse_of(pb_, base_ev_, &rep_.baseline_chi2);
    // 3. Mismatch windows of the baseline.
    rep_.mismatch = windows_of(pb_, base_ev_, opt_.windows);
    log(fmt::format("baseline chi2/N = {:.3g}, {} mismatch windows", rep_.baseline_chi2 / N_,
                    rep_.mismatch.size()));
  }

  // 4. Recalibration of the nominal parameters.
  void recalibrate() {
    nom_ = nominal_params(pb_);
    Eigen::VectorXd x0(static_cast<long>(nom_.size()));
    for (size_t i = 0; i < nom_.size(); ++i) {
      const int k = std::max(nom_[i].recording, 0);
      const double v = nom_[i].spec->get(nominal_.recordings[static_cast<size_t>(k)]);
      x0[static_cast<long>(i)] = v;
    }
    rep_.time_split["baseline"] = clock_.seconds();
    const Stopwatch recalibration;
    current_ = run_fit(pb_, nominal_, nom_, x0, everyone_, opt_.max_iterations, opt_);
    if (!current_.ok) throw std::runtime_error("diagnose: the recalibration could not start");
    {
      ModelPoint m = nominal_;
      apply(current_.params, current_.x, &m);
      std::vector<Evaluation> evs = evaluate_all(pb_, m, opt_.threads);
      // The noise once more from the recalibrated model's residual: a mis-set nominal parameter
      // changes the valve transients of a relay stand (alpha 25 against 20 left 1.5-2.5 x the
      // sigma in the baseline's residual of ten 50 Hz cycles). The weights changed, so the fit is
      // run again from where it stopped; every figure from here on is on this noise.
      // Then the timing noise on the same residual (Problem::refine_timing), on that noise.
      const bool noise_changed = pb_.refine_noise(evs);
      const bool timing_changed = pb_.refine_timing(evs);
      if (noise_changed || timing_changed) {
        current_ = run_fit(pb_, nominal_, nom_, current_.x, everyone_, opt_.max_iterations, opt_);
        if (!current_.ok) throw std::runtime_error("diagnose: the recalibration could not restart");
        apply(current_.params, current_.x, &m);
        evs = evaluate_all(pb_, m, opt_.threads);
      }
      rep_.time_split["recalibration"] = recalibration.seconds();
      rep_.calibrated_rmse = rmse_of(pb_, evs, &rep_.calibrated_chi2);
      for (size_t i = 0; i < nom_.size(); ++i) {
        rep_.calibrated_parameters[nom_[i].name] = current_.x[static_cast<long>(i)];
        rep_.calibrated_uncertainty[nom_[i].name] = current_.sigma[static_cast<long>(i)];
      }
    }
    log(fmt::format("calibrated chi2/N = {:.4g} ({})", current_.cost / N_, current_.status));
  }

  std::vector<double> heldout_costs(const Fit& f) {
    const Stopwatch sw;
    std::vector<double> h = heldout_cost(pb_, nominal_, f, opt_);
    rep_.time_split["validation"] += sw.seconds();
    return h;
  }

  std::optional<Fit> try_candidate_untimed(const std::string& id, const Fit& on) {
    CandidateEffect spec;
    if (!candidate_effect(id, pb_, &spec)) return std::nullopt;
    std::vector<Param> params = on.params;
    params.insert(params.end(), spec.params.begin(), spec.params.end());
    const long n0 = on.x.size(), ne = static_cast<long>(spec.params.size());
    std::vector<Eigen::VectorXd> starts;
    if (spec.scan_delays) {
      ModelPoint m = nominal_;
      apply(on.params, on.x, &m);
      const std::vector<double> d = scan_delays(pb_, m, spec.params, opt_.threads);
      Eigen::VectorXd s(n0 + ne);
      s << on.x, Eigen::Map<const Eigen::VectorXd>(d.data(), ne);
      starts.push_back(s);
    } else {
      for (const auto& st : spec.starts) {
        Eigen::VectorXd s(n0 + ne);
        s << on.x, Eigen::Map<const Eigen::VectorXd>(st.data(), ne);
        starts.push_back(s);
      }
    }
    size_t best = 0;
    if (starts.size() > 1) {
      const std::vector<double> c = costs(pb_, nominal_, params, starts, everyone_);
      best = static_cast<size_t>(std::min_element(c.begin(), c.end()) - c.begin());
    }
    Fit f =
        run_fit(pb_, nominal_, params, starts[best], everyone_, opt_.max_iterations, opt_, false);
    if (!f.ok) return std::nullopt;
    return f;
  }

  std::optional<Fit> try_candidate(const std::string& id, const Fit& on) {
    const Stopwatch sw;
    std::optional<Fit> f = try_candidate_untimed(id, on);
    rep_.time_split["candidate fits"] += sw.seconds();
    return f;
  }

  // The candidate's score in the report; its index there.
  size_t record_candidate(const std::string& id, const Fit* f, const Fit& on) {
    CandidateScore cs;
    cs.id = id;
    cs.on_top_of = named_;
    if (f) {
      cs.status = f->status;
      cs.cost = f->cost;
      cs.bic = f->bic(N_);
      cs.aic = f->aic();
      cs.delta_bic = on.bic(N_) - cs.bic;
      cs.parameters = named_values(f->params, f->x, nominal_);
      ModelPoint m = nominal_;
      apply(f->params, f->x, &m);
      cs.rmse = rmse_of(pb_, evaluate_all(pb_, m, opt_.threads), nullptr);
    } else {
      cs.status = "failed";
    }
    rep_.candidates.push_back(cs);
    return rep_.candidates.size() - 1;
  }

  // Located mismatch (issue 11 item 2): the windows of a model that an engineer sees on the
  // plot, i.e. at least `unexplained_size` noise sigmas, the same rule that makes a final verdict
  // "unexplained"; and the short events a window cannot hold (short_events: shorter than the
  // smoothing, located on a candidate's own signature). A model that leaves neither is at the
  // noise level: nothing more is added (an effect could then only fit noise, its colour,
  // quantisation or the error of the noise estimate, which the BIC's white-noise chi^2 counts as
  // information). An effect is named only when it removes located mismatch (the practical
  // margin) besides lowering the BIC by `significance` (the statistical one) and the held-out
  // cost (the prediction). The practical margin: an effect must remove at least as much of it as
  // the smallest decisive window holds (unexplained_size^2 over smoothing_points samples), so
  // that a window splitting into parts does not count as progress and a shave off the noise does
  // not count as a finding; in windows, or in short events (there in the marginal noise, whose
  // chi^2 units are the larger ones on coloured noise: the stricter count).
  Located decisive_windows(const Fit& f) { return decisive_windows(evaluations_of(f)); }
  Located decisive_windows(const std::vector<Evaluation>& evs) {
    Located l;
    for (const MismatchWindow& w : windows_of(pb_, evs, opt_.windows)) {
      if (w.size_in_noise < opt_.windows.unexplained_size) continue;
      ++l.windows;
      l.mismatch += w.mismatch;
    }
    return l;
  }

  std::vector<Evaluation> evaluations_of(const Fit& f) const {
    ModelPoint m = nominal_;
    apply(f.params, f.x, &m);
    return evaluate_all(pb_, m, opt_.threads);
  }

  // The noise-scaled residuals of two models per recorded channel (ShortEventSeries), the
  // recordings where both ran; `after` empty (short_mismatch_samples) when `with` is.
  std::vector<ShortEventSeries> series_of(const std::vector<Evaluation>& before,
                                          const std::vector<Evaluation>* with) const {
    std::vector<ShortEventSeries> out;
    for (int k = 0; k < pb_.size(); ++k) {
      if (!before[k].ok || (with && !(*with)[k].ok)) continue;
      const Prepared& p = pb_.prepared()[k];
      for (size_t c = 0; c < p.channels.size(); ++c) {
        const ChannelData& ch = p.channels[c];
        ShortEventSeries s;
        s.group = ch.name;
        for (size_t i = 0; i < ch.y.size(); ++i) {
          s.before.push_back((before[k].prediction[c][i] - ch.y[i]) / ch.sd(i));
          if (with) s.after.push_back(((*with)[k].prediction[c][i] - ch.y[i]) / ch.sd(i));
        }
        out.push_back(std::move(s));
      }
    }
    return out;
  }

  // Short located mismatch (short_events) that `with` removes from `without`, logged.
  ShortEvents short_removed(const std::string& what, const std::vector<Evaluation>& without,
                            const std::vector<Evaluation>& with) {
    const ShortEvents se =
        short_events(series_of(without, &with), opt_.windows.smoothing_points, candidate_alpha_);
    log(
        fmt::format("  {}: short events: {} samples in {} runs, chi2 {:.4g} -> {:.4g} (noise level "
                    "{:.4g}){}",
                    what, se.samples, se.runs, se.before, se.after, se.level,
                    se.located(smallest_window_) ? ", located" : ""));
    return se;
  }

  // At the noise level (issue 11 item 2): no decisive window and no sample beyond the noise
  // at the set's multiplicity-safe level (short_mismatch_samples), the short mismatch a window
  // cannot hold (an effect of one or two samples at each event).
  bool at_noise_level() {
    if (current_windows_.windows > 0) return false;
    const long outlying =
        short_mismatch_samples(series_of(evaluations_of(current_), nullptr), family_alpha_);
    if (outlying > 0) {
      log(fmt::format("no decisive window, but {} samples beyond the noise: candidates are tried",
                      outlying));
      return false;
    }
    rep_.stopped_at_noise_level = true;
    log("the current model leaves no mismatch window above the noise: nothing more is tried");
    return true;
  }

  // Accepts a fit as a named effect when it passes the margins above and the held-out
  // recordings confirm it.
  bool validate_and_accept(const std::string& id, const Fit& f, size_t cand_index) {
    CandidateScore& cs = rep_.candidates[cand_index];
    if (cs.delta_bic <= opt_.significance) return false;
    const std::vector<Evaluation> with = evaluations_of(f);
    const Located after = decisive_windows(with);
    cs.windows_before = current_windows_.windows;
    cs.windows_after = after.windows;
    cs.located_before = current_windows_.mismatch;
    cs.located_after = after.mismatch;
    // Located in windows, or in short events on its own signature (short_events).
    if (current_windows_.mismatch - after.mismatch < smallest_window_) {
      const ShortEvents se = short_removed(id, evaluations_of(current_), with);
      cs.short_samples = se.samples;
      cs.short_before = se.before;
      cs.short_after = se.after;
      cs.short_level = se.level;
      if (!se.located(smallest_window_)) {
        log(
            fmt::format("  {}: removes too little located mismatch ({:.4g} -> {:.4g}, {} -> {} "
                        "windows; no short events located)",
                        id, current_windows_.mismatch, after.mismatch, current_windows_.windows,
                        after.windows));
        return false;
      }
    }
    if (can_validate_) {
      if (current_heldout_.empty()) current_heldout_ = heldout_costs(current_);
      const std::vector<double> h = heldout_costs(f);
      double gain = 0.0;
      bool any_worse = false;
      std::string per_recording;  // for the log: which held-out recording gains or loses
      for (int j = 0; j < pb_.size(); ++j) {
        const double g = current_heldout_[j] - h[j];
        per_recording += fmt::format("{}{} {:.4g}", j ? ", " : "", pb_.prepared()[j].file, g);
        if (!std::isfinite(g)) {
          any_worse = true;
          continue;
        }
        gain += g;
        // A held-out recording that the effect makes clearly worse vetoes it. "Clearly": by
        // more than the significance and by more than 5 % of that recording's cost (assumed:
        // an effect fitted on the other recordings may fit one test a few per cent worse where
        // its own estimate is poorer, e.g. z'' near a recording's ends, without being false).
        if (g < -std::max(opt_.significance, 0.05 * current_heldout_[j])) any_worse = true;
      }
      cs.heldout_gain = std::isfinite(gain) ? gain : 0.0;
      cs.validated = gain > opt_.significance && !any_worse;
      log(fmt::format("  {}: held-out gain {:.4g} ({}){}", id, gain, per_recording,
                      *cs.validated ? "" : " (rejected)"));
      if (!*cs.validated) return false;
      current_heldout_ = h;
    }
    FittedEffect fe;
    fe.id = id;
    fe.validated = cs.validated;
    fe.heldout_gain = cs.heldout_gain;
    named_on_[id] = {current_, named_};
    Fit named = f;
    with_covariance(pb_, nominal_, opt_, &named);
    fill_values(pb_, nominal_, named, &fe);
    fe.evidence = fmt::format(
        "BIC lower by {} than without it (chi2 {} -> {} over N = {}){}", finite_cell(cs.delta_bic),
        finite_cell(current_.cost), finite_cell(f.cost), N_,
        can_validate_ ? fmt::format("; held-out chi2 lower by {} over {} leave-one-out fits",
                                    finite_cell(cs.heldout_gain), pb_.size())
                      : std::string("; no held-out validation (one recording)"));
    effects_.push_back(fe);
    named_.push_back(id);
    current_ = named;
    current_windows_ = after;
    return true;
  }

  // 5a and 5b.
  void select_effects() {
    // 5a. Timing first: channel_delay.
    if (std::find(ids_.begin(), ids_.end(), "channel_delay") != ids_.end() && !at_noise_level()) {
      const Fit on = current_;
      const std::optional<Fit> f = try_candidate("channel_delay", on);
      const size_t ci = record_candidate("channel_delay", f ? &*f : nullptr, on);
      log(fmt::format("channel_delay: dBIC {:.4g}", rep_.candidates[ci].delta_bic));
      if (f) validate_and_accept("channel_delay", *f, ci);
    }
    // 5b. Greedy forward selection over the gas-physics effects.
    for (int round = 0; round < opt_.max_effects && !at_noise_level(); ++round) {
      const Fit on = current_;
      std::optional<Fit> best;
      std::string best_id;
      size_t best_index = 0;
      for (const std::string& id : ids_) {
        if (id == "channel_delay" || std::find(named_.begin(), named_.end(), id) != named_.end())
          continue;
        const std::optional<Fit> f = try_candidate(id, on);
        const size_t ci = record_candidate(id, f ? &*f : nullptr, on);
        log(fmt::format("round {} {}: dBIC {:.4g} ({})", round + 1, id,
                        rep_.candidates[ci].delta_bic, rep_.candidates[ci].status));
        if (f && (!best || f->bic(N_) < best->bic(N_))) {
          best = f;
          best_id = id;
          best_index = ci;
        }
      }
      if (!best || !validate_and_accept(best_id, *best, best_index)) break;
    }
  }

  void eliminate_backward() {
    // 5c. Backward elimination: an effect named early (channel_delay above all, which is tried
    // first) may only have stood in for one named later; refit without each named effect and
    // drop it when the BIC without it is not worse by more than `significance`, or when the
    // model without it leaves no more located mismatch than the model with it, short of the
    // smallest decisive window (issue 11): the practical margin an effect had to pass when it
    // was named, now against the final model. An early effect may have removed a shave of a
    // large window that the later one then explained: what is left of its BIC gain is fitting
    // what no window shows (coloured noise, a sub-sample timing error), not located mismatch.
    for (size_t e = 0; e < named_.size() && named_.size() > 1;) {
      const std::string id = named_[e];
      std::vector<Param> params;
      std::vector<double> xs;
      for (size_t i = 0; i < current_.params.size(); ++i) {
        if (current_.params[i].effect == id) continue;
        params.push_back(current_.params[i]);
        xs.push_back(current_.x[static_cast<long>(i)]);
      }
      // (its uncertainty is added only when it replaces the current model)
      Fit without =
          run_fit(pb_, nominal_, params, Eigen::Map<const Eigen::VectorXd>(xs.data(), xs.size()),
                  everyone_, opt_.max_iterations, opt_, false);
      const double worse = without.ok ? without.bic(N_) - current_.bic(N_) : 1e300;
      log(fmt::format("backward: without {} the BIC changes by {:.4g}", id, worse));
      std::optional<Located> left;  // the located mismatch without it (when the BIC keeps it)
      bool practical = false;
      if (without.ok && worse >= opt_.significance) {
        const std::vector<Evaluation> without_ev = evaluations_of(without);
        left = decisive_windows(without_ev);
        log(
            fmt::format("backward: without {} the located mismatch is {:.4g} ({} windows), with "
                        "it {:.4g} ({} windows)",
                        id, left->mismatch, left->windows, current_windows_.mismatch,
                        current_windows_.windows));
        // The practical margin in windows, or in short events on its signature.
        practical = left->mismatch - current_windows_.mismatch >= smallest_window_ ||
                    short_removed("backward: " + id, without_ev, evaluations_of(current_))
                        .located(smallest_window_);
      }
      if (without.ok && (worse < opt_.significance || !practical)) {
        current_windows_ = left ? *left : decisive_windows(without);
        with_covariance(pb_, nominal_, opt_, &without);
        current_ = without;
        effects_.erase(effects_.begin() + static_cast<long>(e));
        named_.erase(named_.begin() + static_cast<long>(e));
        current_heldout_.clear();
        e = 0;
        continue;
      }
      ++e;
    }
  }

  // 5d. What the data cannot tell apart (issue 11 item 3): the named effect against its
  // registry rivals and against the other candidates tried on the same model.
  void find_confounds(FittedEffect& fe) {
    const NamedOn& on = named_on_.at(fe.id);
    auto score_of = [&](const std::string& id) -> const CandidateScore* {
      for (const CandidateScore& c : rep_.candidates)
        if (c.id == id && c.on_top_of == on.before && c.status != "failed") return &c;
      return nullptr;
    };
    const CandidateScore* mine = score_of(fe.id);
    if (!mine) return;
    auto add = [&](const std::string& rival, std::string evidence, bool settled) {
      for (const Confound& c : fe.confounded)
        if (c.rival == rival) return;
      fe.confounded.push_back({rival, std::move(evidence), separating_test(fe.id, rival), settled});
    };
    // An effect rival: it lowers the BIC of the same model by the naming margin too, and the
    // data prefer the named one by less than that margin (the same `significance` that names).
    auto compare = [&](const std::string& rival, double rival_bic) {
      const double gain = on.base.bic(N_) - rival_bic, lead = rival_bic - mine->bic;
      if (gain > opt_.significance && lead < opt_.significance)
        add(rival,
            fmt::format("on the same model {} lowers the BIC by {:.4g} and {} by {:.4g}: "
                        "the data prefer {} by {:.3g}, less than the naming margin {}",
                        fe.id, mine->delta_bic, rival, gain, fe.id, lead, opt_.significance),
            false);
    };
    for (const CandidateScore& c : rep_.candidates)
      if (c.id != fe.id && c.on_top_of == on.before && c.status != "failed" &&
          std::find(named_.begin(), named_.end(), c.id) == named_.end())
        compare(c.id, c.bic);
    for (const std::string& rival : registry_rivals(fe.id)) {
      if (find_effect(rival) >= 0) {
        if (score_of(rival) || std::find(named_.begin(), named_.end(), rival) != named_.end() ||
            std::find(ids_.begin(), ids_.end(), rival) == ids_.end())
          continue;
        const std::optional<Fit> f = try_candidate(rival, on.base);
        if (f) compare(rival, f->bic(N_));
        continue;
      }
      // A nominal parameter: fitted already, or freed now beside the final model's parameters
      // (per recording for an initial-state key; assumed range +-50 % of its toml value, enough
      // for a correlation that is evaluated at the optimum).
      const ParameterSpec* spec = registry_entry(rival);
      std::vector<Param> params = current_.params;
      std::vector<double> x(current_.x.data(), current_.x.data() + current_.x.size());
      std::vector<long> rival_index;
      for (size_t i = 0; i < params.size(); ++i)
        if (params[i].spec == spec) rival_index.push_back(static_cast<long>(i));
      Fit joint = current_;
      if (rival_index.empty()) {
        const bool per_recording = rival.rfind("initial.", 0) == 0;
        for (int k = 0; k < (per_recording ? pb_.size() : 1); ++k) {
          const double v = spec->get(nominal_.recordings[static_cast<size_t>(k)]);
          rival_index.push_back(static_cast<long>(params.size()));
          params.push_back({"", spec->name() + (per_recording ? ":" + pb_.prepared()[k].file : ""),
                            spec, 0.5 * v, 1.5 * v, std::max(0.01 * std::abs(v), 1e-12),
                            per_recording ? k : -1});
          x.push_back(v);
        }
        joint =
            run_fit(pb_, nominal_, params, Eigen::Map<const Eigen::VectorXd>(x.data(), x.size()),
                    everyone_, opt_.max_iterations, opt_);
        if (!joint.ok) continue;
      }
      double share = 0.0;
      std::string which;
      for (size_t i = 0; i < joint.params.size(); ++i) {
        if (joint.params[i].effect != fe.id) continue;
        const double r2 = shared_information(joint.covariance, static_cast<long>(i), rival_index);
        if (r2 > share) {
          share = r2;
          which = joint.params[i].name;
        }
      }
      log(fmt::format("  {} vs {}: {:.3g} of the information shared", fe.id, rival, share));
      // Settled when a held-out check confirmed the effect: recordings it was not fitted on
      // are predicted better with it, which the rival alone (free in the model it was added
      // to) did not achieve, so the set does tell them apart.
      const bool settled = fe.validated.value_or(false);
      if (share >= kConfoundedShare)
        add(rival,
            fmt::format("{:.1f} % of the information on {} is shared with {} (its uncertainty "
                        "grows {:.3g}-fold when {} is free): the fit trades one for the other{}",
                        100.0 * share, which, rival, 1.0 / std::sqrt(std::max(1.0 - share, 1e-12)),
                        rival, settled ? "; the held-out check confirmed it nonetheless" : ""),
            settled);
    }
  }

  // 6. The final model, its remaining windows, the verdict and the plots' traces.
  void finish() {
    // 6. Final model, remaining windows and the verdict.
    ModelPoint final_point = nominal_;
    apply(current_.params, current_.x, &final_point);
    // The timing noise once more, on the final model's residual without it (the estimate
    // depends on the model and the recordings only: a replay of the final model finds it again).
    // Without any timing noise the final evaluation is that same run (as in replay_recording).
    pb_.clear_timing();
    std::vector<Evaluation> final_ev = evaluate_all(pb_, final_point, opt_.threads);
    pb_.refine_timing(final_ev);
    bool jittered = false;
    for (const Prepared& p : pb_.prepared()) {
      rep_.timing_noise[p.file] = p.timing_noise;
      jittered = jittered || p.timing_noise > 0.0;
    }
    if (jittered) final_ev = evaluate_all(pb_, final_point, opt_.threads);
    rep_.final_rmse = rmse_of(pb_, final_ev, &rep_.final_chi2);
    for (auto& [ch, v] : rep_.final_rmse) {
      const double b = rep_.baseline_rmse[ch];
      rep_.improvement[ch] = b > 0 ? 1.0 - v / b : 0.0;
    }
    for (size_t i = 0; i < current_.params.size(); ++i)
      if (current_.params[i].effect.empty())
        rep_.final_parameters[current_.params[i].name] = current_.x[static_cast<long>(i)];
    rep_.remaining = windows_of(pb_, final_ev, opt_.windows);
    rep_.effects = effects_;
    set_calibrated_model(pb_, recordings_.front().config, current_, &rep_);
    // Unexplained: a remaining window whose bias an engineer sees on the plot (above
    // `unexplained_size` noise sigmas); smaller structured windows are listed but not decisive.
    rep_.unexplained = false;
    // The size is counted in the noise as the smoothing sees it (coloured noise: a larger sigma,
    // MismatchWindow::size_in_smoothed_noise), so that a stand's coloured noise alone is not a
    // finding.
    for (const MismatchWindow& w : rep_.remaining)
      if (w.size_in_smoothed_noise >= opt_.windows.unexplained_size) rep_.unexplained = true;

    // Traces for the plots.
    ModelPoint calibrated_point = nominal_;
    {
      Eigen::VectorXd xc(static_cast<long>(nom_.size()));
      for (size_t i = 0; i < nom_.size(); ++i)
        xc[static_cast<long>(i)] = rep_.calibrated_parameters[nom_[i].name];
      apply(nom_, xc, &calibrated_point);
    }
    const std::vector<Evaluation> cal_ev = evaluate_all(pb_, calibrated_point, opt_.threads);
    for (int k = 0; k < pb_.size(); ++k) {
      const Prepared& p = pb_.prepared()[k];
      for (size_t c = 0; c < p.channels.size(); ++c) {
        ChannelTrace tr = measured_trace(p, c);
        if (base_ev_[k].ok) tr.baseline = base_ev_[k].prediction[c];
        if (cal_ev[k].ok) tr.calibrated = cal_ev[k].prediction[c];
        if (final_ev[k].ok) tr.final_model = final_ev[k].prediction[c];
        rep_.traces.push_back(std::move(tr));
      }
      rep_.drives.push_back(drive_trace(p, final_ev[k]));
    }

    if (!can_validate_)
      rep_.not_validated_reason = opt_.validate ? "one recording, no held-out check was possible"
                                                : "held-out validation was switched off";
    rep_.verdict = build_verdict(rep_, opt_);
    rep_.simulations = pb_.simulations();
    rep_.seconds = clock_.seconds();
    double accounted = 0.0;
    for (const auto& [phase, t] : rep_.time_split) accounted += t;
    rep_.time_split["other (windows, confounds, final model, traces)"] = rep_.seconds - accounted;
    log(fmt::format("done in {:.1f} s, {} simulations", rep_.seconds, rep_.simulations));
  }

  const std::vector<Recording>& recordings_;
  const DiagnosisOptions& opt_;
  const std::function<void(const std::string&)>& log_fn_;
  const Stopwatch clock_;
  const std::vector<std::string> ids_;
  Problem pb_;
  DiagnosisReport rep_;
  const long N_;
  const std::vector<int> everyone_;
  const ModelPoint nominal_;
  const bool can_validate_;
  const double smallest_window_;
  // Family-wise false-alarm probability of the short-event tests (issue 11 item 2). Assumed: the
  // evidence the BIC margin asks for, a likelihood ratio of exp(significance / 2) (Kass and
  // Raftery 1995: 2 ln B > 10 is "very strong"), read as a tail probability of 1 / B (1 / 148 at
  // significance 10), at most 0.5; and per candidate test, that probability split over the tests
  // the selection can make (Bonferroni: every candidate id in each of 1 + max_effects stages; the
  // backward checks, at most max_effects + 1 more, reuse it). Sensitivity (fdr.md's 40 sets, seed
  // 1, the tests logged at 6.7e-3): the same names from 0.05 to 1e-3; at 1e-4 the delay named
  // first in seal_leakage_02 would be kept beside the leak.
  const double family_alpha_;
  const double candidate_alpha_;
  std::vector<Evaluation> base_ev_;
  std::vector<Param> nom_;
  Fit current_;                          // the model so far
  Located current_windows_;              // its decisive windows
  std::vector<double> current_heldout_;  // its held-out costs (empty: not computed yet)
  std::vector<std::string> named_;
  std::vector<FittedEffect> effects_;
  std::map<std::string, NamedOn> named_on_;
};

}  // namespace

DiagnosisReport diagnose(const std::vector<Recording>& recordings, const DiagnosisOptions& opt,
                         const std::function<void(const std::string&)>& log_fn) {
  return Diagnoser(recordings, opt, log_fn).run();
}

// ------------------------------------------------------------------------------------------
// The replay of a recording on a model (issue 11 item 5); the reports and the calibrated model
// as a file: app/diagnosis_report.h
// ------------------------------------------------------------------------------------------

ReplayResult replay_recording(const Config& model, const Recording& recording,
                              const DiagnosisOptions& opt, bool fit_acquisition) {
  ReplayResult out;
  out.model_source = model.source;
  out.model_hash = model.source_hash;
  out.model_overrides = model.overrides;
  out.recording_files = recording_inputs({recording}).front();
  // The model's device and effects with the recording's own initial state, controller and drive
  // (the same model, options and measurement chain as the diagnosis's, Problem::evaluate).
  Recording r = recording;
  r.config.device = model.device;
  r.config.effects = model.effects;
  r.config.acquisition.clear();
  Problem pb({r}, opt);
  const ModelPoint nominal = pb.nominal();
  // What the model cannot know about a recording is fitted on it, as the held-out validation
  // does: its initial temperatures without a temperature channel (RECORDINGS.md) and, when
  // asked, its acquisition (the measurement-chain effects, from the model's values).
  std::vector<Param> params;
  std::vector<double> x;
  for (const Param& p : nominal_params(pb)) {
    if (p.recording < 0) continue;
    params.push_back(p);
    x.push_back(p.spec->get(nominal.recordings[0]));
  }
  if (fit_acquisition) {
    for (const EffectSpec& e : kEffects) {
      CandidateEffect ce;
      if (e.domain != EffectDomain::kAcquisition || !candidate_effect(e.id, pb, &ce)) continue;
      // From a delay scan where the diagnosis starts from one (the cost of a delay has many
      // local minima, one per period of the motion), else from the model's values.
      const std::vector<double> start =
          ce.scan_delays ? scan_delays(pb, nominal, ce.params, 1) : std::vector<double>{};
      for (size_t i = 0; i < ce.params.size(); ++i) {
        params.push_back(ce.params[i]);
        x.push_back(start.empty() ? ce.params[i].spec->get(nominal.recordings[0]) : start[i]);
      }
    }
  }
  out.recording = pb.prepared().front().file;
  ModelPoint m = nominal;
  // The noise as the diagnosis estimates it: on the channel and on the model's residual
  // (Problem::refine_noise), with the timing noise of the model as given (refine_timing);
  // the fit below weighs the samples by them.
  std::vector<Evaluation> plain = evaluate_all(pb, m, 1);  // without timing noise
  pb.refine_noise(plain);
  pb.refine_timing(plain);
  for (const ChannelData& c : pb.prepared().front().channels) out.noise[c.name] = c.noise;
  if (!params.empty()) {
    Eigen::VectorXd x0(static_cast<long>(params.size()));
    for (size_t i = 0; i < params.size(); ++i)
      x0[static_cast<long>(i)] = std::clamp(x[i], params[i].lower, params[i].upper);
    const Fit f = run_fit(pb, nominal, params, x0, {0}, opt.max_iterations, opt);
    out.fit_status = f.status;
    if (!f.ok) {
      out.failure = "the fit of the recording's own parameters failed: " + f.status;
      return out;
    }
    apply(params, f.x, &m);
    out.fitted = named_values(params, f.x, nominal);
    // The timing noise on the fitted model's residual, as the diagnosis's final model has it
    // (without a fit, the model as given: the estimate above).
    pb.clear_timing();
    plain = evaluate_all(pb, m, 1);
    pb.refine_timing(plain);
  }
  out.timing_noise = pb.prepared().front().timing_noise;
  const std::vector<Evaluation> evs =
      out.timing_noise > 0.0 ? evaluate_all(pb, m, 1) : std::move(plain);
  if (!evs[0].ok) {
    out.failure = "the replay's simulation failed: " + evs[0].failure;
    return out;
  }
  out.rmse = rmse_of(pb, evs, &out.chi2);
  const Prepared& p = pb.prepared().front();
  for (size_t c = 0; c < p.channels.size(); ++c) {
    ChannelTrace tr = measured_trace(p, c);
    tr.final_model = evs[0].prediction[c];
    out.samples[tr.channel] = static_cast<long>(tr.t.size());
    out.traces.push_back(std::move(tr));
  }
  out.drive = drive_trace(p, evs[0]);
  out.ok = true;
  return out;
}

// ------------------------------------------------------------------------------------------
// Synthetic recordings
// ------------------------------------------------------------------------------------------

std::vector<SyntheticTest> three_test_program() {
  std::vector<SyntheticTest> tests(3);
  tests[0].name = "tri_300N";
  tests[1].name = "tri_500N_p3";
  tests[1].force_ref = 500.0;
  tests[1].pressure = 0.3e6;
  tests[2].name = "sine";
  tests[2].sine = true;
  return tests;
}

namespace {

// The imposed motion z(t) of a synthetic test at rows i h (the controller's ticks): a sine, or
// piecewise: rise, dwell at the top, fall, dwell at the bottom.
void synthetic_motion(const SyntheticTest& test, double h, std::vector<double>* t_out,
                      std::vector<double>* z_out) {
  std::vector<double>& t = *t_out;
  std::vector<double>& z = *z_out;
  const double a = test.amplitude;
  auto push = [&](double zz) {
    t.push_back(static_cast<double>(t.size()) * h);  // rows i h: the controller's ticks
    z.push_back(zz);
  };
  if (test.sine) {
    push(0.0);
    const double period = 1.0 / test.frequency;
    const long n = std::lround(test.cycles * period / h);
    for (long i = 1; i <= n; ++i) {
      const double ti = static_cast<double>(i) * h;
      push(a * (1.0 - std::cos(2.0 * M_PI * test.frequency * ti)));
    }
    const long nd = std::lround(test.dwell / h);
    for (long i = 0; i < nd; ++i) push(0.0);
  } else {
    // Velocity: +v, 0 (dwell), -v, 0 per cycle; every change of speed a linear ramp at the
    // stand's acceleration, centred on the sharp profile's corner so that the displacement
    // of each leg (2a) is kept. z is its exact integral (piecewise quadratic).
    const double v = test.speed, ramp = 2.0 * a / v;
    std::vector<std::pair<double, double>> corners;  // (time, speed after)
    double tc = 0.0;
    for (int c = 0; c < test.cycles; ++c) {
      corners.push_back({tc, v});
      tc += ramp;
      corners.push_back({tc, 0.0});
      tc += test.dwell;
      corners.push_back({tc, -v});
      tc += ramp;
      corners.push_back({tc, 0.0});
      tc += test.dwell;
    }
    const double tau0 = v / test.acceleration;  // ramp duration of a 0 <-> v change
    // Shift by half a ramp so that the first one starts at t = 0 from rest.
    const double shift = 0.5 * tau0;
    auto speed = [&](double tt) {
      double sp = 0.0, prev = 0.0;
      for (const auto& [t_c, after] : corners) {
        const double tau = std::abs(after - prev) / test.acceleration;
        const double s0 = t_c + shift - 0.5 * tau, s1 = t_c + shift + 0.5 * tau;
        if (tt >= s1)
          sp = after;
        else if (tt > s0)
          sp = prev + (after - prev) * (tt - s0) / tau;
        else
          break;
        prev = after;
      }
      return sp;
    };
    const double t_total = tc + 2.0 * shift;
    const long n = std::lround(t_total / h);
    double zz = 0.0;
    push(0.0);
    constexpr int kSub = 40;  // trapezoid sub-steps: exact up to the ramps' ends inside a row
    for (long i = 1; i <= n; ++i) {
      const double ta = static_cast<double>(i - 1) * h;
      for (int k = 0; k < kSub; ++k) {
        const double s0 = ta + h * k / kSub, s1 = ta + h * (k + 1) / kSub;
        zz += 0.5 * (speed(s0) + speed(s1)) * (s1 - s0);
      }
      push(zz);
    }
  }
}

// The true stand of a synthetic test: the truth device and effects driven by the true motion.
Scenario truth_scenario(const SyntheticTest& test, const Device& truth_device,
                        const EffectValues& truth_effects, const ModelOptions& truth_options,
                        double h, const std::vector<double>& t, const std::vector<double>& z) {
  Scenario truth;
  truth.device = truth_device;
  truth.effects = truth_effects;
  truth.options = truth_options;
  truth.controller.force_ref = test.force_ref;
  truth.controller.hysteresis = 10.0;
  truth.controller.sample_period = h;  // the stand's microcontroller, one decision per row
  truth.controller.delay = 0.0;
  truth.initial.pressure_C = truth.initial.pressure_D = test.pressure;
  truth.initial.temperature_C = truth.initial.temperature_D = truth_device.ambient.temperature;
  truth.drive.kind = DriveKind::kTable;
  truth.drive.table.t = t;
  truth.drive.table.z = z;  // the true motion; the recording gets it with noise
  truth.drive.table.source = test.name + " (truth)";
  return truth;
}

// The times the truth is sampled at: each channel's true sampling times (the logged row times,
// jittered in `sampled`) and the same shifted by every time-shift effect.
std::vector<double> truth_output_times(const std::vector<double>& t,
                                       const std::vector<double>& sampled,
                                       const EffectValues& truth_effects) {
  std::vector<double> out_times;
  std::vector<double> delays = {0.0};  // the true signal's times, then each time shift's
  for (int i = 0; i < kEffectParameterCount; ++i)
    if (kEffects[find_effect(kEffectParameters[i].effect)].hook == EffectHook::kTimeShift)
      delays.push_back(truth_effects[i]);
  for (double d : delays) {
    for (const std::vector<double>* ts : {&t, &sampled}) {
      const std::vector<double> mt = measurement_times(*ts, d, t.front(), t.back());
      out_times.insert(out_times.end(), mt.begin(), mt.end());
    }
  }
  std::sort(out_times.begin(), out_times.end());
  out_times.erase(std::unique(out_times.begin(), out_times.end()), out_times.end());
  return out_times;
}

// One measured channel: the truth through the effects' measurement chain, AR(1) noise of the
// channel's sd and the sensor's quantum (one draw per sample, in sample order).
Channel noisy_channel(const std::vector<Sample>& samples, Quantity q,
                      const std::vector<double>& times, const std::vector<double>& true_times,
                      const EffectValues& truth_effects, const SyntheticNoise& noise,
                      std::normal_distribution<double>& gauss, std::mt19937_64& rng) {
  const bool temperature = q == Quantity::kTemperatureC || q == Quantity::kTemperatureD;
  const std::vector<double> v = measure_channel(samples, q, true_times, truth_effects);
  const double sd = q == Quantity::kForce ? noise.F : (temperature ? noise.T : noise.p);
  const double quantum =
      q == Quantity::kForce ? noise.quantum_F : (temperature ? noise.quantum_T : noise.quantum_p);
  Channel ch;
  ch.t = times;
  // AR(1) noise of standard deviation sd: e_i = phi e_(i-1) + sqrt(1 - phi^2) sd g_i.
  // One draw per sample, in sample order (the white proof recordings are unchanged).
  const double phi = std::clamp(noise.colour, 0.0, 0.999);
  double e = 0.0;
  for (size_t i = 0; i < v.size(); ++i) {
    const double g = sd * gauss(rng);
    e = i == 0 ? g : phi * e + std::sqrt(1.0 - phi * phi) * g;
    double y = v[i] + e;
    if (quantum > 0.0) y = quantum * std::round(y / quantum);
    ch.value.push_back(y);
  }
  return ch;
}

}  // namespace

Recording synthesize_recording(const SyntheticTest& test, const Device& nominal,
                               const Device& truth_device, const EffectValues& truth_effects,
                               const ModelOptions& truth_options, const SyntheticNoise& noise,
                               std::mt19937_64& rng) {
  const double h = noise.row_period;
  std::vector<double> t, z;
  synthetic_motion(test, h, &t, &z);
  const Scenario truth = truth_scenario(test, truth_device, truth_effects, truth_options, h, t, z);
  // The channels' true sampling times: the logged row times, jittered (sorted, inside the run).
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<double> sampled = t;
  if (noise.jitter > 0.0) {
    for (size_t i = 1; i + 1 < sampled.size(); ++i)
      sampled[i] = std::clamp(t[i] + noise.jitter * gauss(rng), t.front(), t.back());
    std::sort(sampled.begin(), sampled.end());
  }
  const std::vector<double> out_times = truth_output_times(t, sampled, truth_effects);
  SimulationOptions so;
  so.settings.rtol = 1e-10;
  if (noise.truth_on_cvode) {
    so.integrator = IntegratorKind::kCvode;
    so.settings.rtol = 1e-12;
  }
  so.output_times = out_times;
  Trajectory traj;
  const SimulationResult res = simulate(truth, so, &traj);
  if (!res.ok()) throw std::runtime_error(test.name + ": truth simulation failed: " + res.message);

  Recording rec;
  rec.name = test.name;
  rec.t = t;
  for (double zz : z) rec.z.push_back(zz + noise.z * gauss(rng));
  for (Quantity q : {Quantity::kForce, Quantity::kPressureC, Quantity::kPressureD,
                     Quantity::kTemperatureC, Quantity::kTemperatureD}) {
    const bool temperature = q == Quantity::kTemperatureC || q == Quantity::kTemperatureD;
    std::vector<double> times, true_times;
    for (size_t i = 0; i < t.size(); ++i) {
      if (!temperature || i % static_cast<size_t>(noise.temperature_every) == 0) {
        times.push_back(t[i]);
        true_times.push_back(sampled[i]);
      }
    }
    rec.channels[quantity_name(q)] =
        noisy_channel(traj.samples, q, times, true_times, truth_effects, noise, gauss, rng);
  }
  // The command decided at row i is held until row i + 1; a trajectory sample at a tick shows
  // the command before that tick's decision, so the command of row i is sample i + 1's.
  Channel valve;
  size_t j = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double next = i + 1 < t.size() ? t[i + 1] : t[i];
    while (j + 1 < traj.samples.size() && traj.samples[j].t < next) ++j;
    valve.t.push_back(t[i]);
    valve.value.push_back(traj.samples[j].command);
  }
  rec.channels["valve"] = valve;

  Config& c = rec.config;
  c = default_config();
  c.device = nominal;
  c.initial = truth.initial;
  c.controller = truth.controller;
  c.drive.kind = DriveKind::kTable;
  c.drive.table.t = rec.t;
  c.drive.table.z = rec.z;
  c.drive.table.source = test.name + ".csv";
  c.note = "synthetic recording of paa diagnosis-proof";
  // One simulated stand and logger make every recording of a synthetic set with the same truth
  // effects (its channel_delay too): the recordings were made together (RECORDINGS.md [test]
  // acquisition) and share their acquisition-domain effects.
  c.acquisition = "synthetic stand";
  rec.has_initial_temperature = true;
  return rec;
}

}  // namespace paa
