#include "simgap/base_fit.hpp"

#include <cmath>

#include "simgap/fit.hpp"
#include "simgap/replay.hpp"

namespace usv::simgap {

namespace {
// The free coefficients of one model, by name and field.
struct Field {
  const char* name;
  double model::HydroParams::*member;
};
const std::vector<Field>& free_fields() {
  static const std::vector<Field> fields{
      {"I_z", &model::HydroParams::I_z},       {"X_u", &model::HydroParams::X_u},
      {"X_uu", &model::HydroParams::X_uu},     {"Y_v", &model::HydroParams::Y_v},
      {"Y_vv", &model::HydroParams::Y_vv},     {"N_r", &model::HydroParams::N_r},
      {"N_rr", &model::HydroParams::N_rr},     {"k0", &model::HydroParams::k0},
      {"k1", &model::HydroParams::k1},         {"k2", &model::HydroParams::k2},
      {"k3", &model::HydroParams::k3},         {"k4", &model::HydroParams::k4},
      {"k5", &model::HydroParams::k5},         {"k6", &model::HydroParams::k6},
      {"k7_pos", &model::HydroParams::k7_pos}, {"k7_neg", &model::HydroParams::k7_neg},
      {"k8", &model::HydroParams::k8},         {"k9", &model::HydroParams::k9}};
  return fields;
}
}  // namespace

BaseFitResult fit_base_model(const model::VesselParams& vessel, const Log& log,
                             const EffectSet& effects, const Vector3& noise_std,
                             int max_iterations) {
  const auto& fields = free_fields();
  bool has_state[2] = {false, false};
  for (int s : log.stinger) has_state[s ? 1 : 0] = true;
  struct Slot {
    int state;
    std::size_t field;
  };
  std::vector<Slot> slots;
  std::vector<double> p0, lower, upper, step;
  for (int state = 0; state < 2; ++state) {
    if (!has_state[state]) continue;  // a model the log never used stays as it is
    const model::HydroParams& hp = state ? vessel.submerged : vessel.raised;
    for (std::size_t f = 0; f < fields.size(); ++f) {
      // The raised model has one k7 (eq. 2.3): k7_neg follows k7_pos.
      if (state == 0 && std::string(fields[f].name) == "k7_neg") continue;
      const double value = hp.*(fields[f].member);
      slots.push_back({state, f});
      p0.push_back(value);
      const double size = std::max(std::abs(value), 0.05);
      // Damping stays non-positive (D damps); inertia positive; gains free.
      const std::string name = fields[f].name;
      if (name == "I_z") {
        lower.push_back(0.1 * value);
        upper.push_back(10.0 * value);
      } else if (name[0] == 'X' || name[0] == 'Y' || name[0] == 'N') {
        lower.push_back(-1e6);
        upper.push_back(0.0);
      } else if (name == "k9") {
        lower.push_back(0.2);
        upper.push_back(5.0);
      } else {
        lower.push_back(-1e4);
        upper.push_back(1e4);
      }
      step.push_back(1e-3 * size);
    }
  }
  auto unpack = [&](const std::vector<double>& p) {
    model::VesselParams out = vessel;
    for (std::size_t i = 0; i < slots.size(); ++i) {
      model::HydroParams& hp = slots[i].state ? out.submerged : out.raised;
      hp.*(fields[slots[i].field].member) = p[i];
      if (slots[i].state == 0 && std::string(fields[slots[i].field].name) == "k7_pos")
        hp.k7_neg = p[i];
    }
    return out;
  };
  ReplayOptions anchored;
  anchored.anchor_pose = true;
  const Vector3 inverse_std = noise_std.cwiseInverse();
  auto residuals = [&](const std::vector<double>& p, std::vector<double>& r) {
    const ReplayEngine engine(unpack(p), log);
    thread_local ReplayResult result;
    engine.run(effects, anchored, result);
    r.clear();
    for (std::size_t k = 1; k < log.size(); ++k) {
      const Vector3 e = (log.nu[k] - result.measurement[k]).cwiseProduct(inverse_std);
      r.push_back(e.x());
      r.push_back(e.y());
      r.push_back(e.z());
    }
  };
  FitProblem problem{residuals, lower, upper, step};
  BaseFitResult out;
  std::vector<double> r0;
  residuals(p0, r0);
  out.chi2_before = sum_of_squares(r0);
  out.residual_count = r0.size();
  FitOptions options;
  options.max_iterations = max_iterations;
  const FitResult fit = levenberg_marquardt(problem, p0, options);
  out.vessel = unpack(fit.params);
  out.chi2_after = fit.chi2;
  out.iterations = fit.iterations;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    out.names.push_back(std::string(slots[i].state ? "submerged." : "raised.") +
                        fields[slots[i].field].name);
    out.values.push_back(fit.params[i]);
    out.std_error.push_back(std::sqrt(std::max(0.0, fit.covariance[i][i])));
  }
  return out;
}

}  // namespace usv::simgap
