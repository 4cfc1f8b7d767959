// The `shard` command line: run a case (or an ensemble of flaw draws, or continue one from its
// checkpoint), describe a result, export a step as CSV, report the fragments of a step (of one
// run or an ensemble), fill a geometry file with particles, list the material library.

#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "ensemble_command.hpp"
#include "fill_command.hpp"
#include "materials_command.hpp"
#include "run_command.hpp"
#include "shard/case/case_error.hpp"
#include "shard/io/csv_export.hpp"
#include "shard/io/fragment_report.hpp"
#include "shard/io/hdf5_support.hpp"
#include "shard/io/result_summary.hpp"
#include "shard_version.hpp"

namespace {
/// The command line as typed, each argument single-quoted where a shell would need it, for the
/// result's provenance (docs/results.md, "Provenance").
std::string command_line(int argc, char** argv) {
  std::string line;
  for (int k = 0; k < argc; ++k) {
    const std::string argument = argv[k];
    if (k > 0) line += ' ';
    const bool plain = !argument.empty() && argument.find_first_not_of(
                                                "abcdefghijklmnopqrstuvwxyz"
                                                "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                                "_-+=./,:@%") == std::string::npos;
    if (plain) {
      line += argument;
      continue;
    }
    line += '\'';
    for (char ch : argument) {
      if (ch == '\'')
        line += "'\\''";
      else
        line += ch;
    }
    line += '\'';
  }
  return line;
}

/// --step N|last of `command`: false (with the message on stderr) for anything else.
bool parse_step(const char* command, const std::string& text, std::optional<long>& step) {
  if (text == "last") return true;
  try {
    std::size_t used = 0;
    step = std::stol(text, &used);
    if (used == text.size()) return true;
  } catch (const std::exception&) {
  }
  std::cerr << "shard " << command << ": --step must be an integer or 'last', not '" << text
            << "'\n";
  return false;
}

/// --progress text|json and --progress-interval S of `shard run` and `shard resume`
/// (docs/progress-stream.md).
void add_progress_options(CLI::App& command, shard::cli::RunOptions& options) {
  command
      .add_option_function<std::string>(
          "--progress",
          [&options](const std::string& format) {
            options.progress = format == "json" ? shard::cli::ProgressFormat::json
                                                : shard::cli::ProgressFormat::text;
          },
          "text: progress lines on stderr (the default); json: the JSON Lines stream of "
          "docs/progress-stream.md on stdout, everything else on stderr")
      ->check(CLI::IsMember({"text", "json"}))
      ->option_text("text|json");
  command
      .add_option("--progress-interval", options.progress_interval,
                  "wall-clock seconds between progress lines or step events (default: the "
                  "case's output.progress_interval; 0.5 with --progress json)")
      ->check(CLI::NonNegativeNumber);
}
}  // namespace

int main(int argc, char** argv) {
  shard::hdf5::turn_off_error_printing();
  CLI::App app{"Shard: smoothed particle hydrodynamics for solids under impact"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("shard ") + shard::cli::kShardVersion +
                                        " (commit " + shard::cli::kShardCommit + ")");

  shard::cli::RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "Run a case file (TOML) and write its result");
  run_cmd->add_option("case", run.case_file, "case file")->required()->check(CLI::ExistingFile);
  run_cmd->add_option("-o,--output", run.output_directory,
                      "run directory (default: runs/<case name>)");
  run_cmd->add_flag("--overwrite", run.overwrite, "replace an existing result in the directory");
  run_cmd->add_flag("-q,--quiet", run.quiet, "no progress lines");
  shard::cli::EnsembleOptions ensemble;
  run_cmd->add_option("--seeds", ensemble.seeds,
                      "run an ensemble of N draws of the case's random flaws, each its own result "
                      "in DIR/draw-K/");
  run_cmd->add_option("--jobs", ensemble.jobs,
                      "with --seeds: draws run at once (default: as many as the cores)");
  run_cmd->add_option("--seed-offset", run.seed_offset,
                      "add K to every flaw seed of the case (draw K of an ensemble)");
  run_cmd->add_flag("--dry-run", run.dry_run,
                    "print the estimate (particles, neighbours, memory, steps, output size, rough "
                    "wall time) and write nothing");
  run_cmd->add_flag("--no-memory-check", run.no_memory_check,
                    "run even when the estimated memory exceeds the available memory");
  run_cmd
      ->add_option("--restart", run.restart_result,
                   "continue the result (.h5) from its checkpoint, with this case (only a "
                   "later end time or a larger step limit may differ)")
      ->check(CLI::ExistingFile);
  add_progress_options(*run_cmd, run);
  run.command_line = command_line(argc, argv);

  shard::cli::RunOptions resume;
  auto* resume_cmd = app.add_subcommand(
      "resume", "Continue a result from its checkpoint with the case the checkpoint recorded");
  resume_cmd->add_option("result", resume.restart_result, "result file (.h5)")
      ->required()
      ->check(CLI::ExistingFile);
  resume_cmd->add_flag("-q,--quiet", resume.quiet, "no progress lines");
  resume_cmd->add_flag("--no-memory-check", resume.no_memory_check,
                       "run even when the estimated memory exceeds the available memory");
  add_progress_options(*resume_cmd, resume);
  resume.command_line = run.command_line;

  std::filesystem::path info_file;
  bool info_case = false, info_quick = false;
  auto* info_cmd = app.add_subcommand("info", "Describe a result file and check every dataset");
  info_cmd->add_option("result", info_file, "result file (.h5)")
      ->required()
      ->check(CLI::ExistingFile);
  info_cmd->add_flag("--case", info_case, "print the case file the run started from, and only it");
  info_cmd->add_flag("--quick", info_quick,
                     "skip reading every dataset (metadata and diagnostics only)");

