// sensitivity.h: `paa sensitivity STUDY.toml [--out DIR] [--threads N]`
// Local and global sensitivity of the absorber's figures to its parameters.
//
// Local: normalised sensitivities d ln y / d ln p = (p / y) dy/dp at the design point of the
// study file, for the parameters volume_C0, volume_D0, initial pressure, valve_area,
// discharge_coefficient, friction, heat_transfer_coefficient, force_ref, hysteresis.
// - Impact (stroke_used, peak_deceleration, absorbed_fraction): the relay's switching makes
//   these figures piecewise smooth in the parameters (a parameter change that adds or removes
//   a valve switch, or moves the peak from one force tooth to another, gives a kink or a jump),
//   and the kernel's event loop is not sensitivity-aware, so they are computed by central
//   finite differences of simulate() at rtol 1e-10 with relative step h (default 1e-3). Why
//   h = 1e-3: the figures carry integration noise of about 1e-9 relative at rtol 1e-10, so
//   the difference error is ~1e-9/h + O(h^2) ~ 1e-6 at h = 1e-3. Each entry is checked for
//   smoothness: the number of valve switches at p (1 - h), p, p (1 + h) and the agreement of
//   the forward and backward differences (within 10 %); an entry that fails is flagged
//   "non-smooth" (the derivative does not exist there; the central value is still printed).
// - Kinematic sine with the valve held open for the whole run (no relay: smooth): energy per
//   cycle by CVODES forward sensitivities (optim/forward_sensitivity.h), side by side with
//   central differences of simulate() on the same scenario (a replayed "open" command).
// - Kinematic sine with the relay ([controller]): energy per cycle by central differences
//   (non-smooth for the same reason as the impact; flagged the same way).
// Global: Morris elementary effects (mu*, sigma, per unit of normalised range) and Sobol
// first-order and total indices (Saltelli sampling, Saltelli 2010 / Jansen estimators,
// percentile bootstrap intervals) over the ranges of [[sensitivity.global.parameter]], for
// the impact figures, on the fast path at the global rtol. Seeded: the seed is printed and
// written.
//
// Study file: config tables (the design point; [test] must be an impact), then
//   [sensitivity]
//   rtol = 1e-10              # local runs
//   relative_step = 1e-3      # h
//   [sensitivity.kinematic]   # the kinematic tests
//   amplitude = 0.04          # [m] sine z = a (1 - cos 2 pi f t)
//   frequency = 1.0           # [Hz]
//   cycles = 2
//   [sensitivity.global]
//   seed = 1
//   rtol = 1e-8
//   morris_trajectories = 20
//   morris_levels = 4
//   sobol_samples = 256       # N: N (k + 2) runs
//   bootstrap = 200
//   [[sensitivity.global.parameter]]
//   name = "device.valve_area"  # study_file.h names
//   min = 1e-6
//   max = 6e-6
// Output in DIR (default out/sensitivity): local.csv, local.md, global_morris.csv,
// global_sobol.csv, global.md, morris_<figure>.png, sobol_<figure>.png, sensitivity.md
// (everything in one page).
#pragma once

#include <CLI/CLI.hpp>

namespace paa {

void register_sensitivity(CLI::App& app);

}  // namespace paa
