#include "adapter/simgap_export.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "core/time.hpp"
#include "dds/topics.hpp"
#include "geodesy/geodesy.hpp"

namespace usv::adapter {

namespace {

/// Samples of one topic sorted by stamp (file order for equal stamps), with a cursor that
/// yields the newest sample stamped before a limit; limits must not decrease.
template <class T>
class StampCursor {
 public:
  explicit StampCursor(std::vector<T> samples) : samples_(std::move(samples)) {
    std::stable_sort(samples_.begin(), samples_.end(),
                     [](const T& a, const T& b) { return a.stamp_ns() < b.stamp_ns(); });
  }
  /// The newest sample with stamp < limit_ns (or <= with `inclusive`), nullptr if none.
  const T* newest_before(std::int64_t limit_ns, bool inclusive = false) {
    while (next_ < samples_.size() && (samples_[next_].stamp_ns() < limit_ns ||
                                       (inclusive && samples_[next_].stamp_ns() == limit_ns))) {
      ++next_;
    }
    return next_ == 0 ? nullptr : &samples_[next_ - 1];
  }
  bool empty() const { return samples_.empty(); }

 private:
  std::vector<T> samples_;
  std::size_t next_ = 0;
};

/// The gateway's outputs (jet/thrust_demand) by stamp. Its fresh answer to a tick (source_seq
/// != 0) is what the jets act on; watchdog repeats (source_seq 0) that carry the same stamp
/// after it are passed over (the simulator in sync mode takes the fresh answer and steps; the
/// repeats it takes later are superseded by the next fresh answer). Without a fresh answer to
/// the tick (a stalled chain, a trip), the newest output stamped up to it acts.
class DemandCursor {
 public:
  explicit DemandCursor(std::vector<msg::ThrustDemand> samples) : samples_(std::move(samples)) {
    std::stable_sort(samples_.begin(), samples_.end(),
                     [](const msg::ThrustDemand& a, const msg::ThrustDemand& b) {
                       return a.stamp_ns() < b.stamp_ns();
                     });
  }
  bool empty() const { return samples_.empty(); }
  /// The demand acting from the tick after `tick_ns` (the answer to tick `tick_ns`); nullptr
  /// before the first output. Ticks must not decrease.
  const msg::ThrustDemand* acting(std::int64_t tick_ns) {
    while (next_ < samples_.size() && samples_[next_].stamp_ns() <= tick_ns) ++next_;
    if (next_ == 0) return nullptr;
    // Outputs stamped tick_ns end at next_ - 1; the last fresh one among them wins.
    for (std::size_t i = next_; i-- > 0 && samples_[i].stamp_ns() == tick_ns;) {
      if (samples_[i].source_seq() != 0) return &samples_[i];
    }
    return &samples_[next_ - 1];
  }

 private:
  std::vector<msg::ThrustDemand> samples_;
  std::size_t next_ = 0;
};

}  // namespace

simgap::Log to_simgap_log(const Recording& recording, const SimgapExportOptions& options,
                          std::vector<std::string>* notes) {
  auto note = [notes](const std::string& text) {
    if (notes != nullptr) notes->push_back(text);
  };
  std::vector<msg::NavRaw> nav = recording.all<msg::NavRaw>(dds::topics::kNavRaw.name);
  if (nav.empty()) {
    throw simgap::LogError("the recording has no sim/nav_raw samples (the 10 Hz navigation)");
  }
  std::stable_sort(nav.begin(), nav.end(), [](const msg::NavRaw& a, const msg::NavRaw& b) {
    return a.stamp_ns() < b.stamp_ns();
  });
  // The local frame: nav/state names its origin.
  const std::vector<msg::NavState> states =
      recording.all<msg::NavState>(dds::topics::kNavState.name);
  if (states.empty()) {
    throw simgap::LogError(
        "the recording has no nav/state samples, which name the local NED origin");
  }
  geodesy::GeodeticOrigin origin;
  origin.latitude_deg = states.front().origin_latitude_deg();
  origin.longitude_deg = states.front().origin_longitude_deg();
  origin.height_m = 0.0;
  const geodesy::LocalNed frame(origin);

  DemandCursor demands(recording.all<msg::ThrustDemand>(dds::topics::kJetThrustDemand.name));
  StampCursor<msg::StingerCommand> commands(
      recording.all<msg::StingerCommand>(dds::topics::kStingerCommand.name));
  StampCursor<msg::StingerState> stinger_states(
      recording.all<msg::StingerState>(dds::topics::kStingerState.name));
  if (demands.empty()) note("no jet/thrust_demand recorded: demands are zero throughout");
  if (options.stinger == StingerColumn::kState && stinger_states.empty()) {
    note("no stinger/state recorded: the Stinger column is 0 throughout");
  }

  const std::int64_t period_ns = core::kControlPeriodNs;
  const std::int64_t t0 = nav.front().stamp_ns();
  simgap::Log log;
  log.period_s = core::to_seconds(period_ns);
  std::size_t rows_without_demand = 0;
  for (std::size_t k = 0; k < nav.size(); ++k) {
    const msg::NavRaw& n = nav[k];
    if (k > 0) {
      const std::int64_t step = n.stamp_ns() - nav[k - 1].stamp_ns();
      if (std::llabs(step - period_ns) > period_ns / 100) {
        throw simgap::LogError("sim/nav_raw is not a 10 Hz loop at t = " +
                               std::to_string(core::to_seconds(n.stamp_ns() - t0)) +
                               " s: " + std::to_string(core::to_seconds(step)) +
                               " s since the previous sample (lost samples?)");
      }
    }
    const model::Vector3 ned = frame.to_ned({n.latitude_deg(), n.longitude_deg(), 0.0});
    // The demand and the command acting over [t_k, t_(k+1)): stamped before t_(k+1-L).
    const std::int64_t acted_limit = n.stamp_ns() + (1 - options.chain_latency_ticks) * period_ns;
    model::Vector3 demand = model::Vector3::Zero();
    if (const msg::ThrustDemand* d = demands.acting(acted_limit - period_ns)) {
      demand = model::Vector3(d->surge_pct(), d->sway_pct(), d->yaw_pct());
    } else {
      ++rows_without_demand;
    }
    int stinger = 0;
    if (options.stinger == StingerColumn::kCommand) {
      const msg::StingerCommand* c = commands.newest_before(acted_limit);
      stinger = c != nullptr && c->request() == msg::STINGER_LOWER ? 1 : 0;
    } else {
      const msg::StingerState* s = stinger_states.newest_before(n.stamp_ns(), /*inclusive=*/true);
      stinger = s != nullptr && s->submerged_fraction() >= 0.5 ? 1 : 0;
    }
    log.push(core::to_seconds(n.stamp_ns() - t0), model::Vector3(ned.x(), ned.y(), n.heading_rad()),
             model::Vector3(n.u_mps(), n.v_mps(), n.r_radps()), demand, stinger);
  }
  if (rows_without_demand > 0 && !demands.empty()) {
    note(std::to_string(rows_without_demand) +
         " first rows precede the first jet/thrust_demand: zero demand (jets idle)");
  }
  return log;
}

bool is_mcap_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[5] = {};
  in.read(magic, 5);
  return in.gcount() == 5 && static_cast<unsigned char>(magic[0]) == 0x89 && magic[1] == 'M' &&
         magic[2] == 'C' && magic[3] == 'A' && magic[4] == 'P';
}

}  // namespace usv::adapter
