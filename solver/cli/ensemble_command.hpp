#pragma once
// `shard run CASE --seeds N [--jobs J]`: an ensemble of N draws of a case's random flaws. Draw k
// is the case with every flaw seed moved by k (case/flaw_seeds.hpp), run as its own `shard run`
// process into DIR/draw-K/ (K = k with three digits), J at a time with the threads
// (OMP_NUM_THREADS, default the cores) shared among them; `shard fragments DIR/draw-*/NAME.h5` then
// reports the ensemble (docs/cli.md, "Ensembles").

#include <ostream>

#include "run_command.hpp"

namespace shard::cli {

struct EnsembleOptions {
  int seeds = 0;  ///< draws (>= 2)
  int jobs = 0;   ///< draws run at once; 0: as many as the threads, at most the draws
};

/// Runs the draws; returns 0 when every draw completed, otherwise the exit code of the first draw
/// that did not (128 + the signal for one killed by a signal). Throws CaseError for a bad case and
/// std::invalid_argument for a case without a random draw, fewer than 2 seeds, or a draw's result
/// that exists already (without --overwrite), before any draw starts.
int run_ensemble(const RunOptions& run, const EnsembleOptions& ensemble, std::ostream& out,
                 std::ostream& err);

}  // namespace shard::cli
