#pragma once
// Reading a fault-injection run back from its recording: where the fresh demands stopped, when
// the jets were at zero, and whether anything but zero went out in between.
#include <cstdint>
#include <optional>
#include <string>

#include "adapter/recording.hpp"

namespace usv::test {

struct FaultEffect {
  /// A gap in the fresh demands (stack time > the gateway's staleness limit, or wall time
  /// > 0.5 s) began within a few seconds of the injection.
  bool chain_interrupted = false;
  double last_fresh_s = 0.0;  // stack time of the last fresh demand before the gap
  double gap_stack_s = 0.0;   // how long the gap lasted (stack time)
  /// First zero jet/thrust_demand after the last fresh demand, in stack time after it.
  std::optional<double> zero_after_s;
  /// The simulator's jets went neutral (no keep-alive): stack time after the last jet output.
  std::optional<double> jets_neutral_after_s;
  /// Empty, or the first non-zero jet/thrust_demand between the first zero and the next fresh
  /// demand.
  std::string nonzero_while_stale;
};

/// Analyses the recording of one run. `inject_wall_ns` is the wall time of the injection (ns
/// since the epoch, as the recorder's log times). With `gateway_faulted` the gap is looked
/// for in the gateway's own outputs (jet/thrust_demand) and the reaction is the jets'
/// keep-alive timeout (jet/status tripped); otherwise in control/thrust_demand, and the
/// reaction is the gateway's zero demand.
FaultEffect analyse_fault(const adapter::Recording& recording, std::uint64_t inject_wall_ns,
                          double stale_after_s, bool gateway_faulted);

}  // namespace usv::test
