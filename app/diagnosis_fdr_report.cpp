// The tables of the false-discovery study: app/diagnosis_fdr_report.h.
#include "app/diagnosis_fdr_report.h"

#include <fmt/format.h>

#include "app/report_json.h"
#include "core/config.h"
#include "core/tables.h"
#include "core/text.h"

namespace paa {

std::string fdr_csv(const FdrResult& r) {
  CsvTable csv({"set", "seed", "stand [Hz]", "true_effect", "named_effects", "false_names [-]",
                "right_found [-]", "unexplained [-]", "nuisances", "seconds [s]"});
  for (const FdrSetResult& s : r.sets)
    csv.add_row({s.name, std::to_string(s.seed), fmt::format("{:.0f}", s.row_rate),
                 s.true_effect.empty() ? "none" : s.true_effect,
                 s.named.empty() ? "none" : fmt::format("{}", fmt::join(s.named, "+")),
                 std::to_string(s.false_names),
                 s.true_effect.empty() ? "" : (s.right_found ? "1" : "0"),
                 s.unexplained ? "1" : "0", s.nuisances, fmt::format("{:.1f}", s.seconds)});
  return csv.str();
}

std::string fdr_markdown(const FdrResult& r) {
  int none_sets = 0, none_false = 0, none_with_false = 0, single_sets = 0, single_false = 0,
      single_with_false = 0, found = 0;
  MarkdownTable md({"set", "stand", "true effect", "named", "false names", "right name found",
                    "nuisances", "seed"});
  for (const FdrSetResult& s : r.sets) {
    const bool none = s.true_effect.empty();
    (none ? none_sets : single_sets) += 1;
    (none ? none_false : single_false) += s.false_names;
    (none ? none_with_false : single_with_false) += s.false_names > 0 ? 1 : 0;
    found += s.right_found ? 1 : 0;
    md.add_row({s.name, fmt::format("{:.0f} Hz", s.row_rate), none ? "none" : s.true_effect,
                s.named.empty() ? "none" : fmt::format("{}", fmt::join(s.named, " + ")),
                std::to_string(s.false_names), none ? "-" : (s.right_found ? "yes" : "**no**"),
                s.nuisances, std::to_string(s.seed)});
  }
  std::string t = "# False discoveries of the diagnosis (issue 11 item 2)\n\n";
  // The input: the built-in default device (MODEL.md 1) the recordings are made from.
  t += provenance_text(provenance_json(default_config(), r.spec.seed)) + "\n\n";
  t += fmt::format(
      "Regenerate: `paa diagnosis-fdr --out results/diagnosis --sets {} --seed {}` (set k "
      "uses seed + k).\n\n",
      r.spec.sets, r.spec.seed);
  t += fmt::format(
      "- No-effect sets: **{} false names in {} sets** ({} sets with at least one).\n"
      "- Single-effect sets: **{} false names in {} sets** ({} sets with at least one); the "
      "right effect named in **{} of {}**.\n\n",
      none_false, none_sets, none_with_false, single_false, single_sets, single_with_false, found,
      single_sets);
  t += "Every set: three recordings (triangles at 0.25 m/s, CTRL 300 N / 0.5 MPa and 500 N / "
       "0.3 MPa, and a 1 Hz sine), with the nuisances a real stand has and the diagnosis's model "
       "does not: the truth integrated by CVODE at rtol 1e-12 (the diagnosis uses the fast path "
       "at 1e-9); Coulomb friction smoothed at a drawn speed v_s (the diagnosis assumes 0.02 "
       "m/s); alpha and the friction mis-set at once (drawn); AR(1)-coloured noise of the same "
       "sigma (z 20 um, F 3 N, p 2 kPa, T 0.3 K; coefficient drawn); 12-bit quantisation (p "
       "488 Pa, F 0.49 N, T 0.042 K); sample-time jitter of 2 % of the row period on F, p, T; "
       "and a 1 kHz or a 50 Hz stand (alternating). A single-effect set conceals one effect of "
       "the registry at the proof's size, in registry order. A false name is a named effect "
       "other than the true one.\n\n";
  t += md.str();
  return t;
}

}  // namespace paa
