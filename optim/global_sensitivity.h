// global_sensitivity.h: sampling designs and estimators of global sensitivity analysis, pure
// mathematics on the unit hypercube [0, 1]^k (no model, no study, no I/O).
//
// Contract: a design is generated first (a list of unit points, seeded and reproducible), the
// caller evaluates its model at every point (in any order, in parallel, on MPI ranks), and the
// estimator then takes the outputs in design order. Nothing here is random except through the
// seed given; the same seed gives the same design bit for bit on every machine (mt19937_64
// with our own 53-bit conversion to [0, 1), not std::uniform_real_distribution).
//
// - Latin hypercube: n points, each coordinate stratified: exactly one point in each of the n
//   intervals [j/n, (j+1)/n).
// - Morris (1991) elementary effects on a p-level grid, r one-at-a-time trajectories of k+1
//   points, step Delta = p / (2 (p - 1)); mu* = mean |EE|, sigma = std dev of EE (Campolongo
//   2007). Effects are per unit of the normalised input (i.e. per full parameter range).
//   Confidence interval of mu*: percentile bootstrap over the r trajectories (each holds one
//   elementary effect per factor: a resample of trajectories with replacement, mu* of each).
// - Sobol indices with Saltelli sampling: matrices A, B (N x k, independent uniform) and
//   AB_i (A with column i from B), N (k + 2) model runs. First order (Saltelli 2010):
//   S_i = mean((f_B - mean f) (f_ABi - f_A)) / V (centred: same expectation, less variance); total
//   (Jansen 1999): ST_i = mean((f_A - f_ABi)^2) / (2 V); V = variance of [f_A, f_B]. Confidence
//   intervals: percentile bootstrap over the N rows.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace paa {

// Points of the unit hypercube, one row per point, k columns.
using UnitDesign = std::vector<std::vector<double>>;

// A reproducible uniform [0, 1) stream (mt19937_64, top 53 bits).
class UnitRandom {
 public:
  explicit UnitRandom(uint64_t seed);
  double next();               // [0, 1)
  uint64_t below(uint64_t n);  // uniform integer in [0, n), n > 0
 private:
  std::mt19937_64 engine_;  // the standard fixes its output sequence for a seed
};

// n points, k dimensions, every coordinate stratified into n intervals.
UnitDesign latin_hypercube(int n, int k, uint64_t seed);

struct MorrisOptions {
  int trajectories = 20;  // r
  int levels = 4;         // p (even)
  uint64_t seed = 1;
};

// r (k + 1) points: trajectory t occupies rows t (k + 1) ... t (k + 1) + k.
UnitDesign morris_design(int k, const MorrisOptions& options);

struct MorrisIndices {
  std::vector<double> mu;       // mean EE, per factor
  std::vector<double> mu_star;  // mean |EE|
  std::vector<double> sigma;    // standard deviation of EE (n - 1 denominator)
  // Bootstrap interval of mu* (MorrisBootstrap below); empty when no resamples were asked for.
  std::vector<double> mu_star_low, mu_star_high;
};

// The bootstrap of mu*: `resamples` resamples of the trajectories (0 = no interval), a
// two-sided percentile interval at `confidence`, seeded (the same seed gives the same interval).
struct MorrisBootstrap {
  int resamples = 0;
  double confidence = 0.95;
  uint64_t seed = 1;
};

// y: the model output at every row of `design` (as made by morris_design with k factors).
MorrisIndices morris_indices(const UnitDesign& design, const std::vector<double>& y, int k,
                             const MorrisBootstrap& bootstrap = {});

struct SaltelliOptions {
  int base_samples = 1024;   // N
  int bootstrap = 200;       // resamples for the confidence intervals (0 = none)
  double confidence = 0.95;  // two-sided level of the percentile intervals
  uint64_t seed = 1;
};

// N (k + 2) rows: block 0 = A, block 1 = B, block 2 + i = AB_i, each N rows.
UnitDesign saltelli_design(int k, const SaltelliOptions& options);

struct SobolIndices {
  std::vector<double> first, total;           // S_i, ST_i
  std::vector<double> first_low, first_high;  // bootstrap interval of S_i
  std::vector<double> total_low, total_high;  // bootstrap interval of ST_i
  double variance = 0;                        // V of the output
};

// y: the output at every row of saltelli_design(k, options) (same options: N, seed).
SobolIndices sobol_indices(const std::vector<double>& y, int k, const SaltelliOptions& options);

}  // namespace paa
