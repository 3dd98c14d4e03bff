// diagnosis_proof.h: the proof study of `paa diagnose` on concealed effects, as a job
// (issue 10): run_proof(spec, store, context) -> ProofResult (no file, no stderr); what is
// written of it (proof.md, proof.csv, the sets' folders) is app/diagnosis_proof_report.h, the
// command `paa diagnosis-proof` app/diagnosis_proof_command.cpp.
//
// `paa diagnosis-proof [--out results/diagnosis] [--seed N] [--effects id,id]` generates
// recording sets with the project's own simulator (core/simulate.h), hands them over as a stand
// would (ProofRecordingStore: the command line writes them with core/recording.h
// write_recording and the diagnosis reads them back through the real reader): for each effect
// id of RECORDINGS.md the effect is on in the truth while the toml keeps the nominal device;
// stand-like noise (z 20 um, F 3 N, p 2 kPa, T 0.3 K; temperatures at a tenth of the 1 kHz row
// rate); the relay sampled every 1 ms as a microcontroller runs it, its valve command recorded;
// the heat transfer coefficient (or the friction) mildly mis-set; four tests per set (triangles
// at CTRL 300 and 500 N, at 0.5 and 0.3 MPa, and a sine); plus two sets with no effect and one
// with two effects. The diagnosis runs on each without the truth, and proof.md / proof.csv
// compare: true and named effects, fitted and true parameters, improvement per channel, time
// and seed.
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "studies/diagnosis.h"
#include "studies/job_context.h"

namespace paa {

struct ProofSpec {
  unsigned long seed = 1;  // seed of the first set (set k uses seed + k)
  // Comma-separated set names as given (effect ids, none, none_friction,
  // seal_leakage+valve_delay); empty: every set. proof.md's regenerate line repeats it.
  std::string effects;
};

// The names of every proof set, in their order (the order fixes each set's seed).
std::vector<std::string> proof_set_names();
// Throws std::invalid_argument naming --effects and the known sets for an unknown set name.
void check_proof_spec(const ProofSpec& spec);

// Where the proof's recordings go between being made and being diagnosed. The command line's
// store writes them into the set's folder and reads them back (the diagnosis sees only what a
// stand would hand over: the folder).
class ProofRecordingStore {
 public:
  virtual ~ProofRecordingStore() = default;
  // Keeps a set's made recordings and returns them as the diagnosis is to read them.
  virtual std::vector<Recording> hand_over(const std::string& set,
                                           const std::vector<Recording>& made) = 0;
  // The path the set's report names for a file of hand_over's recordings (the command line:
  // relative to the set's folder, where the report lies beside them).
  virtual std::string report_path(const std::string& /*set*/, const std::string& path) const {
    return path;
  }
};

// A true parameter of a set's concealed effect against what the diagnosis fitted.
struct ProofParameter {
  std::string effect, name;  // effect id, RECORDINGS.md parameter name
  double truth = 0.0;        // [SI]
  bool named = false;        // the effect was named (fitted and sigma then hold)
  double fitted = 0.0, sigma = 0.0;
};

// One set diagnosed.
struct ProofSetResult {
  std::string name;
  unsigned long seed = 0;
  std::set<std::string> truth, named;  // effect ids
  std::vector<ProofParameter> parameters;
  // Other fitted parameters of the named effects (true value 0: e.g. delay_F of channel_delay).
  std::vector<std::pair<std::string, double>> others;  // "effect.name", value
  double true_alpha = 0.0, true_friction = 0.0;        // [W/(m^2 K)], [N]
  double max_error = 0.0;  // [-] largest relative error of a true parameter (1 when not named)
  bool correct = false;    // named == truth, max_error <= 0.25, nothing unexplained
  DiagnosisReport report;  // its input paths as the store's report_path gives them
};

struct ProofResult {
  ProofSpec spec;
  unsigned threads = 0;  // parallel simulations of each diagnosis
  std::vector<ProofSetResult> sets;
  int correct = 0;
  double worst_seconds = 0.0;  // [s] slowest diagnosis of a set
  bool cancelled = false;      // the context's cancel stopped it before its last set
};

// Makes, hands over (store) and diagnoses the wanted sets (threads from the context; progress
// per set as stage "paa diagnosis-proof", the set's name and the diagnosis's lines as log
// lines; a set the context's cancel finds not yet begun is left out). Throws
// std::invalid_argument for an unknown set (check_proof_spec).
ProofResult run_proof(const ProofSpec& spec, ProofRecordingStore& store, const JobContext& context);

}  // namespace paa
