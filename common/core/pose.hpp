#pragma once
// A pose in the local NED plane: x north [m], y east [m], heading psi [rad] clockwise from
// north (thesis table 2.1). The one pose type shared by planner, guidance and simulator.
namespace usv::core {

struct Pose2D {
  double x_m = 0.0;
  double y_m = 0.0;
  double psi_rad = 0.0;
};

}  // namespace usv::core
