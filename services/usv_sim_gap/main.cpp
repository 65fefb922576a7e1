// usv-sim-gap: find where simulation and measurement disagree, name the missing effect(s),
// fit them, write the updated model and effects, re-run and show the gap shrink (issue 8).
#include <chrono>
#include <filesystem>
#include <iostream>

#include "adapter/simgap_export.hpp"
#include "cli/args.hpp"
#include "config/schema.hpp"
#include "model/vessel_model.hpp"
#include "report.hpp"
#include "simgap/analysis.hpp"
#include "simgap/base_fit.hpp"
#include "simgap/identify.hpp"
#include "simgap/log.hpp"
#include "simgap/output.hpp"

namespace fs = std::filesystem;
using namespace usv;

namespace {
void progress(bool quiet, int step, const std::string& text) {
  if (!quiet) std::cerr << "[" << step << "/6] " << text << std::endl;
}
}  // namespace

int main(int argc, char** argv) {
  std::string model_path;
  std::string log_path;
  std::string out_dir;
  std::string json_path;
  std::string effects_path;
  bool fit_base = false;
  bool no_report = false;
  bool quiet = false;
  int k_step = 30;
  double bic_threshold = 10.0;
  double separability_margin = 10.0;
  int max_effects = 3;
  cli::ArgParser args("usv-sim-gap",
                      "Replay a log's demands and Stinger state through the vessel model, "
                      "localise where simulation and measurement disagree, name the missing "
                      "effect(s) from the candidate library, fit them with confidence "
                      "intervals, write the updated model and effects files, re-run and "
                      "report the gap before and after.");
  args.option("--model", model_path, "vessel model YAML (config/vessel/*.yaml)", "FILE", true);
  args.option("--log", log_path,
              "log: CSV (t,x,y,psi,u,v,r,tau_x,tau_y,tau_n,stinger) or a recording of the stack "
              "(MCAP, detected by its magic)",
              "FILE", true);
  args.option("--out", out_dir, "output directory (report.html, figures, model/effects files)",
              "DIR", true);
  args.option("--json", json_path, "verdict JSON path (default DIR/verdict.json)", "FILE");
  args.option("--effects", effects_path,
              "effects file of the model under test (default: the bare model)", "FILE");
  args.flag("--fit-base", fit_base,
            "re-fit M, D and f(tau_d) of both models by NLLS first (appendix A)");
  args.option("--k-step", k_step, "re-initialise the k-step residual every N samples", "N");
  args.option("--bic-threshold", bic_threshold, "minimum BIC drop to accept an effect");
  args.option("--separability-margin", separability_margin,
              "BIC margin under which two candidates are not told apart");
  args.option("--max-effects", max_effects, "most effects to add", "N");
  args.flag("--no-report", no_report, "skip the HTML report and figures");
  args.flag("--quiet", quiet, "no progress lines");
  args.epilog(
      "Candidates: actuator_delay, actuator_lag, world_force, current, stinger_asymmetry,\n"
      "inertia_mismatch, velocity_bias. Verdict: effects_found | no_missing_effect |\n"
      "not_separable. Writes DIR/effects_out.yaml (the simulator's effects file with every\n"
      "effect found) and DIR/model_out.yaml (the vessel file it goes with).\n"
      "Exit codes: 0 done, 1 bad input (model, log, effects), 2 bad arguments.\n"
      "Example: usv-sim-gap --model config/vessel/odin_stinger.yaml --log day1.csv \\\n"
      "           --out gap_day1 --json gap_day1/verdict.json");
  args.parse_or_exit(argc, argv);
  if (json_path.empty()) json_path = (fs::path(out_dir) / "verdict.json").string();
  const auto start = std::chrono::steady_clock::now();

  model::VesselParams vessel;
  simgap::Log log;
  simgap::EffectSet base;
  try {
    vessel = model::load_vessel(model_path);
    if (!effects_path.empty()) base = simgap::load_effects_file(effects_path);
    if (adapter::is_mcap_file(log_path)) {
      // A recording of the stack: its navigation, the demands in effect at the jets and the
      // Stinger (state column: this workflow switches the model by the column directly).
      adapter::SimgapExportOptions recording_options;
      recording_options.stinger = adapter::StingerColumn::kState;
      log = adapter::to_simgap_log(adapter::read_recording(log_path), recording_options);
    } else {
      log = simgap::read_log(log_path);
    }
  } catch (const config::ConfigError& e) {
    std::cerr << "usv-sim-gap: " << e.what() << "\n";
    return 1;
  } catch (const simgap::LogError& e) {
    std::cerr << "usv-sim-gap: " << e.what() << "\n";
    return 1;
  } catch (const std::runtime_error& e) {  // a damaged recording
    std::cerr << "usv-sim-gap: " << log_path << ": " << e.what() << "\n";
    return 1;
  }
  try {
    fs::create_directories(out_dir);
    const Eigen::Vector3d noise_std(0.01, 0.01, 0.002);  // table 3.1

    simgap::BaseFitResult base_fit;
    if (fit_base) {
      progress(quiet, 0, "re-fitting M, D and f(tau_d) of both models (appendix A)");
      base_fit = simgap::fit_base_model(vessel, log, base, noise_std);
      vessel = base_fit.vessel;
      simgap::write_text((fs::path(out_dir) / "base_model.yaml").string(),
                         simgap::vessel_yaml(vessel,
                                             "Base model re-fitted by usv-sim-gap "
                                             "--fit-base (thesis appendix A) from\n" +
                                                 log_path));
    }
    progress(quiet, 1, "replaying " + std::to_string(log.size()) + " samples through the model");
    const simgap::ReplayEngine engine(vessel, log);
    simgap::AnalysisOptions analysis_options;
    analysis_options.k_step = k_step;
    const simgap::ResidualAnalysis before = simgap::analyse(engine, base, analysis_options);
    progress(quiet, 2,
             "localised: " + std::to_string(before.windows.size()) +
                 " flagged windows; naming the missing effects");
    simgap::IdentifyOptions identify_options;
    identify_options.bic_threshold = bic_threshold;
    identify_options.separability_margin = separability_margin;
    identify_options.max_effects = max_effects;
    identify_options.base = base;
    simgap::Identifier identifier(engine, identify_options);
    const simgap::Identification identification = identifier.run();
    progress(quiet, 3, "verdict " + identification.verdict + "; writing the model and effects");

    const std::string model_out = (fs::path(out_dir) / "model_out.yaml").string();
    const std::string effects_out = (fs::path(out_dir) / "effects_out.yaml").string();
    // The vessel the effects file goes with (the effects file holds every effect found, the
    // inertia mismatch and Stinger asymmetry included, in the simulator's own groups).
    simgap::write_text(model_out,
                       simgap::vessel_yaml(vessel,
                                           "Vessel model for the effects in "
                                           "effects_out.yaml, usv-sim-gap, " +
                                               log_path + "\nverdict: " + identification.verdict));
    simgap::write_text(effects_out, simgap::effects_yaml(identification.fitted, noise_std));

    progress(quiet, 4, "re-running the model and effects as written");
    const model::VesselParams vessel_after = model::load_vessel(model_out);
    const simgap::EffectSet effects_after = simgap::load_effects_file(effects_out);
    const simgap::ReplayEngine engine_after(vessel_after, log);
    const simgap::ResidualAnalysis after =
        simgap::analyse(engine_after, effects_after, analysis_options);

    simgap::write_text(json_path, simgap::verdict_json(identification, before.windows, before.gap,
                                                       after.gap, model_out));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!no_report) {
      progress(quiet, 5, "writing the report");
      usv::sim_gap_tool::ReportInputs inputs;
      inputs.log_path = log_path;
      inputs.model_path = model_path;
      inputs.model_out = model_out;
      inputs.effects_out = effects_out;
      inputs.log = &log;
      inputs.before = &before;
      inputs.after = &after;
      inputs.identification = &identification;
      inputs.base_fit = fit_base ? &base_fit : nullptr;
      inputs.seconds = seconds;
      const std::string warning = usv::sim_gap_tool::write_report(out_dir, inputs);
      if (!warning.empty()) std::cerr << "usv-sim-gap: warning: " << warning << "\n";
    }
    progress(quiet, 6, "done in " + std::to_string(seconds) + " s: " + json_path);
    std::cout << identification.verdict;
    for (const auto& e : identification.effects) std::cout << " " << simgap::candidate(e.kind).name;
    std::cout << "\n";
  } catch (const std::exception& e) {
    std::cerr << "usv-sim-gap: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
