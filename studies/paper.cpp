#include "studies/paper.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "core/text.h"
#include "core/timer.h"
#include "studies/exit_code.h"
#include "studies/summary.h"

namespace paa {

namespace {

constexpr int kCycles = kPaperCycles;
constexpr double kAmplitude = 0.04;  // [m] Figures 9-12
constexpr double kHysteresis = 10;   // [N] dF, assumed (MODEL.md 5: the paper gives none)

// The duration of a test's drive [s].
double drive_duration(const PaperTest& t) { return t.cycles / t.frequency(); }

}  // namespace

double PaperTest::frequency() const {
  // MODEL.md 7: sine z = a (1 - cos 2 pi f t) peaks at zdot = 2 pi f a: f = v / (2 pi a).
  if (drive == DriveKind::kSine) return speed / (2.0 * M_PI * amplitude);
  return speed / (4.0 * amplitude);  // triangle 0 -> 2a -> 0 at speed v: period 4 a / v
}

std::vector<PaperTest> paper_tests() {
  std::vector<PaperTest> tests;
  auto base = [](std::string name, int figure, DriveKind drive, double speed, double p_init,
                 double force_ref) {
    PaperTest t;
    t.name = std::move(name);
    t.figure = figure;
    t.drive = drive;
    t.amplitude = kAmplitude;
    t.speed = speed;
    t.cycles = kCycles;
    t.p_init = p_init;
    t.force_ref = force_ref;
    t.hysteresis = kHysteresis;
    t.gas_model = GasModel::kEnergy;
    t.model_label = "energy";
    return t;
  };
  // Figure 9: sine 0.5 m/s, p_init 0.5 MPa, CTRL 300 N; energy vs constant-polytropic.
  const double kappa_prime = Device{}.gas.kappa_energy();
  tests.push_back(base("fig9_energy", 9, DriveKind::kSine, 0.5, 0.5e6, 300));
  {
    PaperTest t = base("fig9_polytropic_n1", 9, DriveKind::kSine, 0.5, 0.5e6, 300);
    t.gas_model = GasModel::kPolytropic;
    t.polytropic_exponent = 1.0;
    t.model_label = "polytropic n=1";
    tests.push_back(t);
  }
  {
    PaperTest t = base("fig9_polytropic_kappa", 9, DriveKind::kSine, 0.5, 0.5e6, 300);
    t.gas_model = GasModel::kPolytropic;
    t.polytropic_exponent = kappa_prime;
    t.model_label = "polytropic n=" + fixed_decimals(kappa_prime, 5);
    tests.push_back(t);
  }
  // Figure 10: sine at 0.25 and 0.5 m/s, energy model. Assumption: p_init 0.5 MPa and
  // CTRL 300 N as in Figure 9 (fig10_sine_v0.50 is the scenario of fig9_energy).
  tests.push_back(base("fig10_sine_v0.25", 10, DriveKind::kSine, 0.25, 0.5e6, 300));
  tests.push_back(base("fig10_sine_v0.50", 10, DriveKind::kSine, 0.5, 0.5e6, 300));
  // Figures 11 and 12: triangle at 0.25 m/s, p_init 0.3 / 0.5 MPa, CTRL 100 to 500 N.
  for (int figure : {11, 12}) {
    const double p_init = figure == 11 ? 0.3e6 : 0.5e6;
    for (int ctrl : {100, 200, 300, 400, 500}) {
      tests.push_back(base("fig" + std::to_string(figure) + "_ctrl" + std::to_string(ctrl), figure,
                           DriveKind::kTriangle, 0.25, p_init, ctrl));
    }
  }
  return tests;
}

Scenario paper_scenario(const PaperTest& t) {
  Scenario s;  // default device (MODEL.md 1), no effects, ideal relay
  s.controller.force_ref = t.force_ref;
  s.controller.hysteresis = t.hysteresis;
  s.controller.sample_period = 0.0;
  s.controller.delay = 0.0;
  // Both chambers at p_init (absolute, MODEL.md 1) and the ambient temperature.
  s.initial = {t.p_init, t.p_init, s.device.ambient.temperature, s.device.ambient.temperature};
  s.drive.kind = t.drive;
  if (t.drive == DriveKind::kSine) {
    s.drive.sine = {t.amplitude, t.frequency(), t.cycles};
  } else {
    s.drive.triangle = {t.amplitude, t.speed, t.cycles};
  }
  s.options.gas_model = t.gas_model;
  if (t.gas_model == GasModel::kPolytropic) s.options.polytropic_exponent = t.polytropic_exponent;
  return s;
}

SimulationResult run_paper_test(const PaperTest& test, IntegratorKind integrator, double rtol,
                                Trajectory* trajectory, long points) {
  SimulationOptions o;
  o.integrator = integrator;
  o.settings.rtol = rtol;
  if (trajectory && points > 0) o.output_interval = drive_duration(test) / points;
  return simulate(paper_scenario(test), o, trajectory);
}

std::vector<std::pair<std::string, double>> paper_figures(const SimulationResult& r) {
  std::vector<std::pair<std::string, double>> f;
  for (const auto& [name, value] : figure_columns(r)) {
    if (name == "steps" || name == "rhs_evaluations" || name == "energy_per_cycle_mean") continue;
    if (value) f.emplace_back(name, *value);  // an undefined figure (a failed run) is left out
  }
  return f;
}

double max_relative_difference(const SimulationResult& a, const SimulationResult& b,
                               std::string* worst_figure) {
  const auto fa = paper_figures(a), fb = paper_figures(b);
  if (!a.ok() || !b.ok() || fa.size() != fb.size()) return std::numeric_limits<double>::infinity();
  double worst = -1.0;
  for (size_t i = 0; i < fa.size(); ++i) {
    const double ref = std::abs(fb[i].second);
    const double diff = std::abs(fa[i].second - fb[i].second);
    const double rel = ref > 0.0 ? diff / ref : (diff > 0.0 ? 1.0 : 0.0);
    if (rel > worst) {
      worst = rel;
      if (worst_figure) *worst_figure = fa[i].first;
    }
  }
  worst = std::max(worst, 0.0);
  return worst;
}

std::vector<PaperStatement> paper_statements() {
  // Only what /work/shared/MODEL.md (sections 1, 5-7) says the paper states; the paper's
  // plotted (measured and modelled) values are not in the project's sources.
  const double f_slow = PaperTest{.speed = 0.25}.frequency();
  const double f_fast = PaperTest{.speed = 0.5}.frequency();
  const Device d;
  return {
      {"9, 10", "sine drive",
       "amplitude 0.04 m at 10 Hz and 20 Hz, speeds 0-0.25 m/s and 0-0.5 m/s",
       "amplitude 0.04 m, peak speed 0.25 and 0.5 m/s, f = " + table_number(f_slow) + " and " +
           table_number(f_fast) + " Hz",
       "a sine of amplitude a and frequency f peaks at 2 pi f a: 0.04 m at 20 Hz would be "
       "5 m/s; amplitude and speed kept, f = v / (2 pi a) (MODEL.md 7)"},
      {"9", "gas models",
       "energy model (polytropic coefficient recalculated every step) against a "
       "constant-polytropic one",
       "energy model against constant-polytropic n = 1 and n = 1 + R/c_v = " +
           table_number(d.gas.kappa_energy()),
       "the paper's constant n is not in MODEL.md: both limits are run (MODEL.md 2)"},
      {"11, 12", "initial pressure", "p_init 0.3 MPa and 0.5 MPa (gauge or absolute not said)",
       "0.3 MPa (Figure 11) and 0.5 MPa (Figure 12), absolute, both chambers, T_a = 292 K",
       "read as absolute (MODEL.md 1)"},
      {"11, 12", "controller", "relay on the gas force, CTRL 100 N to 500 N, no hysteresis given",
       "CTRL 100, 200, 300, 400, 500 N; ideal relay, dF = " + table_number(kHysteresis) + " N",
       "dF is not in the paper: assumed (MODEL.md 5)"},
      {"all", "device", "Table 1 (bore, areas, volumes, 100 mm stroke, alpha, gas properties)",
       "Table 1 as given, stroke " + table_number(d.geometry.stroke * 1e3) + " mm",
       "the same values (MODEL.md 1); Table 1's R differs from c_p - c_v by 0.8 J/(kg K)"},
      {"all", "valve area, friction", "not given",
       "A_v = " + table_number(d.valve_area) + " m^2 (C_d " +
           table_number(d.discharge_coefficient) + "), f_f = " + table_number(d.friction) + " N",
       "assumed (MODEL.md 1, 7)"},
      {"9-12", "measured and modelled curves", "plotted in the paper's figures",
       "the figures in the table above",
       "the paper's plotted values are not in the project's "
       "sources (MODEL.md gives none): no numeric comparison with its curves is made"},
  };
}

void check_paper_spec(const PaperSpec& spec) {
  if (!(spec.rtol >= 1e-14 && spec.rtol <= 1e-2))
    throw std::invalid_argument(
        "--rtol " + fmt::format("{}", spec.rtol) +
        ": must be a finite number in [1e-14, 1e-2] (a relative tolerance)");
  if (spec.points < 1 || spec.points > 1'000'000)
    throw std::invalid_argument("--points " + std::to_string(spec.points) +
                                ": must be in [1, 1000000] (samples per test CSV)");
}

PaperResult run_paper(const PaperSpec& spec, const JobContext& context) {
  check_paper_spec(spec);
  const std::vector<PaperTest> tests = paper_tests();
  PaperResult result;
  result.spec = spec;
  for (const PaperTest& t : tests) {
    PaperOutcome o;
    o.test = t;
    Stopwatch clock;
    o.fast = run_paper_test(t, IntegratorKind::kFast, spec.rtol, &o.trajectory, spec.points);
    o.fast_time = clock.seconds();
    if (spec.cross_check) {
      clock.restart();
      o.cvode = run_paper_test(t, IntegratorKind::kCvode, spec.rtol);
      o.cvode_time = clock.seconds();
      o.max_rel = max_relative_difference(o.fast, o.cvode, &o.worst_figure);
    }
    result.outcomes.push_back(std::move(o));
    context.report("paa paper", static_cast<long>(result.outcomes.size()),
                   static_cast<long>(tests.size()));
  }
  for (const PaperOutcome& o : result.outcomes) {
    if (!spec.cross_check) break;
    if (!(o.max_rel <= result.worst)) {
      result.worst = o.max_rel;
      result.worst_where = o.test.name + ", " + o.worst_figure;
    }
  }
  return result;
}

int paper_exit_code(const PaperResult& result) {
  for (const PaperOutcome& o : result.outcomes)
    if (!o.fast.ok() || (result.spec.cross_check && !o.cvode.ok()))
      return exit_code(ExitCode::kRunFailed);
  return exit_code(ExitCode::kDone);
}

}  // namespace paa
