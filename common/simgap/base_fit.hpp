#pragma once
// Identification of the base model from a log (thesis appendix A): non-linear least squares
// on M, D and f(tau_d) of both models (raised and submerged), each fitted on the samples
// logged in its Stinger state. The mass m is held (trajectories are unchanged when M, D and
// f are scaled together, so one of them must be fixed; the mass is the one that is weighed)
// and x_g too; everything else of eq. 2.2 / 2.3 is free. The residual is the output error of
// the velocities with the pose anchored (the same form as the effects' fit), whitened by the
// noise of table 3.1.
#include <string>
#include <vector>

#include "model/vessel_model.hpp"
#include "simgap/effects.hpp"
#include "simgap/log.hpp"

namespace usv::simgap {

struct BaseFitResult {
  model::VesselParams vessel;
  double chi2_before = 0.0;
  double chi2_after = 0.0;
  std::size_t residual_count = 0;
  std::vector<std::string> names;  // "raised.k0", ...
  std::vector<double> values;
  std::vector<double> std_error;
  int iterations = 0;
};

/// Re-fits both models of `vessel` to `log` with the effects in `effects` held as given.
BaseFitResult fit_base_model(const model::VesselParams& vessel, const Log& log,
                             const EffectSet& effects, const Vector3& noise_std,
                             int max_iterations = 15);

}  // namespace usv::simgap
