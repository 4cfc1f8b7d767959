#include "run_command.hpp"

#include "interrupt_signals.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "dry_run.hpp"
#include "restart.hpp"
#include "shard/case/case_error.hpp"
#include "shard/case/case_reader.hpp"
#include "shard/case/flaw_seeds.hpp"
#include "shard/case/smoothing_length_choice.hpp"
#include "shard/case/viscosity_choice.hpp"
#include "shard/contact/body_contact.hpp"
#include "shard/core/extent_units.hpp"
#include "shard/io/checkpoint_writer.hpp"
#include "shard/io/result_writer.hpp"
#include "shard/monitoring/progress_reporter.hpp"
#include "shard/monitoring/progress_stream.hpp"
#include "shard/monitoring/time_step_tally.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/run.hpp"
#include "shard_version.hpp"

namespace shard::cli {

namespace {

/// The head of each RunStatus's text in the result (run_outcome.hpp), for the closing line.
constexpr const char* kRunStatusWords[] = {"running", "completed", "stopped by a guard",
                                           "interrupted", "failed"};

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The JSON side of a run with --progress json (docs/progress-stream.md): the stream's stdout,
/// the warnings printed before its observer exists, and whether its `finish` event has ended the
/// stream (else an error that ends `shard run` writes the `error` event).
struct JsonProgress {
  std::ostream& out;
  std::vector<std::string> warnings;
  bool finished = false;
};

/// Relative change of a conserved quantity, against `scale` when the initial value is ~0.
double relative_change(double initial, double final_value, double scale) {
  const double reference = std::max(std::abs(initial), scale);
  return reference > 0 ? (final_value - initial) / reference : 0.0;
}

/// The run summary's momentum lines (Diagnostics::external_impulse): the balance
/// max_d |dP_d - J_d| / max(sum m|v|) over the directions that have no symmetry plane across them,
/// and the external impulse J when there is one.
struct MomentumBalance {
  double error = 0.0;               ///< relative to max(sum m|v|) at the start and the end
  std::array<double, 3> impulse{};  ///< kg m/s, J over the run
  int dimension = 3;
  std::string symmetric_axes;  ///< "x", "xy": not in the balance
};

template <int Dim>
MomentumBalance momentum_balance(const Diagnostics& initial, const Diagnostics& final_state,
                                 const Model<Dim>& model) {
  MomentumBalance balance;
  balance.dimension = Dim;
  const double scale = std::max({initial.momentum_scale, final_state.momentum_scale, 1e-300});
  const char* axes = "xyz";
  for (int d = 0; d < Dim; ++d) {
    balance.impulse[d] = final_state.external_impulse[d] - initial.external_impulse[d];
    const bool mirrored = std::any_of(
        model.symmetry_planes.begin(), model.symmetry_planes.end(),
        [&](const SymmetryPlane<Dim>& plane) { return std::abs(plane.normal[d]) > 1e-12; });
    if (mirrored) {
      balance.symmetric_axes += axes[d];
      continue;
    }
    const double dp = final_state.momentum[d] - initial.momentum[d] - balance.impulse[d];
    balance.error = std::max(balance.error, std::abs(dp) / scale);
  }
  return balance;
}

void print_momentum_balance(std::ostream& out, const MomentumBalance& balance,
                            std::string_view unit) {
  const bool pushed = std::any_of(balance.impulse.begin(), balance.impulse.end(),
                                  [](double j) { return j != 0.0; });
  if (pushed) {
    out << "  external impulse     (";
    for (int d = 0; d < balance.dimension; ++d)
      out << (d ? ", " : "") << balance.impulse[d];
    out << ") " << unit << " (rigid walls, prescribed velocities and gravity)\n";
  }
  out << "  " << std::left << std::setw(21) << (pushed ? "momentum balance" : "momentum change")
      << std::right << balance.error << " (relative to sum m|v|"
      << (pushed ? "; the change less the external impulse" : "");
  if (balance.symmetric_axes.size() == static_cast<std::size_t>(balance.dimension))
    out << "; every direction has a symmetry plane across it: none conserved";
  else if (!balance.symmetric_axes.empty())
    out << "; not along " << balance.symmetric_axes << ", across a symmetry plane";
  out << ")\n";
}

/// The run summary's dissipation line (simulation/energy_channels.hpp), over the run: the plastic
/// work, and the artificial viscosity's and the hourglass control's work each as a share of the
/// plastic work (or, where nothing yielded, of `energy_scale`, the initial energy); nothing when
/// all three are zero.
void print_dissipation(std::ostream& out, const Diagnostics& initial,
                       const Diagnostics& final_state, double energy_scale, std::string_view unit) {
  const double plastic = final_state.plastic_work - initial.plastic_work;
  const double viscous = final_state.viscous_work - initial.viscous_work;
  const double hourglass = final_state.hourglass_work - initial.hourglass_work;
  if (plastic == 0.0 && viscous == 0.0 && hourglass == 0.0) return;
  const double reference = plastic > 0.0 ? plastic : energy_scale;
  const char* of = plastic > 0.0 ? " % of the plastic work)" : " % of the initial energy)";
  const auto share = [&](double work) {
    std::ostringstream text;
    text << std::setprecision(3) << (reference > 0.0 ? 100.0 * work / reference : 0.0);
    return text.str();
  };
  const std::string label = "dissipation (" + std::string(unit) + ")";
  out << "  " << std::left << std::setw(21) << label << std::right << "plastic " << plastic
      << ", viscous " << viscous << " (" << share(viscous) << of << ", hourglass " << hourglass
      << " (" << share(hourglass) << of << "\n";
}

template <int Dim>
int run_dimension(const CaseSpec& spec, const std::string& case_text,
                  const std::filesystem::path& directory, const RunOptions& options,
                  const RestartPoint* restart, std::ostream& out, std::ostream& err,
                  JsonProgress* json) {
  // What each material's elastic_constants resolved to, converted once (case/material_reader).
  for (const MaterialSpec& material : spec.materials)
    if (material.elastic)
      err << "shard: material " << material.name << ": E = " << material.elastic->youngs_modulus()
          << " Pa, nu = " << material.elastic->poisson_ratio()
          << ", K = " << material.elastic->bulk_modulus
          << " Pa, G = " << material.elastic->shear_modulus << " Pa (elastic_constants)\n";
  BuildReport built;
  Simulation<Dim> simulation(build_model<Dim>(spec, &built));
  // What each relaxed fill measured (relaxation_report.hpp), as `shard fill` prints it.
  for (const BuildReport::Relaxation& relaxed : built.relaxations) {
    const RelaxationReport& r = relaxed.report;
    err << "shard: body " << relaxed.body << ": relaxed fill, " << r.iterations
        << " iterations (residual " << r.residual_before << " -> " << r.residual_after
        << "), outer layer's surface error RMS " << r.surface_before.rms << " -> "
        << r.surface_after.rms << " spacings (max " << r.surface_before.max << " -> "
        << r.surface_after.max << "), kernel volume error " << r.volume_error
        << " before scaling to the shape's volume, " << r.seconds << " s\n";
  }
  for (const std::string& note : built.notes)
    err << "shard: " << note << "\n";
  const Diagnostics initial = simulation.diagnostics();
  // What the stream's start event names (progress_stream.hpp); its reference is the model at
  // t = 0, as the summary's.
  const auto stream_run = [&](const std::filesystem::path& result) {
    return ProgressStreamRun{spec.file, result,
                             restart ? checkpoint_path(restart->result) : std::filesystem::path(),
                             initial};
  };
  if (restart) {
    simulation.restore_state(restart->checkpoint.state);
    if (simulation.finished() && restart->result_completed) {
      out << "shard: " << restart->result.string() << " is complete at step "
          << simulation.step_index() << " (t = " << simulation.time()
          << " s) under this case's end time and step limit: nothing to do\n";
      const std::string end = simulation.end_reason();  // [run].stop_when
      if (!end.empty()) out << "shard: ended: " << end << "\n";
      if (json) {  // a run of no steps: start, its one step event, finish
        ProgressStream<Dim> stream(json->out, 0.0, stream_run(restart->result), nullptr, nullptr);
        for (std::string& warning : json->warnings)
          stream.warn(std::move(warning));
        stream.on_start(simulation);
        stream.on_finish(simulation, RunOutcome{RunStatus::completed, end, 0});
        json->finished = true;
      }
      return 0;
    }
  }
  // What each contact resolved to (the rule's stiffness is not in the case), before the run.
  const auto& bodies = simulation.model().body_names;
  for (const ContactInteraction& c :
       simulation.template package<BodyContact<Dim>>().interactions()) {
    err << "shard: contact " << bodies[c.body_a] << " / " << bodies[c.body_b]
        << ": stiffness K = " << c.potential.stiffness << " Pa"
        << (c.stiffness_from_rule ? " (rule: rho c^2 / (n (n - 1) lambda))" : "")
        << ", exponent n = " << c.potential.exponent << ", spacing dp = " << c.spacing
        << " m, reach " << 2.0 * c.smoothing_length << " m";
    if (c.friction.active())
      err << ", friction mu_s = " << c.friction.static_coefficient
          << ", mu_d = " << c.friction.dynamic_coefficient;
    err << "\n";
  }

  // The fields [output] selects must be ones this run writes, before any file is made.
  if (!spec.output.fields.empty()) {
    const std::vector<std::string> available = ResultWriter<Dim>::available_fields(simulation);
    for (std::size_t k = 0; k < spec.output.fields.size(); ++k) {
      const std::string& name = spec.output.fields[k];
      if (std::find(available.begin(), available.end(), name) != available.end()) continue;
      std::string list;
      for (const std::string& field : available)
        list += (list.empty() ? "" : ", ") + field;
      const SourcePosition& where = spec.output.field_positions.at(k);
      throw CaseError(where.file, where.line, where.column,
                      "output.fields[" + std::to_string(k) + "]",
                      "this run has no particle field \"" + name + "\"; its fields are " + list);
    }
  }
  std::unique_ptr<ResultWriter<Dim>> result =
      restart
          ? std::make_unique<ResultWriter<Dim>>(restart->result, spec.output.interval, spec.title,
                                                restart->resume)
          : std::make_unique<ResultWriter<Dim>>(directory, spec.output.name, spec.output.interval,
                                                spec.title, case_text, options.overwrite);
  ResultWriter<Dim>& writer = *result;
  if (spec.output.diagnostics_interval)
    writer.set_diagnostics_interval(*spec.output.diagnostics_interval);
  writer.select_fields(spec.output.fields);
  if (restart)
    writer.record_restart(restart_line(*restart, options.command_line, omp_get_max_threads()));
  else
    writer.write_provenance(
        {kShardVersion, kShardCommit, options.command_line, omp_get_max_threads(), {}});
  // Checkpoints (restart.hpp); a fresh result's stale checkpoint goes.
  const std::filesystem::path checkpoint_file = checkpoint_path(writer.h5_path());
  if (!restart) std::filesystem::remove(checkpoint_file);
  std::optional<CheckpointWriter<Dim>> checkpoints;
  if (const auto& interval = spec.output.checkpoint_interval)
    checkpoints.emplace(checkpoint_file, case_text, interval->seconds, interval->wall_clock, writer,
                        restart_record(spec.file, options.seed_offset, omp_get_max_threads()));
  // With --progress json the text lines are those of -q (the first and the last), on stderr.
  ProgressReporter<Dim> progress(err, options.quiet || json ? 1e30
                                                            : options.progress_interval.value_or(
                                                                  spec.output.progress_interval));
  TimeStepTallyObserver<Dim> limits;
  std::vector<Observer<Dim>*> observers{&writer};
  if (checkpoints) observers.push_back(&*checkpoints);  // after the writer (checkpoint_writer.hpp)
  observers.push_back(&progress);
  observers.push_back(&limits);
  // The JSON stream last, after the writers whose files it reports (progress_stream.hpp).
  std::optional<ProgressStream<Dim>> stream;
  if (json) {
    stream.emplace(json->out, options.progress_interval.value_or(0.5), stream_run(writer.h5_path()),
                   &writer, checkpoints ? &*checkpoints : nullptr);
    for (std::string& warning : json->warnings)
      stream->warn(std::move(warning));
    observers.push_back(&*stream);
  }
  RunOutcome outcome;
  {
    const InterruptSignals interrupts;
    try {
      outcome = run(simulation, std::span<Observer<Dim>* const>(observers), interrupts.flag());
    } catch (...) {
      // An error in the run loop was told to the observers (a `finish` event, "failed: ...")
      // unless it came from an on_start.
      if (stream) json->finished = stream->finished();
      throw;
    }
  }
  if (json) json->finished = true;
  const int exit_code = outcome.exit_code();
  if (outcome.status == RunStatus::stopped_by_guard) {
    err << "shard: stopped by a guard: " << outcome.reason << "\n";
  } else if (outcome.status == RunStatus::interrupted) {
    err << "shard: interrupted by " << outcome.reason << " after step " << simulation.step_index()
        << " at t = " << simulation.time() << " s\n";
  } else if (!outcome.reason.empty()) {  // completed, with [run].stop_when
    err << "shard: ended: " << outcome.reason << "\n";
  }
  if (!outcome.completed())
    err << "shard: the last state is output step " << writer.steps_written() - 1 << " of "
        << writer.h5_path().string() << ", marked '"
        << kRunStatusWords[static_cast<int>(outcome.status)] << "'\n";

  const Diagnostics final_state = simulation.diagnostics();
  const double energy_scale = initial.kinetic_energy + std::abs(initial.internal_energy) +
                              std::abs(initial.potential_energy);
  // The momentum balance: the change less the external impulse of walls, prescribed velocities
  // and gravity, along the directions that have no symmetry plane across them (its mirror images
  // push on the bodies: the momentum along its normal is not conserved).
  const MomentumBalance momentum = momentum_balance<Dim>(initial, final_state, simulation.model());

  out << "Summary of " << (spec.title.empty() ? spec.file.filename().string() : spec.title) << "\n";
  out << "  particles            " << simulation.particles().size() << " (" << Dim << "D)\n";
  out << "  steps                " << simulation.step_index() << " to t = " << simulation.time()
      << " s\n";
  if (outcome.completed() && !outcome.reason.empty())  // [run].stop_when
    out << "  ended                " << outcome.reason << "\n";
  out << "  time step set by     " << limits.tally().summary() << "\n";
  for (const RunCounter& counter : simulation.counters())
    out << "  " << std::left << std::setw(21) << counter.label << std::right << counter.value
        << "\n";
  out << "  wall clock           " << format_duration(progress.elapsed_seconds()) << ", "
      << progress.particle_steps_per_second(simulation) << " particle-steps/s\n";
  const std::string energy_label = "energy (" + std::string(unit_in_dimension("J", Dim)) + ")";
  out << "  " << std::left << std::setw(21) << energy_label << std::right << "kinetic "
      << final_state.kinetic_energy << ", internal " << final_state.internal_energy;
  if (final_state.potential_energy != 0.0 || initial.potential_energy != 0.0)
    out << ", potential " << final_state.potential_energy;
  out << ", total " << final_state.total_energy() << "\n";
  print_dissipation(out, initial, final_state, energy_scale, unit_in_dimension("J", Dim));
  // Walls and prescribed velocities that do work: the balance is E - W_b (constraint_work.hpp).
  const double work = final_state.boundary_work - initial.boundary_work;
  if (work != 0.0) {
    out << "  boundary work        " << work << " (rigid walls and prescribed velocities)\n";
    out << "  energy balance       "
        << relative_change(initial.energy_balance(), final_state.energy_balance(), energy_scale)
        << " (relative change of E less the boundary work)\n";
  } else {
    out << "  total energy change  "
        << relative_change(initial.total_energy(), final_state.total_energy(), energy_scale)
        << " (relative)\n";
  }
  print_momentum_balance(out, momentum, unit_in_dimension("kg m/s", Dim));
  out << "  mass change          " << relative_change(initial.mass, final_state.mass, initial.mass)
      << " (relative)\n";
  if (checkpoints)
    out << "  checkpoints          " << checkpoints->count() << " written to "
        << checkpoints->path().filename().string() << " (" << checkpoints->bytes() / 1e6
        << " MB each), " << checkpoints->seconds_writing() << " s writing\n";
  out << "  result               " << writer.h5_path().string() << "\n";
  out << "  ParaView             " << writer.xdmf_path().string() << "\n";
  return exit_code;
}

/// run_dimension<Dim> for the case's dimension.
int run_dimension(const CaseSpec& spec, const std::string& case_text,
                  const std::filesystem::path& directory, const RunOptions& options,
                  const RestartPoint* restart, std::ostream& out, std::ostream& err,
                  JsonProgress* json) {
  switch (spec.run.dimension) {
    case 1:
      return run_dimension<1>(spec, case_text, directory, options, restart, out, err, json);
    case 2:
      return run_dimension<2>(spec, case_text, directory, options, restart, out, err, json);
    case 3:
      return run_dimension<3>(spec, case_text, directory, options, restart, out, err, json);
  }
  return 2;
}

int restart_with(const RunOptions& options, std::ostream& out, std::ostream& err,
                 JsonProgress* json);

/// A warning on stderr, and as a `warning` event of the JSON stream.
void warn(std::ostream& err, JsonProgress* json, const std::string& message) {
  err << "shard: warning: " << message << "\n";
  if (json) json->warnings.push_back(message);
}

/// Warns of each FE body that no [[contacts]] entry pairs with an SPH body, in a case that has
/// SPH bodies: the two move as if the other were not there.
void warn_unmet_fe_bodies(const CaseSpec& spec, const std::filesystem::path& case_file,
                          std::ostream& err, JsonProgress* json) {
  const bool has_sph = std::any_of(spec.bodies.begin(), spec.bodies.end(), [&](const BodySpec& b) {
    return b.discretisation == Discretisation::sph;
  });
  if (!has_sph) return;
  for (const BodySpec& body : spec.bodies) {
    if (body.discretisation != Discretisation::fe) continue;
    const bool met = std::any_of(spec.contacts.begin(), spec.contacts.end(), [&](const auto& c) {
      return std::any_of(c.pairs.begin(), c.pairs.end(), [&](const auto& pair) {
        return (pair.first == body.name && !is_fe_body(spec, pair.second)) ||
               (pair.second == body.name && !is_fe_body(spec, pair.first));
      });
    });
    if (!met)
      warn(err, json,
           case_file.string() + ": the FE body '" + body.name + "'" +
               " meets no SPH body (no [[contacts]] entry names it with one): they move as if "
               "the other were not there");
  }
}

/// `shard run CASE` with the JSON stream's side (null for --progress text).
int run_with(const RunOptions& options, std::ostream& out, std::ostream& err, JsonProgress* json) {
  if (!options.restart_result.empty()) return restart_with(options, out, err, json);
  CaseSpec spec = read_case_file(options.case_file);
  if (options.seed_offset != 0 && offset_flaw_seeds(spec, options.seed_offset) == 0)
    throw std::invalid_argument("--seed-offset: " + options.case_file.string() +
                                " has no random draw (no failure or damage model with a seed)");
  // The estimate before anything large is allocated (dry_run.hpp).
  if (options.dry_run) return dry_run(spec, out);
  if (!options.no_memory_check) check_case_memory(spec);
  const std::string case_text = read_text(options.case_file);
  if (const auto warning = smoothing_length_warning(spec.run))
    warn(err, json, options.case_file.string() + ": " + *warning);
  if (const auto warning = viscosity_warning(spec))
    warn(err, json, options.case_file.string() + ": " + *warning);
  warn_unmet_fe_bodies(spec, options.case_file, err, json);
  return run_dimension(spec, case_text, run_directory(options), options, nullptr, out, err, json);
}

/// `run` (run_with or restart_with) as --progress asks: for json, every line a person reads on
/// `err`, the stream on `out`, and an error that ends it before the stream's `finish` event
/// written as the `error` event (exit code 2 for a case file the reader refused, else 1) before
/// it goes on to main's message.
template <class Run>
int with_progress(const RunOptions& options, std::ostream& out, std::ostream& err, Run run) {
  if (options.progress == ProgressFormat::text) return run(options, out, err, nullptr);
  JsonProgress json{out, {}, false};
  try {
    return run(options, err, err, &json);
  } catch (const CaseError& error) {
    if (!json.finished) write_progress_error(out, error.what(), 2);
    throw;
  } catch (const std::exception& error) {
    if (!json.finished) write_progress_error(out, error.what(), 1);
    throw;
  }
}

}  // namespace

int run_case(const RunOptions& options, std::ostream& out, std::ostream& err) {
  return with_progress(options, out, err, run_with);
}

std::filesystem::path run_directory(const RunOptions& options) {
  return options.output_directory.empty()
             ? std::filesystem::current_path() / "runs" / options.case_file.stem()
             : options.output_directory;
}

int restart_case(const RunOptions& options, std::ostream& out, std::ostream& err) {
  return with_progress(options, out, err, restart_with);
}

namespace {

int restart_with(const RunOptions& options, std::ostream& out, std::ostream& err,
                 JsonProgress* json) {
  const RestartPoint restart = read_restart_point(options.restart_result);
  if (!options.output_directory.empty())
    throw std::invalid_argument(
        "--restart continues the result in its own directory; -o does "
        "not go with it");
  if (options.seed_offset != 0 && options.seed_offset != restart.seed_offset)
    throw std::invalid_argument("--seed-offset " + std::to_string(options.seed_offset) +
                                ": the checkpoint's run had the seed offset " +
                                std::to_string(restart.seed_offset));
  // `shard resume`: the case the checkpoint recorded, read as if from its file (whose folder
  // the case's relative paths start from).
  const bool resume = options.case_file.empty();
  const std::filesystem::path case_file = resume ? restart.case_file : options.case_file;
  const std::string case_text = resume ? restart.checkpoint.case_text : read_text(case_file);
  CaseSpec spec = resume ? read_case_string(case_text, case_file) : read_case_file(case_file);
  if (!resume) check_restart_case(restart.checkpoint.case_text, case_text, case_file);
  if (restart.seed_offset != 0) offset_flaw_seeds(spec, restart.seed_offset);
  if (spec.output.name + ".h5" != restart.result.filename().string())
    throw std::invalid_argument("--restart: the case's output.name '" + spec.output.name +
                                "' is not the result " + restart.result.filename().string());
  if (!options.no_memory_check) check_case_memory(spec);
  if (restart.threads != omp_get_max_threads())
    warn(err, json,
         "the checkpoint's run had " + std::to_string(restart.threads) + " thread(s), this one " +
             std::to_string(omp_get_max_threads()) +
             ": the result continues, but not bit for bit as the run would have");
  RunOptions restarted = options;
  restarted.seed_offset = restart.seed_offset;
  return run_dimension(spec, case_text, restart.result.parent_path(), restarted, &restart, out, err,
                       json);
}

}  // namespace

}  // namespace shard::cli
