#pragma once
// The stop criterion [run].stop_when = { broken_bonds_settled = w, new_bond_fraction = f }
// (docs/case-file.md "[run]", docs/solver.md "How a run ends"): a fragmentation run ends once its
// bonds have stopped breaking, with end_time as the cap. The answer of such a run (the fragments,
// the connected components of the particles through intact bonds, damage/fragments.hpp) changes
// only when a bond breaks, so it is final once no bond breaks any more; a fixed end time either
// cuts the breaking short (at a fine spacing) or runs on long after it (at a coarse one).
//
// The rule. Let n(t) be the number of bonds broken since the start (the bonds of initial cracks
// are not counted), as of the last step that ended at or before t (n = 0 before the first step).
// At each step's end t (a time that depends neither on the output interval nor on a restart), the
// criterion is met when
//   (a) n(t) > 0: a bond has broken, and
//   (b) n(t) - n(t - w) <= f n(t): in the last w seconds at most the fraction f of the bonds
//       broken so far broke.
// The run ends, completed, at the first step end at which it is met. With f = 0 (the default),
// (b) reads "no bond broke in the last w": the fragments have been the same for w seconds, which
// is the only setting that guarantees it; f > 0 lets a trickle of late bonds (the necks of
// stretched fragments, debris) end the run anyway. A run in which no bond breaks, or whose bonds
// keep breaking, runs to end_time (or max_steps), and says why the criterion was not met.

#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "shard/core/state_archive.hpp"

namespace shard {

/// The settings of the criterion: [run].stop_when.
struct BrokenBondsSettledSettings {
  double window = 0.0;        ///< s, w > 0: the span over which the breaking must have settled
  double new_fraction = 0.0;  ///< f in [0, 1): the fraction of new bonds over w that still counts
                              ///< as settled
};

/// The criterion's state over a run: the broken-bond counts at the step ends that changed it,
/// as far back as the window needs.
class BrokenBondsSettled {
 public:
  BrokenBondsSettled() = default;
  /// `initial_broken`: the bonds broken at the start (initial cracks), which n(t) leaves out.
  BrokenBondsSettled(BrokenBondsSettledSettings settings, std::int64_t initial_broken)
      : settings_(settings), initial_broken_(initial_broken) {}

  const BrokenBondsSettledSettings& settings() const { return settings_; }

  /// Records the count of broken bonds `broken` (initial cracks included) at the end of a step at
  /// time t (t after the previous record's) and returns whether the criterion is met there. Once
  /// met it stays met.
  bool record(double t, std::int64_t broken) {
    const std::int64_t n = broken - initial_broken_;
    if (n > (changes_.empty() ? 0 : changes_.back().second)) changes_.emplace_back(t, n);
    // Keep the latest change at or before t - w (it gives n(t - w)) and every later one.
    std::size_t drop = 0;
    while (drop + 1 < changes_.size() && t - changes_[drop + 1].first >= settings_.window)
      ++drop;
    changes_.erase(changes_.begin(), changes_.begin() + static_cast<std::ptrdiff_t>(drop));
    time_ = t;
    if (!met_ && n > 0 && static_cast<double>(new_in_window()) <= settings_.new_fraction * n)
      met_ = true;
    return met_;
  }

  bool met() const { return met_; }
  /// n at the last record: the bonds broken since the start.
  std::int64_t broken() const { return changes_.empty() ? 0 : changes_.back().second; }
  /// n(t) - n(t - w) at the last record: the bonds that broke in the last window.
  std::int64_t new_in_window() const {
    if (changes_.empty()) return 0;
    const bool before = time_ - changes_.front().first >= settings_.window;
    return broken() - (before ? changes_.front().second : 0);
  }
  /// s, the end of the last step in which a bond broke (0 when none has).
  double last_break_time() const { return changes_.empty() ? 0.0 : changes_.back().first; }

  /// How the run ended by the criterion (when met), or why the criterion was not met: the text
  /// of the summary, the progress stream and RunOutcome::reason.
  std::string describe() const {
    std::ostringstream text;
    if (met_) {
      if (new_in_window() == 0)
        text << "no new broken bonds for " << settings_.window << " s";
      else
        text << new_in_window() << " new broken bonds in the last " << settings_.window
             << " s, at most " << settings_.new_fraction << " of the broken";
      text << " at t = " << time_ << " s (" << broken()
           << " bonds broken, the last at t = " << last_break_time()
           << " s; criterion [run].stop_when)";
    } else if (broken() == 0) {
      text << "the criterion [run].stop_when was not met: no bond broke";
    } else {
      text << "the criterion [run].stop_when was not met: " << new_in_window() << " of the "
           << broken() << " broken bonds broke in the last " << settings_.window
           << " s (the last at t = " << last_break_time() << " s)";
    }
    return text.str();
  }

  /// The state under `prefix` ("stop_when/"), for checkpoints (docs/results.md "Checkpoints"):
  /// the initial count, the kept changes and whether it was met.
  void save_state(StateArchive& archive, const std::string& prefix) const {
    std::vector<double> times;
    std::vector<std::int64_t> counts;
    for (const auto& [t, n] : changes_) {
      times.push_back(t);
      counts.push_back(n);
    }
    archive.put_value(prefix + "initial_broken", initial_broken_);
    archive.put(prefix + "change_times", times);
    archive.put(prefix + "change_counts", counts);
    archive.put_value(prefix + "time", time_);
    archive.put_value(prefix + "met", std::uint8_t{met_});
  }
  /// Takes the state back; throws StateArchiveError when it is missing or inconsistent.
  void restore_state(const StateArchive& archive, const std::string& prefix) {
    std::vector<double> times;
    std::vector<std::int64_t> counts;
    archive.get(prefix + "change_times", times);
    archive.get(prefix + "change_counts", counts);
    if (times.size() != counts.size())
      throw StateArchiveError("state entries " + prefix +
                              "change_times and change_counts differ "
                              "in length");
    initial_broken_ = archive.get_value<std::int64_t>(prefix + "initial_broken");
    time_ = archive.get_value<double>(prefix + "time");
    met_ = archive.get_value<std::uint8_t>(prefix + "met") != 0;
    changes_.clear();
    for (std::size_t k = 0; k < times.size(); ++k)
      changes_.emplace_back(times[k], counts[k]);
  }

 private:
  BrokenBondsSettledSettings settings_;
  std::int64_t initial_broken_ = 0;
  /// (t, n(t)) at the step ends where n grew, in time order: the latest at or before t - w and
  /// all later ones.
  std::vector<std::pair<double, std::int64_t>> changes_;
  double time_ = 0.0;  ///< s, the last record's
  bool met_ = false;
};

}  // namespace shard
