#include "shard/monitoring/progress_stream.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <utility>

#include "shard/contact/body_contact.hpp"
#include "shard/core/extent_units.hpp"
#include "shard/core/time_step_vote.hpp"
#include "shard/formulations/formulation_kind.hpp"

namespace shard {

namespace {

// Keys in the order they are written (the format's order), for a person reading the stream.
using json = nlohmann::ordered_json;

/// A JSON number, or null for NaN and infinities (which JSON has no numbers for).
json number(double value) {
  return std::isfinite(value) ? json(value) : json(nullptr);
}

/// One event as one line, flushed, so that a reader sees it at once. A path or text that is not
/// valid UTF-8 has its bad bytes replaced (U+FFFD) rather than ending the run.
void write_line(std::ostream& out, const json& event) {
  out << event.dump(-1, ' ', false, json::error_handler_t::replace) << '\n';
  out.flush();
}

/// The `units` object of the start event: extensive units per metre in 2D and per square metre
/// in 1D (core/extent_units.hpp).
json units(int dim) {
  return {{"t", "s"},
          {"dt", "s"},
          {"energy", unit_in_dimension("J", dim)},
          {"momentum", unit_in_dimension("kg m/s", dim)},
          {"force", unit_in_dimension("N", dim)},
          {"wall", "s"}};
}

/// Each body's name, particle count and material (that of its first particle).
template <int Dim>
json bodies(const Simulation<Dim>& simulation) {
  const Model<Dim>& model = simulation.model();
  const Particles<Dim>& p = simulation.particles();
  std::vector<long> count(model.body_names.size(), 0);
  std::vector<int> material(model.body_names.size(), -1);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto b = static_cast<std::size_t>(p.body[i]);
    if (b >= count.size()) continue;
    ++count[b];
    if (material[b] < 0) material[b] = p.material[i];
  }
  json list = json::array();
  for (std::size_t b = 0; b < model.body_names.size(); ++b) {
    const int m = material[b];
    list.push_back({{"name", model.body_names[b]},
                    {"particles", count[b]},
                    {"material", m >= 0 && static_cast<std::size_t>(m) < model.materials.size()
                                     ? json(model.materials[static_cast<std::size_t>(m)].name)
                                     : json(nullptr)}});
  }
  return list;
}

/// Sum of the magnitudes of the forces (N) between the bodies in contact and of the rigid planes
/// and surfaces on the bodies over the last step; null for a model with none of them.
template <int Dim>
json contact_force(const Simulation<Dim>& simulation) {
  const auto contacts = simulation.template package<BodyContact<Dim>>().interaction_forces();
  const auto planes = simulation.plane_forces();
  const auto surfaces = simulation.surface_forces();
  if (contacts.empty() && planes.empty() && surfaces.empty()) return nullptr;
  double sum = 0.0;
  for (const auto forces : {contacts, planes, surfaces})
    for (const Vec<Dim>& f : forces)
      sum += f.norm();
  return number(sum);
}

/// Relative change of a conserved quantity, against `scale` when the initial value is ~0 (as
/// the summary of `shard run` and the energy guard measure it).
double relative_change(double initial, double now, double scale) {
  const double reference = std::max(std::abs(initial), scale);
  return reference > 0 ? (now - initial) / reference : 0.0;
}

}  // namespace

template <int Dim>
ProgressStream<Dim>::ProgressStream(std::ostream& out, double interval_seconds,
                                    ProgressStreamRun run, const ResultWriter<Dim>* writer,
                                    const CheckpointWriter<Dim>* checkpoints)
    : out_(out),
      interval_(interval_seconds),
      run_(std::move(run)),
      writer_(writer),
      checkpoints_(checkpoints),
      outputs_reported_(writer ? writer->steps_written() : 0),
      checkpoints_reported_(checkpoints ? checkpoints->count() : 0) {}

template <int Dim>
double ProgressStream<Dim>::elapsed_seconds() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

template <int Dim>
double ProgressStream<Dim>::particle_steps_per_second(const Simulation<Dim>& simulation) const {
  const double elapsed = elapsed_seconds();
  const double steps = static_cast<double>(simulation.step_index() - start_step_);
  return elapsed > 0 ? steps * static_cast<double>(simulation.particles().size()) / elapsed : 0.0;
}

template <int Dim>
void ProgressStream<Dim>::on_start(const Simulation<Dim>& simulation) {
  start_ = last_step_event_ = Clock::now();
  start_step_ = simulation.step_index();
  const double end = simulation.model().end_time;
  start_fraction_ = end > 0 ? simulation.time() / end : 0.0;
  reference_ = run_.reference ? *run_.reference : simulation.diagnostics();
  energy_scale_ = reference_.kinetic_energy + std::abs(reference_.internal_energy) +
                  std::abs(reference_.potential_energy);
  write_line(
      out_,
      {{"event", "start"},
       {"version", kProgressStreamVersion},
       {"case", run_.case_file.string()},
       {"title", simulation.model().title},
       {"dimension", Dim},
       {"formulation", kFormulationNames.name(simulation.model().formulation)},
       {"particles", simulation.particles().size()},
       {"bodies", bodies(simulation)},
       {"end_time", number(end)},
       {"max_steps",
        simulation.model().max_steps > 0 ? json(simulation.model().max_steps) : json(nullptr)},
       {"result", run_.result.string()},
       {"restart_of", run_.restart_of.empty() ? json(nullptr) : json(run_.restart_of.string())},
       {"step", simulation.step_index()},
       {"t", number(simulation.time())},
       {"units", units(Dim)}});
  started_ = true;
  for (std::string& message : pending_warnings_)
    write_line(out_, {{"event", "warning"}, {"message", std::move(message)}});
  pending_warnings_.clear();
  write_step(simulation);
  write_new_files(simulation);
}

