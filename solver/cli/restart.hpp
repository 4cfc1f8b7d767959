#pragma once
// `shard run CASE --restart RESULT` and `shard resume RESULT` (docs/cli.md, "Restart"): what a
// restart continues from (the checkpoint beside the result), the check that the case is the one
// the checkpoint ran (only its stop limits may grow), and what the checkpoints of a run record
// for a later restart (docs/results.md, "Checkpoints in runs").

#include <cstdint>
#include <filesystem>
#include <string>

#include "shard/core/state_archive.hpp"
#include "shard/io/checkpoint_file.hpp"
#include "shard/io/result_writer.hpp"

namespace shard::cli {

/// The checkpoint a restart continues from, and what it says of the run.
struct RestartPoint {
  std::filesystem::path result;     ///< STEM.h5
  Checkpoint checkpoint;            ///< STEM.checkpoint.h5
  ResultResumePoint resume;         ///< where the result writer stood
  std::filesystem::path case_file;  ///< the case file the run was started from (absolute)
  std::int64_t seed_offset = 0;     ///< the run's --seed-offset
  int threads = 0;                  ///< the run's thread count
  double time = 0.0;                ///< s, of the checkpoint
  long step = 0;                    ///< solver step of the checkpoint
  bool result_completed = false;    ///< the result file says the run completed
};

/// Reads the checkpoint of `result` (STEM.h5 or STEM) and the result's completed mark; throws
/// std::runtime_error naming what is missing or wrong.
RestartPoint read_restart_point(const std::filesystem::path& result);

/// Refuses (std::runtime_error, naming every difference) a case text `now` that differs from the
/// checkpoint's case `then` in anything but a later run.end_time or a larger (or removed)
/// run.max_steps. Comments and layout do not count; `case_file` names the case in the message.
void check_restart_case(const std::string& then, const std::string& now,
                        const std::filesystem::path& case_file);

/// What every checkpoint of a run records under "run/" for its restart: the case file (made
/// absolute), the seed offset, the thread count.
StateArchive restart_record(const std::filesystem::path& case_file, std::int64_t seed_offset,
                            int threads);

/// The line the result's `restarts` attribute gets for this restart.
std::string restart_line(const RestartPoint& point, const std::string& command_line, int threads);

}  // namespace shard::cli
