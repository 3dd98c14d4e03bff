// reference_problems.h: the scenarios the tests share, kept in one place.
// Each is the paper's device (MODEL.md table) unless its comment says otherwise.
#pragma once

#include <string>

#include "core/simulate.h"

namespace paa::testing {

// The benchmark impact of the kernel issue: M = 5 kg, v0 = 5 m/s, F_ref = 600 N, dF = 10 N,
// p_init = 0.5 MPa.
Scenario reference_impact();

// Two-cycle triangle at 0.25 m/s, amplitude 0.04 m, CTRL 300 N, p_init 0.5 MPa (Figures 11-12).
Scenario reference_triangle();

// Two-cycle sine at 0.5 m/s peak speed (a = 0.04 m, f = v / (2 pi a)), CTRL 300 N (Figure 9).
Scenario reference_sine();

// A sealed double-chamber gas spring (valve_area = 0) under the reference sine.
Scenario sealed_spring();

// The reference sine as a recorded table: z(t) sampled at 1 kHz over its two cycles (the
// last sample at the sine's end), driven through the natural cubic spline of the table drive.
Scenario reference_table_from_sine();

// The folder of the source tree (for data files the tests read).
std::string source_dir();

}  // namespace paa::testing
