#pragma once
// Fast parametric replay of a log through the vessel model with a candidate EffectSet: the
// engine the fitting evaluates thousands of times.
//
// Per internal step dt (0.01 s, semi-implicit Euler: velocity first, then the pose with the
// new velocity; this reproduces the reference logs, which were made with Euler at 0.01 s):
//   demand in effect   the sent demand of sample floor((t - delay) / T), zero before the
//                      first sample (section 3.1.2); a sample switch inside a step is
//                      averaged over the step, so the result is continuous in delay_s;
//   actuator lag       a_dot = (demand - a) / T_lag, exact discretisation per step;
//   force              f(a) of the model selected by the Stinger column (eq. 2.2 / 2.3), plus
//                      eq. 3.8 in BODY;
//   dynamics           M nu_r_dot + C(nu_r) nu_r + D(nu_r) nu_r = force, with nu_r the
//                      velocity relative to the water; eta_dot = R(psi) nu_r + V_current;
//   measurement        nu_r + R(psi)^T V_current + velocity_bias (ground velocity, biased;
//                      nu_r + bias when the log's velocities are relative to the water).
//
// Modes: open loop (pose and velocity free from the first sample), anchored heading (the
// pose is reset to the logged, noise-free one at every sample; velocities stay open loop:
// the output-error form the fit uses), and k-step re-initialised (pose and velocity reset
// from the log every k samples; the velocity from the noise-free pose).
#include <vector>

#include "model/vessel_model.hpp"
#include "simgap/effects.hpp"
#include "simgap/log.hpp"

namespace usv::simgap {

struct ReplayOptions {
  double step_s = 0.01;
  /// Reset the pose to the logged pose at every sample (velocity stays open loop).
  bool anchor_pose = false;
  /// Re-initialise pose and velocity from the log every this many samples (0: never).
  int reinit_every = 0;
  /// Optional extra force in NED [X N, Y N, N N m] per sample, held over the period (the
  /// generator's waves, eq. 3.7 rotates it into BODY); empty: none.
  std::vector<Vector3> extra_force_ned;
};

struct ReplayResult {
  std::vector<Vector3> eta;          // simulated pose at each sample
  std::vector<Vector3> measurement;  // simulated velocity measurement at each sample
};

class ReplayEngine {
 public:
  ReplayEngine(const model::VesselParams& vessel, const Log& log);

  void run(const EffectSet& effects, const ReplayOptions& options, ReplayResult& out) const;
  ReplayResult run(const EffectSet& effects, const ReplayOptions& options) const;

  const Log& log() const { return log_; }
  const model::VesselParams& vessel() const { return vessel_; }
  /// BODY velocity from the noise-free pose at each sample (pose_velocity()).
  const std::vector<Vector3>& pose_velocities() const { return pose_velocity_; }

 private:
  model::VesselParams vessel_;
  Log log_;
  std::vector<Vector3> pose_velocity_;
  bool starts_at_rest_ = true;
};

}  // namespace usv::simgap
