#pragma once
// Work-precision studies: the error of the tip deflections against the wall time of a run, for every
// integrator over a range of tolerances (or step sizes), against a reference solution; and the same
// for the discretisation (elements and modes per family) against a fine reference.
//
// Error measure: at every output time, |u - u_ref| (Euclidean, the three components u1, u2, u3 of
// each deflection sensor), the largest over the sensors. "max error" is its largest value over the
// output times, "final error" its value at the last output time.
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kanegen/engine/simulation.hpp"
#include "kanegen/model/model.hpp"

namespace kanegen::study {

// Deflection sensors of a run at its output times (t0 included).
struct TipSeries {
  std::vector<std::string> sensors;  // names of the deflection sensors
  std::vector<double> t;
  std::vector<Eigen::Vector3d> u;    // t.size() * sensors.size(), time-major
  int sensor_count() const { return static_cast<int>(sensors.size()); }
};

// One run of the study: a method with its rtol (atol = rtol * atol_ratio), or rk4(-dense) with its step.
struct RunSetup {
  std::string method;
  double tolerance = 1e-8;  // rtol; for rk4, rk4-dense and adams-bashforth3 the fixed step, s
  // CVODE: IntegratorOptions::jacobian ("exact": the generated engine's exact Jacobian where there is
  // one; "difference": CVODE's difference quotients).
  std::string jacobian = "exact";
  bool fixed_step() const { return method == "rk4" || method == "rk4-dense" || method == "adams-bashforth3"; }
  // The integrator column: the method, "-dq" appended for a CVODE run told to use difference quotients.
  std::string label() const { return jacobian == "difference" ? method + "-dq" : method; }
};

struct StudyOptions {
  double t_end = 10.0;
  double output_dt = 0.01;
  Engine engine = Engine::Generic;
  EvalOptions eval;
  int repeats = 3;           // wall time: best of this many runs
  double atol_ratio = 1e-2;  // atol = rtol * atol_ratio (the bundled scenarios: 1e-10 / 1e-8)
  double deflection_limit = 0.1;
  long max_steps = 5'000'000;  // a run that needs more is reported as stopped, not waited for
};

struct RunRecord {
  RunSetup setup;
  double wall_seconds = 0;  // best of the repeats, whole simulate() call
  double cpu_seconds = 0;   // process CPU time of that fastest run (= wall time on an idle machine)
  IntegrationStats stats;
  IntegrationStatus status = IntegrationStatus::Failed;
  std::string diagnosis;    // empty when completed
  double energy_error = 0, energy_scale = 0;  // as in SimulationSummary
  double relative_energy_error() const { return energy_scale > 0 ? energy_error / energy_scale : 0.0; }
  double max_error = std::numeric_limits<double>::quiet_NaN();    // m; NaN when not completed
  double final_error = std::numeric_limits<double>::quiet_NaN();  // m
  TipSeries tips;
  bool completed() const { return status == IntegrationStatus::Completed; }
};

// Runs one set-up `repeats` times (stopping after the first if it did not complete) and keeps the
// fastest wall time; the tip series and statistics are those of the last run (identical: deterministic).
RunRecord run(const MultibodyModel& model, const StudyOptions& opt, const RunSetup& setup);

// Deflection sensor series of the model; throws std::invalid_argument if the model has no deflection
// sensor (the study has nothing to measure).
void check_has_deflection_sensor(const MultibodyModel& model);

// Error of `run` against `ref` (same output times; throws std::invalid_argument otherwise).
struct TipError {
  double max = 0, final = 0;
};
TipError tip_error(const TipSeries& run, const TipSeries& ref);

// Two references by different methods at tight tolerances; the study measures against `a`, and
// `difference` (the error of b against a) is how far the reference itself can be trusted: errors
// below it are not resolved.
struct Reference {
  RunRecord a, b;
  TipError difference;
};
Reference reference(const MultibodyModel& model, const StudyOptions& opt, const RunSetup& a = {"rkf78", 1e-12},
                    const RunSetup& b = {"cvode-bdf", 1e-11});

// Lowest and highest natural frequency among the kept modes of all beams (rad/s); {0, 0} without modes.
struct FrequencyRange {
  double lowest = 0, highest = 0;
  double ratio() const { return lowest > 0 ? highest / lowest : 0.0; }
};
FrequencyRange kept_frequencies(const MultibodyModel& model);
// The same over the modes that are states under `eval`: the axial modes of beams whose axial
// coordinates are quasi-static (EvalOptions::axial_dynamics) are left out. default_plan() uses this.
FrequencyRange kept_frequencies(const MultibodyModel& model, const EvalOptions& eval);

// The runs of a study: every adaptive method of integrator_names() at `tolerances`, rk4 (and, not quick, rk4-dense and
// adams-bashforth3) at steps around its stability limit (2.78 / omega_max, adams-bashforth3 0.72 / omega_max; 1.2, 0.8,
// 0.4, 0.2, 0.1 times it, and more factors when not quick), skipping steps that
// would need more than opt.max_steps. quick: dopri5, rkf78, cvode-bdf and rk4 only. With the
// generated engine (which has the exact Jacobian that cvode-bdf then uses) also cvode-bdf with
// CVODE's difference-quotient Jacobian ("cvode-bdf-dq") at the same tolerances, for comparison.
std::vector<double> default_tolerances(bool quick);
std::vector<RunSetup> default_plan(const MultibodyModel& model, const StudyOptions& opt,
                                   const std::vector<double>& tolerances, bool quick);

// Runs the plan and fills the errors against ref.a. `progress` (optional) is called after each run.
std::vector<RunRecord> work_precision(const MultibodyModel& model, const StudyOptions& opt,
                                      const std::vector<RunSetup>& plan, const Reference& ref,
                                      const std::function<void(const RunRecord&)>& progress = {});

// study.csv: one row per run (role "study") and the two references (role "reference", their error
// columns are the difference between them). Columns: role, integrator, rtol, atol, step_s, wall_s, cpu_s, steps,
// rejected, rhs_evals, max_error_m, final_error_m, energy_error_J, energy_error_rel, status, jac_evals
// (Jacobian evaluations, user or difference-quotient; 0 for the explicit methods).
// The modelling error of a reduced model (quasi-static axial coordinates): its reference `ref.a`
// against the full model (`full`: the same options with the axial coordinates dynamic) integrated
// once with the same method and tolerance, as a record whose errors are that difference (role
// "model"). std::runtime_error if that run does not complete (a full model too stiff for the method).
RunRecord modelling_error(const MultibodyModel& model, const StudyOptions& full, const Reference& ref);
// model_row (optional): written with role "model" after the references.
void write_study_csv(const std::string& path, const std::vector<RunRecord>& runs, const Reference& ref,
                     const StudyOptions& opt, const RunRecord* model_row = nullptr);
std::string format_table(const std::vector<RunRecord>& runs);

// Discretisation study: the model with each beam's element count scaled and its bending modes per
// family set, run with one integrator, against a fine reference discretisation.
struct Discretisation {
  std::string label;
  double element_scale = 1.0;  // every segment's element count times this (rounded, at least 1)
  int bending_modes = -1;  // modes per bending family; -1: as in the model file
  int axial_modes = -1;    // -1: as in the model file
};
// The variant model (a copy of `m` with the counts changed; ModelError if a count exceeds its limit).
Model discretised(const Model& m, const Discretisation& d);

struct DiscretisationRecord {
  Discretisation setup;
  int elements = 0;  // total over the beams
  ModeCounts modes;  // of the first beam
  int n_modes = 0;   // total kept modes
  double highest_frequency = 0;
  RunRecord run;
};
// `cases` and `fine` are run with `method` at `rtol`; errors against `fine`.
std::vector<DiscretisationRecord> discretisation_study(const Model& m, const StudyOptions& opt,
                                                       const std::vector<Discretisation>& cases,
                                                       const Discretisation& fine, const RunSetup& method,
                                                       DiscretisationRecord* fine_out = nullptr,
                                                       const std::function<void(const DiscretisationRecord&)>& progress = {});
std::vector<Discretisation> default_discretisations(const Model& m, bool quick);
Discretisation default_fine_discretisation(const Model& m, bool quick);
void write_discretisation_csv(const std::string& path, const std::vector<DiscretisationRecord>& rows,
                              const DiscretisationRecord& fine);
std::string format_discretisation_table(const std::vector<DiscretisationRecord>& rows);

}  // namespace kanegen::study
