// measurement.h: the output-side effects of RECORDINGS.md, applied to a simulated trajectory.
//
// Contract: the simulation gives the true signals (F_e, p_C, p_D, T_C, T_D) at the sample
// times of its Trajectory; measure_channel() turns them into what a sensor would read at given
// times with the acquisition effects of the registry (core/effects.h) switched on, each by its
// hook, in registry order:
//   kFirstOrderLag (temperature_sensor_lag): the sensors of the parameter's group read x_m
//     with tau dx_m/dt = x - x_m, solved
//     exactly between trajectory samples for a true signal that is linear between them;
//     assumed: the sensor is in equilibrium with the gas at the first sample (T_m(t0) = T(t0)).
//   kTimeShift (channel_delay): the channel at t reads the (lagged) true signal at t - delay
//     (the delay of the quantity's group), linearly
//     interpolated between trajectory samples (exact when t - delay is itself a sample time:
//     measurement_times() lists those times so that the simulation outputs them); assumed:
//     before the first sample the channel reads the first sample's value.
// Pure functions, no allocation beyond the returned vectors; the other effects (seal leakage,
// valve delay, ...) act inside the right-hand side (core/model.h) and are not handled here.
#pragma once

#include <string>
#include <vector>

#include "core/device.h"
#include "core/effects.h"
#include "core/quantity.h"
#include "core/simulate.h"

namespace paa {

// The true value of a quantity in one trajectory sample: F_e [N], p [Pa] or T [K].
double true_value(const Sample& sample, Quantity q);

// [s] how late the channel of a quantity reads the signal: the kTimeShift effects' parameters
// of its group, added.
double channel_delay(const EffectValues& effects, Quantity q);

// The times the simulation must output so that measure_channel() is exact at `times`:
// `times` and `times - delay` (clipped to [t0, t_end]) for the quantity's delay, sorted, without
// duplicates, all > t0 (a trajectory always holds its start). `times` must be sorted.
std::vector<double> measurement_times(const std::vector<double>& times, double delay, double t0,
                                      double t_end);

// First-order lag (time constant tau [s] >= 0) of a signal x at sorted times t, exact for x
// linear between samples; tau = 0 returns x.
std::vector<double> first_order_lag(const std::vector<double>& t, const std::vector<double>& x,
                                    double tau);

// Linear interpolation of (t, x) at time `at`, held constant outside [t.front(), t.back()].
// `hint` (optional) is an index cache for increasing queries.
double interpolate_linear(const std::vector<double>& t, const std::vector<double>& x, double at,
                          size_t* hint = nullptr);

// The sorted union of two sorted lists of times, without duplicates (what sorting the two
// lists together and removing duplicates gives, in linear time).
std::vector<double> merge_times(const std::vector<double>& a, const std::vector<double>& b);

// A sensor's signal before its channel delay: the trajectory's times and the true values of q
// after the first-order lags of `effects` (the same for every delay: a scan of delays computes
// it once).
struct SensorSignal {
  std::vector<double> t;  // [s] the trajectory's sample times
  std::vector<double> x;  // the lagged true values
};
SensorSignal sensor_signal(const std::vector<Sample>& samples, Quantity q,
                           const EffectValues& effects);

// The signal read at `times` (sorted) `delay` [s] late, linearly interpolated.
std::vector<double> read_delayed(const SensorSignal& signal, const std::vector<double>& times,
                                 double delay);

// What the sensor of quantity q reads at `times` (sorted) from a trajectory sampled densely
// enough (ideally at measurement_times()): the lag for temperatures, then the channel delay
// (read_delayed(sensor_signal(samples, q, effects), times, channel_delay(effects, q))).
std::vector<double> measure_channel(const std::vector<Sample>& samples, Quantity q,
                                    const std::vector<double>& times, const EffectValues& effects);

}  // namespace paa
