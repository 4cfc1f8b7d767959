#include "dry_run.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <string>

#include "shard/fe/fe_parts.hpp"
#include "shard/monitoring/progress_reporter.hpp"
#include "shard/preprocessor/available_memory.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/preprocessor/memory_check.hpp"
#include "shard/preprocessor/run_estimate.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard::cli {

namespace {

using Clock = std::chrono::steady_clock;

/// At most this many steps, and no more than kSampleSeconds of them, are timed.
constexpr int kSampleSteps = 5;
constexpr double kSampleSeconds = 2.0;

struct Sample {
  double particles = 0.0;  ///< the work units: particles and FE elements
  long steps = 0;
  double setup_seconds = 0.0;  ///< building the model and the Simulation
  double step_seconds = 0.0;
  double mean_time_step = 0.0;  ///< s, over the timed steps
  double rate() const { return particles * static_cast<double>(steps) / step_seconds; }
};

template <int Dim>
Sample time_steps(const CaseSpec& spec) {
  const auto start = Clock::now();
  Simulation<Dim> simulation(build_model<Dim>(spec));
  const auto built = Clock::now();
  Sample sample;
  sample.particles = static_cast<double>(simulation.particles().size());
  if constexpr (Dim == 3)
    for (const HexSolid& part : simulation.template package<FeParts>().parts())
      sample.particles += static_cast<double>(part.mesh().element_count());
  sample.setup_seconds = std::chrono::duration<double>(built - start).count();
  while (sample.steps < kSampleSteps && !simulation.finished() &&
         (sample.steps == 0 || sample.step_seconds < kSampleSeconds)) {
    simulation.step();
    ++sample.steps;
    sample.step_seconds = std::chrono::duration<double>(Clock::now() - built).count();
  }
  if (sample.steps > 0) sample.mean_time_step = simulation.time() / sample.steps;
  return sample;
}

Sample time_steps(const CaseSpec& spec) {
  switch (spec.run.dimension) {
    case 1:
      return time_steps<1>(spec);
    case 2:
      return time_steps<2>(spec);
    default:
      return time_steps<3>(spec);
  }
}

/// The case with every body's spacing (and mesh size) scaled by `factor`: the coarser copy.
CaseSpec coarsened(CaseSpec spec, double factor) {
  for (BodySpec& body : spec.bodies) {
    if (body.shape.type == ShapeType::particles)
      throw std::invalid_argument("body '" + body.name +
                                  "' is a particle set, which cannot be coarsened");
    body.spacing *= factor;
    body.shape.mesh_size *= factor;
  }
  return spec;
}

/// A count as a whole number (scientific beyond 1e15).
std::string count(double n) {
  std::ostringstream text;
  if (n < 1e15)
    text << std::fixed << std::setprecision(0) << n;
  else
    text << std::setprecision(4) << n;
  return text.str();
}

std::string need_of(const CaseSpec& spec) {
  return "the case " + spec.file.filename().string();
}

}  // namespace

void check_case_memory(const CaseSpec& spec) {
  const RunEstimate estimate = estimate_run(spec);
  check_memory(
      {need_of(spec), estimate.particles, estimate.memory_bytes, estimate.bytes_per_particle()},
      available_memory_bytes());
}

