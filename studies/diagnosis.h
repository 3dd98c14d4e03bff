// diagnosis.h: `paa diagnose` as a library. Where and why do recordings (RECORDINGS.md) and
// the baseline model (MODEL.md) differ, which effect of the RECORDINGS.md table explains it,
// with what size and uncertainty, and how much better the fit becomes.
//
// Pipeline (issue 5 items 2-6), all on the one kernel model (core/simulate.h with
// effects of the registry (core/effects.h) switched on; measurement effects by core/measurement.h):
//  1. Each recording is simulated with its recorded z as the drive (natural cubic spline,
//     the integrator stops at every sample knot), the nominal device of its toml, and its
//     recorded valve command replayed where it has one (relay in closed loop otherwise). Fast
//     path at rtol 1e-9 by default: the integration error (~1e-9 relative, < 1 Pa) stays far
//     below the noise and the cost is smooth in the parameters (RECORDINGS.md, last section).
//  2. Noise per channel from the data alone: the residual of a local quadratic fit over 5
//     neighbouring samples, scaled by sqrt(1 - h_ii), robustly by 1.4826 MAD (estimate_noise),
//     of the channel itself, then of the residual (model - measured) of the baseline and of
//     the recalibrated model (step 4, which is fitted again on the new weights), the smallest
//     kept (issue 11): the model reproduces the fast content a raw channel has (relay
//     switching: 8-14x the sigma on a 50 Hz stand), the local quadratic removes the model's
//     smooth mismatch, and on white noise all three are the same filter of the same samples.
//     With it, on the recalibrated model's residual, a timing noise sigma_t per recording
//     (errors in the time variable: a sample of slope y' carries sigma_t y' more), from the lag
//     products of the residual, which count only error independent from sample to sample (a
//     model's mismatch lowers them); every fit, chi^2 and BIC from there weighs a sample by
//     sqrt(noise^2 + (sigma_t y')^2) and compares it with the model's mean over the jittered
//     time (3-point Gauss-Hermite). sigma_t is estimated again on the final model for the final
//     figures, as replay_recording estimates it on the model it replays.
//  3. Mismatch windows: residual smoothed over `smoothing_points` samples, kept where it exceeds
//     `threshold` times its own white-noise standard deviation sigma/sqrt(w) for at least w
//     samples; labelled with the phase of the cycle and ranked by size (find_windows).
//  4. Recalibration of heat_transfer_coefficient, discharge_coefficient and friction jointly
//     over all recordings (plus the initial chamber temperatures of a recording without a
//     temperature channel), by bounded Levenberg-Marquardt (optim/least_squares.h) on the
//     residuals scaled by each channel's noise.
//  5. Candidates: channel_delay first (timing before gas physics); then every other effect id,
//     each fitted together with the nominal parameters, from the best of a few starting sizes.
//     Score: BIC = chi^2 + k ln N on the noise-scaled residuals (chi^2 = sum of squares, N
//     samples, k fitted parameters). An effect is named only when it lowers the BIC of the
//     model it is added to by more than `significance`, removes located mismatch (the summed
//     squared smoothed residual of the decisive windows, >= unexplained_size noise sigmas, that
//     model left) by at least the smallest decisive window's, or removes short located
//     mismatch by that much (short_events: on the samples where it changes the prediction by
//     more than the noise, in runs too short for a window, the model before it is beyond the
//     noise at a multiplicity-safe level and the model with it is not), AND it lowers the summed
//     cost of the recordings held out of the fit (leave-one-out) by more than `significance` too.
//     A model that leaves no decisive window and no sample beyond the noise at that level
//     (short_mismatch_samples) is at the noise level: nothing more is tried. Greedy
//     forward selection then tries a second (and further, up to max_effects) effect on top.
//     Backward elimination then drops a named effect whose removal costs less than
//     `significance` in BIC, or whose removal from the final model brings back less located
//     mismatch, in windows or in short events, than the smallest decisive window's (the
//     practical margin again: an early channel_delay that only stood in for a later effect).
//  6. Verdict: the named effects; or none when the recalibrated model leaves no mismatch
//     window above `unexplained_size` noise sigmas; or "unexplained" when such windows remain
//     on the final model (with them listed).
//  Device and acquisition (issue 11 item 1): the parameters of a device effect and the nominal
//  ones are shared by the set; those of an acquisition effect (core/effects.h
//  EffectDomain::kAcquisition: channel_delay, temperature_sensor_lag) are fitted once per
//  acquisition, a recording's own unless its toml's [test] acquisition names one that other
//  recordings name too (made together). A held-out recording is predicted with the device
//  fitted on the others and its own acquisition (and initial temperatures, without a
//  temperature channel) fitted on it alone, the device held (heldout_cost in diagnosis.cpp).
// Assumptions (stated where they are made in diagnosis.cpp too): noise is white per channel;
// the toml's initial pressures are right.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/effects.h"
#include "core/recording.h"
#include "studies/summary.h"

