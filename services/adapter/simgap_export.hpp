#pragma once
// A recording of the stack as a sim-vs-measured log (common/simgap/log.hpp, the CSV schema of
// the sim-gap workflow): one row per navigation sample of the 10 Hz loop. Used by
// `usv-log export --simgap` and by `usv-sim-gap --log <recording>`.
//
// Row k, at the stamp t_k of the k-th sim/nav_raw sample (t relative to the first row):
//   x, y    nav_raw's latitude/longitude in the local NED frame of nav/state's origin
//   psi     nav_raw's heading; u, v, r its BODY velocities as measured (not low-passed)
//   tau     the jet/thrust_demand in effect at the jets over [t_k, t_(k+1)): the gateway's
//           answer to tick k-L, L = chain_latency_ticks, i.e. its fresh output (source_seq
//           != 0) stamped t_(k-L), or when the chain gave none (stall, trip) its newest output
//           stamped up to then. Watchdog repeats stamped t_(k-L) after the fresh answer do not
//           act. In the simulation stack L = 1: what the chain makes from sample k acts from
//           tick k+1 (DESIGN.md section 2; the simulator holds the gateway's answer to tick
//           k-1 for step k). On a vessel whose jets act on receipt, L = 0.
//   stinger see StingerColumn.
#include <cstddef>
#include <string>
#include <vector>

#include "adapter/recording.hpp"
#include "simgap/log.hpp"

namespace usv::adapter {

enum class StingerColumn {
  /// 1 once the Stinger was commanded down, from the step the command acted in (the newest
  /// stinger/command stamped before t_(k+1-L) asked to lower): replayed exactly by
  /// `usv-replay --stinger commanded`, which lowers and raises it over the vessel file's
  /// durations as the simulator does.
  kCommand,
  /// 1 while the Stinger is at least half submerged (stinger/state at t_k): the best 0/1
  /// reading of the blended model for tools that switch the model at once.
  kState,
};

struct SimgapExportOptions {
  int chain_latency_ticks = 1;
  StingerColumn stinger = StingerColumn::kCommand;
};

/// The conversion; throws simgap::LogError naming what is missing (a topic, the frame
/// origin) or where the 10 Hz loop has a gap. `notes` (optional) receives remarks such as
/// rows before the first demand.
simgap::Log to_simgap_log(const Recording& recording, const SimgapExportOptions& options = {},
                          std::vector<std::string>* notes = nullptr);

/// True when the file starts with the MCAP magic (0x89 "MCAP").
bool is_mcap_file(const std::string& path);

}  // namespace usv::adapter