int dry_run(const CaseSpec& spec, std::ostream& out) {
  const RunEstimate e = estimate_run(spec);
  const std::optional<double> available = available_memory_bytes();
  const bool fits = !available || e.memory_bytes <= *available;
  const auto row = [&](const std::string& label) -> std::ostream& {
    return out << "  " << std::left << std::setw(21) << label << std::right;
  };
  out << std::setprecision(4);
  out << "Estimate of " << (spec.title.empty() ? spec.file.filename().string() : spec.title) << " ("
      << e.dimension << "D, " << kFormulationNames.name(spec.run.formulation)
      << "; dry run: nothing is written)\n";
  for (const BodyEstimate& body : e.bodies) {
    if (body.elements > 0.0)
      row("body " + body.name) << count(body.elements) << " hexahedra, " << count(body.nodes)
                               << " nodes (" << body.basis << "), edge " << body.spacing << " m\n";
    else
      row("body " + body.name) << count(body.particles) << " particles (" << body.basis
                               << "), spacing " << body.spacing << " m\n";
  }
  row("particles") << count(e.particles) << "\n";
  if (e.fe_elements > 0.0)
    row("FE elements") << count(e.fe_elements) << " hexahedra, " << count(e.fe_nodes) << " nodes\n";
  row("neighbours") << e.neighbours << " per particle (interior: B (kappa eta (1 + skin))^"
                    << e.dimension << " - 1)\n";
  row("memory") << format_bytes(e.memory_bytes) << " (" << e.bytes_per_particle()
                << " bytes a particle: fields " << e.field_bytes << ", pairs and arrays "
                << e.other_bytes << (e.bonds ? " with the bonds of damage" : "")
                << (e.fe_elements > 0.0 ? "; FE elements and nodes beside" : "") << "), "
                << (available ? format_bytes(*available) + " available"
                              : std::string("available memory unknown (no MemAvailable)"))
                << (fits ? "" : ": shard run would refuse it") << "\n";
  std::ostringstream speeds;
  speeds << std::setprecision(4);
  for (std::size_t k = 0; k < e.bodies.size(); ++k)
    speeds << (k ? ", " : "") << e.bodies[k].sound_speed;
  row("first time step") << e.first_time_step << " s (cfl h / c0"
                         << (e.fe_elements > 0.0 ? "; FE elements 0.9 l / c0" : "")
                         << ", c0 = " << speeds.str() << " m/s"
                         << (spec.run.max_time_step > 0.0 ? ", capped" : "") << ")\n";
  row("output") << count(e.output_steps) << " output steps, " << format_bytes(e.output_bytes)
                << " (" << e.field_bytes << " bytes a particle a step)\n";

  const std::string max_steps =
      spec.run.max_steps > 0 ? ", run.max_steps " + std::to_string(spec.run.max_steps) : "";
  // The end time is the cap of a run that run.stop_when may end earlier.
  const std::string cap =
      spec.run.stop_when ? "; the cap: run.stop_when may end the run earlier" : "";
  const auto steps_to = [&](double dt) {
    double steps = std::ceil(spec.run.end_time / dt);
    if (spec.run.max_steps > 0) steps = std::min(steps, static_cast<double>(spec.run.max_steps));
    return steps;
  };

  // The rough wall time: a few steps of the model itself, or of a coarser copy, timed.
  std::string basis;
  std::optional<Sample> sample;
  double factor = 1.0;
  try {
    if (fits && e.particles + e.fe_elements <= kSampledModelParticles) {
      sample = time_steps(spec);
      basis = "the model";
    } else {
      factor = std::pow((e.particles + e.fe_elements) / kSubsetParticles, 1.0 / e.dimension);
      std::ostringstream what;
      what << std::setprecision(3) << "a coarser copy at " << factor << " times the spacing";
      sample = time_steps(coarsened(spec, factor));
      basis = what.str();
    }
  } catch (const std::exception& error) {
    row("steps") << count(e.steps) << " to t = " << spec.run.end_time
                 << " s (the Courant limit at rest" << max_steps << cap << ")\n";
    row("wall time") << "not measured: " << error.what() << "\n";
    return 0;
  }
  // The steps the sample took (contact, the formulation's own limits, the first compression)
  // are shorter than the Courant limit at rest; dt scales with h, so with the spacing.
  const double sampled_dt = sample->mean_time_step / factor;
  const double steps = sampled_dt > 0.0 ? steps_to(sampled_dt) : e.steps;
  row("steps") << count(steps) << " to t = " << spec.run.end_time << " s (dt " << sampled_dt
               << " s: the mean of the first " << sample->steps << " steps of " << basis;
  if (factor != 1.0)
    out << ", divided by " << std::setprecision(3) << factor << std::setprecision(4);
  out << "; the Courant limit at rest, " << e.first_time_step << " s, gives " << count(e.steps)
      << max_steps << cap << ")\n";
  const double rate = sample->rate();
  // The work of a step: the particles and the FE elements, each counted as one (the timed
  // sample has both in about the same proportion). The setup (the fill, the first pair list)
  // grows with them as the steps do.
  const double work = e.particles + e.fe_elements;
  const std::string units = e.fe_elements > 0.0 ? "particles and elements" : "particles";
  const double wall = steps * work / rate + sample->setup_seconds * work / sample->particles;
  row("wall time") << "about " << format_duration(wall) << " on " << omp_get_max_threads()
                   << " thread" << (omp_get_max_threads() == 1 ? "" : "s") << " (" << count(steps)
                   << " steps x " << count(work) << " " << units << " at " << rate << " " << units
                   << " x steps/s, timed on " << sample->steps << " steps of " << basis << ", "
                   << count(sample->particles) << " " << units << ", and its setup time, "
                   << format_duration(sample->setup_seconds) << ", scaled alike)\n";
  return 0;
}

}  // namespace shard::cli