template <int Dim>
void ProgressStream<Dim>::on_step(const Simulation<Dim>& simulation) {
  // The last step's event before its output event (the run loop's on_finish follows).
  const auto now = Clock::now();
  if (std::chrono::duration<double>(now - last_step_event_).count() >= interval_ ||
      simulation.finished()) {
    last_step_event_ = now;
    write_step(simulation);
  }
  write_new_files(simulation);
}

template <int Dim>
void ProgressStream<Dim>::on_finish(const Simulation<Dim>& simulation, const RunOutcome& outcome) {
  if (last_step_reported_ != simulation.step_index()) write_step(simulation);
  write_new_files(simulation);
  json finish = {{"event", "finish"},
                 {"status", outcome.status_text()},
                 {"exit_code", outcome.exit_code()},
                 {"steps", simulation.step_index()},
                 {"t", number(simulation.time())},
                 {"wall", number(elapsed_seconds())},
                 {"particle_steps_per_second", number(particle_steps_per_second(simulation))},
                 {"output_steps", writer_ ? json(writer_->steps_written()) : json(nullptr)},
                 {"result", run_.result.string()}};
  // A completed run of a case with [run].stop_when: how it ended by the criterion, or why not.
  if (outcome.completed() && !outcome.reason.empty()) finish["end"] = outcome.reason;
  write_line(out_, finish);
  finished_ = true;
}

template <int Dim>
void ProgressStream<Dim>::warn(std::string message) {
  if (!started_) {
    pending_warnings_.push_back(std::move(message));
    return;
  }
  write_line(out_, {{"event", "warning"}, {"message", std::move(message)}});
}

template <int Dim>
void ProgressStream<Dim>::write_step(const Simulation<Dim>& simulation) {
  last_step_reported_ = simulation.step_index();
  const Diagnostics d = simulation.diagnostics();
  // The part of the diagnostics' potential energy that the contacts store (body and crack
  // contact); the rest is the gravitational potential.
  double contact = 0.0;
  for (const auto& package : simulation.packages())
    contact += package->potential_energy();
  const double end = simulation.model().end_time;
  const double fraction = end > 0 ? simulation.time() / end : 0.0;
  const double elapsed = elapsed_seconds();
  const double done = fraction - start_fraction_;
  const double eta = done > 0 ? elapsed * (1.0 - fraction) / done : NAN;
  const TimeStepVote& vote = simulation.last_vote();
  json momentum = json::array();
  for (int k = 0; k < Dim; ++k)
    momentum.push_back(number(d.momentum[static_cast<std::size_t>(k)]));
  write_line(out_,
             {{"event", "step"},
              {"step", d.step},
              {"t", number(d.time)},
              {"dt", number(d.dt)},
              {"limiter", time_step_limit_name(vote.limit)},
              {"limiter_particle", vote.particle_id >= 0 ? json(vote.particle_id) : json(nullptr)},
              {"fraction", number(fraction)},
              {"wall", number(elapsed)},
              {"eta", number(eta)},
              {"particle_steps_per_second", number(particle_steps_per_second(simulation))},
              {"energy",
               {{"kinetic", number(d.kinetic_energy)},
                {"internal", number(d.internal_energy)},
                {"contact", number(contact)},
                {"potential", number(d.potential_energy - contact)},
                {"total", number(d.total_energy())},
                {"boundary_work", number(d.boundary_work)},
                {"relative_error", number(relative_change(reference_.energy_balance(),
                                                          d.energy_balance(), energy_scale_))}}},
              {"momentum", momentum},
              {"mass", number(d.mass)},
              {"contact_force", contact_force(simulation)}});
}

template <int Dim>
void ProgressStream<Dim>::write_new_files(const Simulation<Dim>& simulation) {
  if (writer_)
    for (; outputs_reported_ < writer_->steps_written(); ++outputs_reported_)
      write_line(out_, {{"event", "output"},
                        {"output_step", outputs_reported_},
                        {"step", simulation.step_index()},
                        {"t", number(simulation.time())},
                        {"result", run_.result.string()}});
  if (checkpoints_ && checkpoints_->count() > checkpoints_reported_) {
    checkpoints_reported_ = checkpoints_->count();
    write_line(out_, {{"event", "checkpoint"},
                      {"step", simulation.step_index()},
                      {"t", number(simulation.time())},
                      {"path", checkpoints_->path().string()}});
  }
}

void write_progress_error(std::ostream& out, std::string_view message, int exit_code) {
  write_line(out, {{"event", "error"}, {"message", message}, {"exit_code", exit_code}});
}

template class ProgressStream<1>;
template class ProgressStream<2>;
template class ProgressStream<3>;

}  // namespace shard