  std::filesystem::path export_file, csv_file;
  std::string export_step = "last";
  bool export_overwrite = false;
  auto* export_cmd = app.add_subcommand("export", "Export one output step as CSV");
  export_cmd->add_option("result", export_file, "result file (.h5)")
      ->required()
      ->check(CLI::ExistingFile);
  export_cmd->add_option("--step", export_step, "output step index, or 'last'");
  export_cmd->add_option("--csv", csv_file, "CSV file to write")->required();
  std::string export_table;
  export_cmd
      ->add_option("--table", export_table,
                   "write a table instead of a step: diagnostics, or interface_forces (a row at "
                   "each output step and each [output].diagnostics_interval)")
      ->check(CLI::IsMember({"diagnostics", "interface_forces"}));
  export_cmd->add_flag("--overwrite", export_overwrite, "replace an existing CSV file");
  std::string export_fe_part;
  bool export_elements = false;
  export_cmd->add_option("--fe-part", export_fe_part,
                         "write this FE part's nodes (or, with --elements, its hexahedra) "
                         "instead of the particles");
  export_cmd->add_flag("--elements", export_elements,
                       "with --fe-part: one row per hexahedron (its nodes and element fields)");

  std::vector<std::filesystem::path> fragments_files;
  std::string fragments_step = "last";
  shard::FragmentReportOptions fragments;
  auto* fragments_cmd = app.add_subcommand(
      "fragments",
      "Print the fragments of one output step of a run with damage, or of an ensemble of runs");
  fragments_cmd
      ->add_option("results", fragments_files,
                   "result file (.h5); several: the runs of an ensemble (shard run --seeds)")
      ->required()
      ->check(CLI::ExistingFile);
  fragments_cmd->add_option("--step", fragments_step, "output step index, or 'last'");
  fragments_cmd->add_option("--min-particles", fragments.min_particles,
                            "leave fragments of fewer particles out of the Mott fit (default 1)");
  fragments_cmd->add_option(
      "--body", fragments.body,
      "only the fragments of this body: its name, or its index (the field 'body')");
  fragments_cmd->add_option("--rows", fragments.rows,
                            "fragment rows to print, heaviest first (default 20; 0: all)");

  shard::cli::FillOptions fill;
  auto* fill_cmd = shard::cli::add_fill_command(app, fill);

  std::optional<std::string> material_name;
  auto* materials_cmd =
      app.add_subcommand("materials", "List the material presets, or one preset's parameters");
  materials_cmd->add_option("name", material_name, "preset whose parameters to list");

  CLI11_PARSE(app, argc, argv);

  try {
    if (*run_cmd) {
      if (run.progress == shard::cli::ProgressFormat::json &&
          (run_cmd->count("--seeds") > 0 || run.dry_run)) {
        std::cerr << "shard run: --progress json goes with neither --seeds nor --dry-run\n";
        return 2;
      }
      if (run_cmd->count("--seeds") > 0 && !run.dry_run)
        return shard::cli::run_ensemble(run, ensemble, std::cout, std::cerr);
      if (!run.restart_result.empty() && (run_cmd->count("--seeds") > 0 || run.dry_run)) {
        std::cerr << "shard run: --restart goes with neither --seeds nor --dry-run\n";
        return 2;
      }
      if (run_cmd->count("--jobs") > 0) {
        std::cerr << "shard run: --jobs goes with --seeds\n";
        return 2;
      }
      return shard::cli::run_case(run, std::cout, std::cerr);
    }
    if (*resume_cmd) return shard::cli::restart_case(resume, std::cout, std::cerr);
    if (*fill_cmd) return shard::cli::fill_geometry(fill, std::cout);
    if (*materials_cmd) {
      shard::cli::print_materials(material_name, std::cout);
      return 0;
    }
    if (*info_cmd) {
      if (info_case)
        shard::print_case_text(info_file, std::cout);
      else
        shard::print_result_info(info_file, std::cout, /*verify=*/!info_quick);
      return 0;
    }
    if (*fragments_cmd) {
      if (!parse_step("fragments", fragments_step, fragments.step)) return 2;
      if (fragments_files.size() == 1)
        shard::print_fragment_report(fragments_files.front(), fragments, std::cout);
      else
        shard::print_ensemble_fragment_report(fragments_files, fragments, std::cout);
      return 0;
    }
    if (*export_cmd) {
      std::optional<long> step;
      if (!parse_step("export", export_step, step)) return 2;
      if (export_elements && export_fe_part.empty())
        throw std::invalid_argument("--elements needs --fe-part NAME");
      if (!export_table.empty() && (!export_fe_part.empty() || export_step != "last"))
        throw std::invalid_argument("--table writes a whole table: not with --step or --fe-part");
      if (!export_table.empty())
        shard::export_table_csv(export_file,
                                export_table == "diagnostics"
                                    ? shard::ExportTable::diagnostics
                                    : shard::ExportTable::interface_forces,
                                csv_file, export_overwrite);
      else if (!export_fe_part.empty())
        shard::export_fe_csv(export_file, step, export_fe_part, export_elements, csv_file,
                             export_overwrite);
      else
        shard::export_csv(export_file, step, csv_file, export_overwrite);
      std::cout << "wrote " << csv_file.string() << "\n";
      return 0;
    }
  } catch (const shard::CaseError& error) {
    std::cerr << "shard: error in case file: " << error.what() << "\n";
    return 2;
  } catch (const std::exception& error) {
    std::cerr << "shard: error: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
