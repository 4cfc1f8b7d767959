#pragma once
// Checkpoint files (docs/results.md, "Checkpoints"): the complete state of a run
// (Simulation::save_state, core/state_archive.hpp) and the case text it ran, in an HDF5 file
// STEM.checkpoint.h5 beside the result. Each archive entry is a dataset /state/NAME of shape
// (count, components) in its scalar type, with its scalar kind as an attribute; the case text is
// the fixed-length string dataset /case. The file is written atomically: to
// STEM.checkpoint.h5.tmp, flushed, closed and renamed over the last checkpoint, so a run killed
// while writing leaves the previous checkpoint whole.

#include <filesystem>
#include <string>

#include "shard/core/state_archive.hpp"

namespace shard {

/// What a checkpoint file holds.
struct Checkpoint {
  std::string case_text;  ///< the case file's text the run was made from
  StateArchive state;
};

/// The checkpoint file of the result STEM.h5 (or of STEM): STEM.checkpoint.h5.
std::filesystem::path checkpoint_path(const std::filesystem::path& result);

/// Writes `checkpoint` to `path` atomically (see above); throws std::runtime_error when it cannot.
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& checkpoint);

/// Reads a checkpoint file; throws std::runtime_error when it is not one, naming what is wrong.
Checkpoint read_checkpoint(const std::filesystem::path& path);

}  // namespace shard
