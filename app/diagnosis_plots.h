// diagnosis_plots.h: the pieces the plots of `paa diagnose` (app/diagnosis_report.h
// write_diagnosis) and `paa replay` (app/replay_report.h) share (issue 13 section 2).
//
// Every panel of one image has the same time axis (the recording's rows; its label "t [s]" on
// the last row), fixed left and right margins (the panels line up) and its key above it,
// outside the data. Model lines are drawn
// first and the measured samples last, as small points, thinned for the plot only (every k-th
// sample, at most kMaxPlottedPoints per curve; the CSV files keep every sample). Under the
// channels: the displacement z [mm] of the drive, and the valve (the recording's command and
// the model's state). CSV headers carry their unit ("t [s]", "measured [Pa]"; SI).
#pragma once

#include <string>

#include "studies/diagnosis.h"

namespace paa {

// [-] measured samples drawn per curve at most: about one per pixel column of a panel (600 px
// of a 1200-1400 px image; assumed: a denser cloud hides the model lines under it without
// showing more).
constexpr long kMaxPlottedPoints = 600;

// Display unit and scale of a channel: pressures in kPa (scale 1e-3 of Pa), F in N, T in K.
const char* channel_display_unit(const std::string& channel);
double channel_display_scale(const std::string& channel);
// The SI unit of a channel's CSV values: "Pa", "N", "K".
const char* channel_si_unit(const std::string& channel);

// The gnuplot `every` clause that keeps at most kMaxPlottedPoints of n samples ("" for all).
std::string plot_every(size_t n);

// Settings every panel of a diagnosis or replay image starts from: fixed margins, the grid,
// the key above the panel (outside the data), CSV input with a header row, and the time axis
// [t0, t1] s (its label left to the last row: time_axis_label()).
std::string panel_settings(double t0, double t1);

// The displacement and valve panels of a recording: writes DIR/traces/STEM_drive.csv (t [s],
// z [m], valve_model [-]) and, when the recording has a valve command, DIR/traces/STEM_valve.csv
// (t [s], valve_command [-]); returns the gnuplot text of the two plots (z [mm] against t as a
// line, then the valve: the model's state as a wide light step line, the recorded command above
// it).
std::string time_axis_label();

struct DrivePanels {
  std::string displacement, valve;
};
// `z_on_last_row`: the z panel is on the image's last row too (beside the valve), so it
// carries the time axis's label (else only the valve panel does).
DrivePanels drive_panels(const DriveTrace& drive, const std::string& dir, const std::string& stem,
                         bool z_on_last_row);

}  // namespace paa