namespace paa {

// Noise standard deviation [unit of x] of a sampled signal (t sorted, uneven allowed) from the
// signal itself: the residual of a local least-squares quadratic through 5 consecutive
// samples at the middle one, divided by sqrt(1 - h) (h its leverage), then 1.4826 median
// |residual|. A smooth signal contributes its third-derivative bias only; real fast content
// (relay switching, kinks) inflates it: on the proof recordings F and p come out 0-25 % and
// the 100 Hz temperatures 10-70 % above the true noise, on a 50 Hz relay stand 8-14x (which is
// why diagnose() takes it on a model's residual too, step 2 above). On coloured noise it reads
// the fast part only: sigma sqrt(g(rho)) for AR(1) noise of lag-1 coefficient rho (0.76 sigma at
// rho 0.3, 0.39 at 0.76), so a model at the noise level has chi^2/N = 1 / g(rho), not 1 (most of
// the 2-4 of fdr.md's no-effect sets; test EstimateNoise.ReadsTheFastPartOfColouredNoise). Needs >=
// 5 samples (else 0).
double estimate_noise(const std::vector<double>& t, const std::vector<double>& x);

// Local least-squares quadratic smoothing (Savitzky-Golay on uneven times) over `points`
// samples (odd, truncated at the ends): exact for any quadratic signal.
std::vector<double> smooth_quadratic(const std::vector<double>& t, const std::vector<double>& x,
                                     int points);

struct WindowOptions {
  int smoothing_points = 15;  // [-] w: moving-average length and minimum window length
  double threshold = 4.0;     // [-] |smoothed residual| > threshold * its noise sd (find_windows)
  // [-] a window of the final model makes the verdict "unexplained" when its peak smoothed
  // residual exceeds this many noise sigmas (size_in_smoothed_noise) (a bias an engineer sees on
  // the plot); smaller structured windows are reported but do not decide.
  double unexplained_size = 2.0;
};

struct MismatchWindow {
  std::string recording;       // csv file name
  std::string channel;         // F, p_C, p_D, T_C, T_D
  double t_start = 0.0;        // [s]
  double t_end = 0.0;          // [s]
  std::string phase;           // e.g. "valve closed, compression"
  double size = 0.0;           // [channel unit] largest |smoothed residual| inside the window
  double size_in_noise = 0.0;  // [-] size / noise
  // [-] size / the noise's white equivalent, sqrt(w) x the smoothed noise's standard deviation
  // (smoothed_noise_sd; the channel's noise for white noise, more for coloured noise): the size
  // the verdict "unexplained" is decided on
  double size_in_smoothed_noise = 0.0;
  double mismatch = 0.0;  // [-] sum over its samples of (smoothed residual / noise)^2
};

// The standard deviation of the w-sample moving average of a residual's noise, for AR(1)-like
// noise: its lag-1 correlation and marginal sigma from the robust variances of the residual's
// lag-1 and lag-2 differences (a slow mismatch hardly enters them). 0 when it cannot be told
// (fewer than 16 samples).
double smoothed_noise_sd(const std::vector<double>& residual, int w);

// The windows of a residual (model - measured) at times t where it is larger than noise and
// structured (see WindowOptions), sorted by time; recording, channel and phase left empty. The
// level is threshold x noise / sqrt(w); each window's size is also counted against
// max(noise / sqrt(w), smoothed_noise_sd(residual, w)) (size_in_smoothed_noise).
std::vector<MismatchWindow> find_windows(const std::vector<double>& t,
                                         const std::vector<double>& residual, double noise,
                                         const WindowOptions& options = {});

// Upper tail probability of a chi^2 variable of `dof` degrees of freedom (dof > 0) at x >= 0:
// the regularised incomplete gamma Q(dof/2, x/2) (series below a + 1, continued fraction above,
// Numerical Recipes 6.2), and its inverse: the x that noise exceeds with probability p (0 < p < 1,
// bisection to 1e-10 relative).
double chi_squared_tail(double dof, double x);
double chi_squared_quantile(double dof, double p);

// Short located mismatch (issue 11 item 2, mismatch shorter than the smoothing): a window needs
// WindowOptions::smoothing_points consecutive samples (0.3 s at 50 Hz), an effect acting in one
// or two samples at each event (piston_inertia's m z'' in a 50 Hz stand's 12.5 ms blends) is
// never a window. It is located instead on the candidate's own signature.
//
// One recorded channel of one recording: its residuals (model - measured) divided by each
// sample's sigma (the diagnosis's noise with its timing-noise term: jitter at a fast change is
// counted there), of the model before the candidate and of the model with it.
struct ShortEventSeries {
  std::string group;           // the channel's name: one marginal noise per group (one sensor)
  std::vector<double> before;  // [-]
  std::vector<double> after;   // [-] same length
};

struct ShortEvents {
  long samples = 0;     // signature samples counted: runs shorter than smoothing_points
  int runs = 0;         // their runs (events)
  double before = 0.0;  // [-] chi^2 of the model before on them, in the marginal noise
  double after = 0.0;   // [-] the same with the candidate
  double level = 0.0;   // [-] the chi^2 of `samples` degrees that noise exceeds with prob. alpha
  // The candidate locates and removes short mismatch: beyond noise before (before > level),
  // consistent with noise after (after <= level: it removed most of it), and what it removed
  // (before - after) at least `margin` (the practical margin, the smallest decisive window's).
  bool located(double margin) const {
    return samples > 0 && before > level && after <= level && before - after >= margin;
  }
};

// The candidate's signature: the samples where it changes the model's prediction by more than
// the noise (|after - before| > 1), in runs of consecutive samples of a series shorter than
// `smoothing_points` (longer runs are the windows' to find, find_windows). Their chi^2 counts
// each sample in its group's marginal noise: the mean square of the `after` residuals off the
// signature over the group's series, at least 1 (the diagnosis's noise is the fast part of
// coloured noise, estimate_noise; any mismatch the candidate leaves counts as noise there too).
// Assumed: the noise is independent between the samples of a run (a run of 1-2 samples; AR(1)
// correlation widens the chi^2's tail, which the multiplicity-safe `alpha` covers).
ShortEvents short_events(const std::vector<ShortEventSeries>& series, int smoothing_points,
                         double alpha);

// The samples of a model's noise-scaled residuals (ShortEventSeries::before; `after` unused)
// beyond the level that a sample of Gaussian noise exceeds with probability alpha / N, N the
// samples of all series (Bonferroni over the set), in its group's marginal noise: 1.4826 x the
// median |residual| over the group (at least 1; robust, so that the outliers looked for do not
// raise it). A model that leaves none, and no decisive window, is at the noise level.
long short_mismatch_samples(const std::vector<ShortEventSeries>& series, double alpha);

struct DiagnosisOptions {
  double rtol = 1e-9;  // [-] fast path tolerance of every simulation
  long max_steps = 0;  // work budget of every simulation: steps, rejected included (0: kernel's)
  int threads = 2;     // simulations run in parallel
  double relative_step = 1e-3;     // [-] finite-difference step / parameter scale
  int max_iterations = 25;         // LM iterations of a full fit
  int validation_iterations = 10;  // LM iterations of a held-out (warm-started) fit
  double significance = 10.0;      // [-] BIC units (and held-out chi^2 units) to name an effect
  int max_effects = 2;             // greedy forward selection depth (besides channel_delay)
  bool validate = true;            // leave-one-out validation (needs >= 2 recordings)
  std::vector<std::string> candidates;  // effect ids to try; empty = every id
  WindowOptions windows;
  // Modelling choices for kinematic recordings (assumed, stated in diagnosis.cpp):
  // Coulomb friction smoothed as f tanh(zdot / v_s), since at standstill the sign of the
  // noisy recorded speed is meaningless; and the recorded z smoothed by a local quadratic
  // (Savitzky-Golay) over the rows that span this time before it becomes the drive (and the
  // rows piston_inertia's z'' is fitted over): 11 rows at 1 kHz, raw z (3 rows for z'') at
  // 50 Hz (drive_smoothing_rows in diagnosis.cpp; 0 = raw z). A time, not a row count: the
  // smoothing's bias at a reversal grows with the square of its span (11 rows at 50 Hz, 200 ms,
  // rounded the 0.25 m/s triangle's reversals by 2 mm against 6 um at 1 kHz).
  double friction_smoothing_speed = 0.02;  // [m/s] v_s
  double drive_smoothing_span = 0.01;      // [s]
};

// A rival explanation the data cannot tell from a named effect (issue 11 item 3).
struct Confound {
  std::string rival;     // an effect id, or a nominal parameter key (core/parameters.h)
  std::string evidence;  // the numbers that show it
  std::string test;      // the test that would separate them (the registry's hint)
  // A held-out check confirmed the effect although its fit shares most of its information
  // with the rival: the other recordings told them apart (listed, not in the verdict).
  bool settled = false;
};

struct FittedEffect {
  std::string id;
  std::map<std::string, double> parameters;   // SI, RECORDINGS.md parameter names
  std::map<std::string, double> uncertainty;  // one sigma, same units
  // An acquisition effect (core/effects.h EffectDomain::kAcquisition) on a set of several
  // acquisitions is fitted once per acquisition: `parameters` then holds "<name>:<acquisition>"
  // and this the same values side by side, recording (csv file) -> parameter name -> value.
  std::map<std::string, std::map<std::string, double>> per_recording;
  std::string evidence;
  // Held-out validation: true when the leave-one-out check confirmed it, empty when no check
  // was possible (one recording, or validation switched off). A named effect that failed the
  // check is not named, so false occurs only in CandidateScore.
  std::optional<bool> validated;
  double heldout_gain = 0.0;  // [-] held-out chi^2 decrease (meaningful when validated is set)
  std::vector<Confound> confounded;
};

struct CandidateScore {
  std::string id;                      // effect id tried
  std::vector<std::string> on_top_of;  // effects already named when it was tried
  std::string status;                  // LM status, or "failed"
  double cost = 0.0;                   // chi^2
  double bic = 0.0;                    // chi^2 + k ln N
  double aic = 0.0;                    // chi^2 + 2 k
  double delta_bic = 0.0;         // BIC of the model it was added to minus its own (> 0 better)
  double heldout_gain = 0.0;      // held-out chi^2 decrease (only for the stage's best)
  std::optional<bool> validated;  // empty: no held-out check ran for it
  // Decisive mismatch windows (>= unexplained_size noise sigmas) of the model it was added to
  // and of the model with it (-1: not counted, only the stage's best passing the BIC test).
  int windows_before = -1, windows_after = -1;
  double located_before = 0.0, located_after = 0.0;  // [-] their summed mismatch (see below)
  // Its short located mismatch (short_events; samples -1: not counted, as the windows).
  long short_samples = -1;
  double short_before = 0.0, short_after = 0.0, short_level = 0.0;
  std::map<std::string, double> parameters;  // effect and nominal parameters
  std::map<std::string, double> rmse;        // per channel over the set
};

// A channel of a recording with the measured and modelled values (for plots).
struct ChannelTrace {
  std::string recording, channel;
  double noise = 0.0;  // [channel unit]
  std::vector<double> t, measured, baseline, calibrated, final_model;
};

// A recording's drive and valve as the plots show them (issue 13 section 2: a displacement and
// a valve panel under the channels): the recorded z at every row, the recorded valve command
// (empty without a valve column) and the valve state of the model drawn in the channel panels.
struct DriveTrace {
  std::string recording;                   // csv file name
  std::vector<double> t, z;                // [s], [m] every row
  std::vector<double> command_t, command;  // [s], [-] recorded valve command (0/1)
  std::vector<int> model_valve;            // [-] the model's valve at the rows t (empty: failed)
};

// The provenance inputs of a recording set: each recording's csv and toml with their hashes,
// and the set's folder (the csv files' common folder, "recording set" when they have none).
std::vector<RecordingFiles> recording_inputs(const std::vector<Recording>& recordings);
std::string recording_set_name(const std::vector<Recording>& recordings);

struct DiagnosisReport {
  std::vector<std::string> recordings;  // csv file names
  // Provenance (issue 13 section 3): the set's name and its files with their FNV-1a hashes.
  std::string input;
  std::vector<RecordingFiles> inputs;
  std::vector<std::string> overrides;  // --set applied to every recording's toml, as given
  // Recording (csv file) -> the acquisition it belongs to: its toml's [test] acquisition, or
  // its own file name when it names none (issue 11 item 1).
  std::map<std::string, std::string> acquisition;
  std::map<std::string, double> baseline_rmse;  // per channel over the set
  std::map<std::string, double> calibrated_rmse;
  std::map<std::string, double> final_rmse;
  std::map<std::string, double> improvement;  // 1 - final / baseline
  std::map<std::string, double> calibrated_parameters;
  std::map<std::string, double> calibrated_uncertainty;
  std::map<std::string, double> final_parameters;  // the nominal ones in the final model
  std::map<std::string, std::map<std::string, double>> noise;  // recording -> channel -> sigma
  // [s] recording -> sigma_t of its sample times (step 2: errors in the time variable)
  std::map<std::string, double> timing_noise;
  std::vector<MismatchWindow> mismatch;   // on the nominal baseline, ranked by size
  std::vector<MismatchWindow> remaining;  // on the final model, ranked by size
  std::vector<FittedEffect> effects;
  std::vector<CandidateScore> candidates;
  bool unexplained = false;
  // The forward selection stopped because the model left no decisive window (at the noise
  // level, issue 11 item 2).
  bool stopped_at_noise_level = false;
  double baseline_chi2 = 0, calibrated_chi2 = 0, final_chi2 = 0;  // [-] noise-scaled
  long samples = 0;                                               // N, residuals over the set
  long simulations = 0;
  double seconds = 0.0;  // wall time of diagnose()
  // Its split [s]: baseline, recalibration, candidate fits (each candidate's starts and LM fit),
  // validation (the leave-one-out fits), and the rest.
  std::map<std::string, double> time_split;
  std::string verdict;  // one sentence, built from what was checked
  // Why no held-out check ran ("" when it did): one recording, or validation switched off.
  std::string not_validated_reason;
  std::vector<ChannelTrace> traces;
  std::vector<DriveTrace> drives;  // one per recording; model_valve of the final model
  // The recordings' warnings (ignored columns, implausible toml values), in the report when any.
  std::vector<std::string> warnings;
  // The calibrated model (issue 11 item 5, calibrated_toml): the nominal config of the first
  // recording (`calibrated_from`) with the final nominal values and the named device effects;
  // the acquisition effects too when every recording of the set had one acquisition
  // (`single_acquisition`), else none (they are per recording, in FittedEffect::per_recording).
  Config calibrated_model;
  std::string calibrated_from;
  bool single_acquisition = true;
};

// The effect ids the diagnosis tries by default, in the order it tries them: every registry
// effect that is not withheld (EffectSpec::withheld).
const std::vector<std::string>& effect_ids();
// Every registry effect id in the same order, the withheld ones too (they may be named in
// DiagnosisOptions::candidates).
const std::vector<std::string>& all_effect_ids();

// Runs the pipeline on a recording set (one device). Throws std::invalid_argument for an
// empty set or an unknown candidate id; a failed simulation is a status, never a throw.
// `log` (optional) receives progress lines.
DiagnosisReport diagnose(const std::vector<Recording>& recordings, const DiagnosisOptions& options,
                         const std::function<void(const std::string&)>& log = {});
inline DiagnosisReport diagnose(const std::vector<Recording>& recordings) {
  return diagnose(recordings, DiagnosisOptions{});
}

// The report's JSON and Markdown (report_json, report_markdown) and the calibrated model as a
// file (calibrated_toml): app/diagnosis_report.h. The verdict, the evidence and those reports
// write their numbers with these two:
// A number of a Markdown table (core/text.h table_number, `significant` figures); "-" for a
// value that is not finite (a failed candidate's cost).
std::string finite_cell(double v, int significant = 4);
// The nominal parameters the diagnosis may recalibrate: the name it reports and the registry key
// (core/parameters.h) it sets. An initial temperature is fitted per recording and reported as
// "temperature_C0:<csv file>". The diagnosis's fit and its reports both go through this table.
struct ParameterSpec;  // core/parameters.h

struct NominalParameterName {
  const char* name;  // the report's name (without a ":<recording>" suffix)
  const char* key;   // the registry key
};
inline constexpr NominalParameterName kDiagnosisNominals[] = {
    {"heat_transfer_coefficient", "device.heat_transfer_coefficient"},
    {"discharge_coefficient", "device.discharge_coefficient"},
    {"friction", "device.friction"},
    {"temperature_C0", "initial.temperature_C"},
    {"temperature_D0", "initial.temperature_D"},
};

// The registry entry of a parameter the diagnosis reports: effect `effect`'s parameter `name`
// ("effects.<effect>.<name>"), or for effect "" the nominal parameter `name`
// (kDiagnosisNominals); a ":<acquisition>" or ":<recording>" suffix of `name` is ignored.
// PAA_CHECK that it exists (the diagnosis reports no other names).
const ParameterSpec& diagnosis_parameter(const std::string& effect, const std::string& name);
// Its SI unit from the registry: "m^2", "s", ...; "-" for a pure number (discharge_coefficient).
std::string unit_of(const std::string& effect, const std::string& name);

// A recording replayed on a model (`paa replay`).
struct ReplayResult {
  std::string recording;  // csv file name
  bool ok = false;
  std::string failure;                   // why not ok
  std::map<std::string, double> rmse;    // per channel [channel unit]
  std::map<std::string, long> samples;   // per channel
  std::map<std::string, double> noise;   // per channel, estimated from the data (1 sigma)
  double timing_noise = 0.0;             // [s] sigma_t of the sample times, on the replay's model
  double chi2 = 0.0;                     // [-] noise-scaled, as the diagnosis's
  std::map<std::string, double> fitted;  // what was fitted on the recording itself
  std::string fit_status;                // its LM status ("" when nothing was fitted)
  std::vector<ChannelTrace> traces;      // measured and final_model (the replay)
  DriveTrace drive;                      // the recording's z and valve, the replay's valve
  // Provenance: the model's file (source and FNV-1a hash, core/config.h) and the recording's
  // csv and toml with their hashes.
  std::string model_source, model_hash;
  std::vector<std::string> model_overrides;  // --set applied to the model file, as given
  RecordingFiles recording_files;
};

// Drives `model` (its device and effects; e.g. a calibrated.toml) with the recording's z(t) and
// valve column, from the recording's own initial state and controller, with the diagnosis's
// model and measurement chain (`opt`: rtol, smoothing; the noise per channel and the timing
// noise estimated as the diagnosis does, on the recording and the model's residual, the timing
// noise again on the replayed model). Fitted on the recording first, as the
// held-out validation does: its initial chamber temperatures when it has no temperature channel
// and, with fit_acquisition, its acquisition effects (channel delays, sensor lags) from the
// model's values. On a recording of the diagnosed set (single acquisition) its RMSE is the
// diagnosis's final RMSE on that recording. A failure is a status (ok = false), never a throw.
ReplayResult replay_recording(const Config& model, const Recording& recording,
                              const DiagnosisOptions& opt, bool fit_acquisition = false);

// ------------------------------------------------------------------------------------------
// Synthetic recordings (the proof study and the identification tests): the project's own
// simulator with effects switched on in the truth, written as a stand would record it.
// ------------------------------------------------------------------------------------------

struct SyntheticTest {
  std::string name;         // recording stem
  bool sine = false;        // false: triangle
  double amplitude = 0.04;  // [m] a: triangle 0 -> 2a -> 0; sine z = a (1 - cos 2 pi f t)
  double speed = 0.25;      // [m/s] triangle speed
  double frequency = 1.0;   // [Hz] sine
  int cycles = 1;           // [-]
  double dwell = 0.15;      // [s] z held at the top (triangle) and at the end of a cycle
  // [m/s^2] triangle reversals and stops are blended with this constant acceleration (a
  // stand's actuator cannot turn sharp corners); the corner times and amplitude are kept.
  double acceleration = 20.0;
  double force_ref = 300.0;  // [N] CTRL
  double pressure = 0.5e6;   // [Pa] initial pressure of both chambers
};

// The short test program of the identification tests and the false-discovery study: triangles
// at CTRL 300 N / 0.5 MPa ("tri_300N") and 500 N / 0.3 MPa ("tri_500N_p3") and a 1 Hz sine
// ("sine"), the other fields at their defaults.
std::vector<SyntheticTest> three_test_program();

struct SyntheticNoise {
  double z = 20e-6;            // [m] standard deviations of white Gaussian noise
  double F = 3.0;              // [N]
  double p = 2e3;              // [Pa]
  double T = 0.3;              // [K]
  int temperature_every = 10;  // [-] temperature sampled every n-th row (empty cells between)
  double row_period = 1e-3;    // [s] stand sampling period of z, F, p (and of the controller)
  // Nuisances a real stand has and the diagnosis's model does not (issue 11 item 2); all off
  // by default (the proof's recordings).
  double colour = 0.0;  // [-] AR(1) coefficient of the F, p, T noise (its sigma kept)
  double quantum_F = 0.0, quantum_p = 0.0, quantum_T = 0.0;  // sensor resolution, 0 = none
  // [s] standard deviation of the true sampling time of F, p, T around the logged row time
  // (z is logged at the row time: the channels jitter against the displacement).
  double jitter = 0.0;
  bool truth_on_cvode = false;  // truth by CVODE at rtol 1e-12 (else the fast path at 1e-10)
};

// Simulates the truth (truth_device with truth_effects, the relay sampled every row period as
// a microcontroller runs it, recorded valve command), samples it as RECORDINGS.md columns t,
// z, F, p_C, p_D, T_C, T_D, valve with noise from `rng`, and returns the recording whose toml
// holds the nominal device. Throws std::runtime_error when the truth simulation fails.
Recording synthesize_recording(const SyntheticTest& test, const Device& nominal,
                               const Device& truth_device, const EffectValues& truth_effects,
                               const ModelOptions& truth_options, const SyntheticNoise& noise,
                               std::mt19937_64& rng);

}  // namespace paa
