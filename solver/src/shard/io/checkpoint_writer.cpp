#include "shard/io/checkpoint_writer.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "shard/io/checkpoint_file.hpp"

namespace shard {

void save_resume_point(StateArchive& archive, const ResultResumePoint& point) {
  archive.put_value("result/steps", static_cast<std::uint64_t>(point.steps));
  archive.put_value("result/next_output_time", point.next_output_time);
  archive.put_value("result/last_written_step", static_cast<std::int64_t>(point.last_written_step));
  archive.put_value("result/shared_connectivity_size",
                    static_cast<std::uint64_t>(point.shared_connectivity_size));
  // The grids as one text and their lengths, rather than an entry (a dataset) per output step.
  std::string grids;
  std::vector<std::uint64_t> lengths;
  for (const std::string& grid : point.grids_xml) {
    grids += grid;
    lengths.push_back(grid.size());
  }
  archive.put_value("result/rows", static_cast<std::uint64_t>(point.rows));
  archive.put_value("result/next_row_time", point.next_row_time);
  archive.put_value("result/last_row_step", static_cast<std::int64_t>(point.last_row_step));
  archive.put_text("result/grids", grids);
  archive.put("result/grid_lengths", lengths);
}

ResultResumePoint load_resume_point(const StateArchive& archive) {
  ResultResumePoint point;
  point.steps = archive.get_value<std::uint64_t>("result/steps");
  point.next_output_time = archive.get_value<double>("result/next_output_time");
  point.last_written_step = archive.get_value<std::int64_t>("result/last_written_step");
  point.shared_connectivity_size =
      archive.get_value<std::uint64_t>("result/shared_connectivity_size");
  // A checkpoint from before the diagnostics interval wrote a row at each output step only.
  const bool has_rows = archive.contains("result/rows");
  point.rows = has_rows ? archive.get_value<std::uint64_t>("result/rows") : point.steps;
  point.next_row_time =
      has_rows ? archive.get_value<double>("result/next_row_time") : point.next_output_time;
  point.last_row_step =
      has_rows ? archive.get_value<std::int64_t>("result/last_row_step") : point.last_written_step;
  if (point.rows < point.steps)
    throw StateArchiveError("state entry result/rows counts fewer rows than result/steps");
  const std::string grids = archive.get_text("result/grids");
  std::vector<std::uint64_t> lengths;
  archive.get("result/grid_lengths", lengths);
  std::size_t start = 0;
  for (const std::uint64_t length : lengths) {
    if (start + length > grids.size())
      throw StateArchiveError("state entry result/grids is shorter than its grid lengths");
    point.grids_xml.push_back(grids.substr(start, length));
    start += length;
  }
  if (start != grids.size() || point.grids_xml.size() != point.steps)
    throw StateArchiveError("state entries result/grids and result/steps disagree");
  return point;
}

template <int Dim>
CheckpointWriter<Dim>::CheckpointWriter(std::filesystem::path path, std::string case_text,
                                        double interval, bool wall_clock,
                                        const ResultWriter<Dim>& result, StateArchive record)
    : path_(std::move(path)),
      case_text_(std::move(case_text)),
      interval_(interval),
      wall_clock_(wall_clock),
      result_(result),
      record_(std::move(record)) {
  if (!(interval > 0.0) || !std::isfinite(interval))
    throw std::invalid_argument("checkpoint writer: the interval must be > 0 s, not " +
                                std::to_string(interval));
}

template <int Dim>
void CheckpointWriter<Dim>::on_start(const Simulation<Dim>& simulation) {
  point_ = result_.resume_point(false);
  // The first multiple of the interval after the start (a restart's start is a checkpoint).
  next_time_ = interval_ * (std::floor(simulation.time() / interval_ + 1e-9) + 1.0);
  last_wall_ = std::chrono::steady_clock::now();
  last_step_ = simulation.step_index();
}

template <int Dim>
bool CheckpointWriter<Dim>::due(const Simulation<Dim>& simulation) const {
  if (wall_clock_)
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_wall_).count() >=
           interval_;
  // The result writer's tolerance: a time a few ulps short of a multiple counts as reaching it.
  return simulation.time() >= next_time_ - 1e-9 * interval_;
}

template <int Dim>
void CheckpointWriter<Dim>::on_step(const Simulation<Dim>& simulation) {
  point_ = result_.resume_point(false);
  if (!due(simulation)) return;
  write_now(simulation);
  next_time_ = interval_ * (std::floor(simulation.time() / interval_ + 1e-9) + 1.0);
}

template <int Dim>
void CheckpointWriter<Dim>::on_finish(const Simulation<Dim>& simulation,
                                      const RunOutcome& outcome) {
  // A completed run, and one interrupted after its step (SIGINT, SIGTERM), can go on from here;
  // a state a guard stopped, or a failed step's, is not one to restart from.
  if (outcome.status == RunStatus::completed || outcome.status == RunStatus::interrupted)
    write_now(simulation);
}

template <int Dim>
void CheckpointWriter<Dim>::write_now(const Simulation<Dim>& simulation) {
  if (simulation.step_index() == last_step_ && count_ > 0) return;
  const auto start = std::chrono::steady_clock::now();
  Checkpoint checkpoint;
  checkpoint.case_text = case_text_;
  simulation.save_state(checkpoint.state);
  // The result as it stood after the last step seen; an output the writer added since (the
  // final one of on_finish, say) is not the checkpoint's: a restart writes it again when due.
  ResultResumePoint point = point_;
  point.grids_xml = result_.resume_point(true).grids_xml;
  point.grids_xml.resize(point.steps);
  save_resume_point(checkpoint.state, point);
  checkpoint.state.merge("run", record_);
  write_checkpoint(path_, checkpoint);
  const auto end = std::chrono::steady_clock::now();
  seconds_ += std::chrono::duration<double>(end - start).count();
  last_wall_ = end;
  last_step_ = simulation.step_index();
  ++count_;
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path_, error);
  bytes_ = error ? 0 : size;
}

template class CheckpointWriter<1>;
template class CheckpointWriter<2>;
template class CheckpointWriter<3>;

}  // namespace shard
