#pragma once
// `shard fragments RESULT... [--step N|last] [--min-particles K] [--body B]`: the fragment table of
// one output step of a run with pair damage (damage/fragments.hpp), its cumulative mass
// distribution and a Mott fit (damage/mott_fit.hpp), or the statistics of an ensemble of runs
// (docs/results.md, "Fragments").

#include <cstddef>
#include <filesystem>
#include <optional>
#include <ostream>
#include <span>
#include <string>

namespace shard {

struct FragmentReportOptions {
  std::optional<long> step;       ///< output step; none: the last
  std::size_t min_particles = 1;  ///< fragments of fewer particles are left out of the fit
  std::size_t rows = 20;          ///< fragment rows printed (the heaviest); 0: all
  /// Only the fragments of this body: its name (the case's `[[bodies]] name`, root attribute
  /// body_names) or its index (the field `body`); none: all.
  std::optional<std::string> body;
};

/// Prints the report. Throws std::out_of_range (with the valid range) for a step the file lacks
/// and std::invalid_argument (with the file's bodies) for a body it does not have,
/// ResultFileError naming the dataset when a dataset of the step is damaged, and
/// std::runtime_error when the step has no fragment table (a run without pair damage).
void print_fragment_report(const std::filesystem::path& h5, const FragmentReportOptions& options,
                           std::ostream& out);

/// The report of an ensemble: the runs of one case with different flaw draws (`shard run
/// --seeds`). Per run its fragment count (fragments of at least options.min_particles particles,
/// of options.body if given); the count's mean, standard deviation and range; the mean cumulative
/// distribution N(>=m) per run at ten masses with its spread; and the ensemble's Mott fit
/// (damage/mott_fit.hpp, fit_mott_ensemble) with the jackknife error over the runs. Every run is
/// checked as print_fragment_report checks it; runs of different dimensions are refused
/// (std::invalid_argument).
void print_ensemble_fragment_report(std::span<const std::filesystem::path> results,
                                    const FragmentReportOptions& options, std::ostream& out);

}  // namespace shard
