#pragma once
// The run estimate at the command line (preprocessor/run_estimate.hpp): `shard run --dry-run CASE`
// prints it with a rough wall time and writes nothing; `shard run CASE` refuses, before building
// the model, a case whose memory exceeds the machine's available memory (docs/cli.md).

#include <ostream>

#include "shard/case/case_spec.hpp"

namespace shard::cli {

/// Throws MemoryRefusal (preprocessor/memory_check.hpp) when the case's estimated memory exceeds
/// MemAvailable; nothing where that cannot be read.
void check_case_memory(const CaseSpec& spec);

/// Prints the estimate of the case and a rough wall time, and writes no file. The wall time comes
/// from a few steps of the model itself, timed, when it fits in memory and has at most
/// kSampledModelParticles particles; otherwise from the particle-steps/s of a few steps of the
/// case at a coarser spacing (about kSubsetParticles particles). Returns the exit code (0).
int dry_run(const CaseSpec& spec, std::ostream& out);

/// Above this many particles the dry run times a coarser copy of the case, not the model.
inline constexpr double kSampledModelParticles = 2e5;
/// The particles of the coarser copy.
inline constexpr double kSubsetParticles = 2e4;

}  // namespace shard::cli
