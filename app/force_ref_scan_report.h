// force_ref_scan_report.h: what is written of a force_ref scan (studies/force_ref_scan.h);
// every number comes from the ForceRefScan (its runs, boundaries, checks, hysteresis steps).
//
// Files in DIR (an existing folder, the command's staging copy): force_ref_scan.csv,
// force_ref_scan_full.csv, force_ref_scan_boundary.csv, force_ref_scan.md and, with plots,
// force_ref_scan.png and force_ref_scan_boundary.png (a missing gnuplot is a line in the report
// and a returned message). Output errors throw std::runtime_error naming the file.
#pragma once

#include <string>
#include <vector>

#include "studies/force_ref_scan.h"

namespace paa {

struct ForceRefScanWriteOptions {
  bool plots = true;
  std::string command;  // the command line that made it (named in the report)
};
// Returns the messages of the plots not made.
std::vector<std::string> write_force_ref_scan(const ForceRefScan& scan, const std::string& dir,
                                              const ForceRefScanWriteOptions& options);

}  // namespace paa
