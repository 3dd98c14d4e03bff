#include "core/measurement.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/check.h"

namespace paa {

double true_value(const Sample& s, Quantity q) {
  switch (q) {
    case Quantity::kForce:
      return s.F_e;
    case Quantity::kPressureC:
      return s.p_C;
    case Quantity::kPressureD:
      return s.p_D;
    case Quantity::kTemperatureC:
      return s.T_C;
    case Quantity::kTemperatureD:
      return s.T_D;
  }
  return 0.0;
}

namespace {

// The value of every parameter of the effects with `hook` that acts on quantity q, in registry
// order (an effect that is off gives 0).
template <class F>
void for_each_hook(const EffectValues& effects, EffectHook hook, Quantity q, F&& f) {
  for (int e = 0; e < kEffectCount; ++e) {
    if (kEffects[e].hook != hook) continue;
    const ParameterSpan span = effect_parameters(e);
    for (int i = span.first; i < span.first + span.count; ++i)
      if (in_group(kEffectParameters[i].group, q)) f(effects[i]);
  }
}

}  // namespace

double channel_delay(const EffectValues& effects, Quantity q) {
  double delay = 0.0;
  for_each_hook(effects, EffectHook::kTimeShift, q, [&](double d) { delay += d; });
  return delay;
}

std::vector<double> merge_times(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> out(a.size() + b.size());
  out.erase(std::merge(a.begin(), a.end(), b.begin(), b.end(), out.begin()), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<double> measurement_times(const std::vector<double>& times, double delay, double t0,
                                      double t_end) {
  // `times` is sorted, so both lists are: a merge, not a sort (every diagnosis evaluation
  // calls this on each channel's rows).
  PAA_CHECK(std::is_sorted(times.begin(), times.end()), "measurement_times: sorted times");
  std::vector<double> rows, shifted;
  rows.reserve(times.size());
  for (double t : times) {
    if (t > t0 && t <= t_end) rows.push_back(t);
  }
  if (delay > 0.0) {
    shifted.reserve(times.size());
    for (double t : times) {
      const double s = t - delay;
      if (s > t0 && s <= t_end) shifted.push_back(s);
    }
  }
  return merge_times(rows, shifted);
}

std::vector<double> first_order_lag(const std::vector<double>& t, const std::vector<double>& x,
                                    double tau) {
  if (t.size() != x.size()) throw std::invalid_argument("first_order_lag: t and x sizes differ");
  if (tau <= 0.0 || x.empty()) return x;
  std::vector<double> y(x.size());
  y[0] = x[0];  // assumed: sensor in equilibrium at the first sample
  for (size_t k = 0; k + 1 < x.size(); ++k) {
    const double h = t[k + 1] - t[k];
    if (h <= 0.0) {
      y[k + 1] = y[k];
      continue;
    }
    // tau y' = x - y with x = x_k + s (t - t_k): y(t_k + h) = x_{k+1} - s tau
    //   + (y_k - x_k + s tau) exp(-h / tau), the exact solution for piecewise-linear x.
    const double s = (x[k + 1] - x[k]) / h;
    const double e = std::exp(-h / tau);
    y[k + 1] = x[k + 1] - s * tau + (y[k] - x[k] + s * tau) * e;
  }
  return y;
}

double interpolate_linear(const std::vector<double>& t, const std::vector<double>& x, double at,
                          size_t* hint) {
  if (t.empty()) throw std::invalid_argument("interpolate_linear: empty table");
  if (at <= t.front()) return x.front();
  if (at >= t.back()) return x.back();
  size_t i = hint ? *hint : 0;
  if (i >= t.size() - 1 || t[i] > at) {
    i = static_cast<size_t>(std::upper_bound(t.begin(), t.end(), at) - t.begin()) - 1;
  } else {
    // Forward from the hint to the last i <= size - 2 with t[i] <= at: galloping (1, 2, 4, ...
    // rows) to a bracket, then a binary search in it; the same i as a row-by-row walk, in
    // O(log) steps when the table is much denser than the times read (a dense trajectory read at
    // a recording's rows).
    const size_t last = t.size() - 1;
    size_t hi = i + 1, step = 1;
    while (hi < last && t[hi] <= at) {
      i = hi;
      hi = std::min(last, hi + step);
      step *= 2;
    }
    i = static_cast<size_t>(std::upper_bound(t.begin() + static_cast<long>(i),
                                             t.begin() + static_cast<long>(hi), at) -
                            t.begin()) -
        1;
  }
  if (hint) *hint = i;
  const double w = (at - t[i]) / (t[i + 1] - t[i]);
  return x[i] + w * (x[i + 1] - x[i]);
}

SensorSignal sensor_signal(const std::vector<Sample>& samples, Quantity q,
                           const EffectValues& effects) {
  if (samples.empty()) throw std::invalid_argument("measure_channel: empty trajectory");
  SensorSignal s;
  s.t.resize(samples.size());
  s.x.resize(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    s.t[i] = samples[i].t;
    s.x[i] = true_value(samples[i], q);
  }
  for_each_hook(effects, EffectHook::kFirstOrderLag, q,
                [&](double tau) { s.x = first_order_lag(s.t, s.x, tau); });
  return s;
}

std::vector<double> read_delayed(const SensorSignal& signal, const std::vector<double>& times,
                                 double delay) {
  std::vector<double> out(times.size());
  size_t hint = 0;
  for (size_t i = 0; i < times.size(); ++i)
    out[i] = interpolate_linear(signal.t, signal.x, times[i] - delay, &hint);
  return out;
}

std::vector<double> measure_channel(const std::vector<Sample>& samples, Quantity q,
                                    const std::vector<double>& times, const EffectValues& effects) {
  return read_delayed(sensor_signal(samples, q, effects), times, channel_delay(effects, q));
}

}  // namespace paa
