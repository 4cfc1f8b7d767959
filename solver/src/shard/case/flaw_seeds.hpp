#pragma once
// The seeds of a case's random draws (pair damage's bond thresholds, Grady-Kipp's flaws): one run
// of a random-flaw model is one draw, and an ensemble (`shard run --seeds N`, docs/cli.md) runs
// the case again with every seed moved by the draw's index.

#include <cstddef>
#include <cstdint>

#include "shard/case/case_spec.hpp"

namespace shard {

/// Adds `offset` to the `seed` of every failure and damage model of the case's materials that has
/// one; returns how many seeds it changed (0: the case has no random draw). Throws
/// std::invalid_argument when a seed would leave the integers a seed takes (>= 0).
std::size_t offset_flaw_seeds(CaseSpec& spec, std::int64_t offset);

/// How many of the case's failure and damage models draw from a seed.
std::size_t count_flaw_seeds(const CaseSpec& spec);

}  // namespace shard
