#include "ensemble_command.hpp"

#include <omp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "interrupt_signals.hpp"
#include "shard/case/case_reader.hpp"
#include "shard/case/flaw_seeds.hpp"
#include "shard/monitoring/progress_reporter.hpp"

namespace shard::cli {

namespace {

std::string draw_folder(int k) {
  std::ostringstream name;
  name << "draw-" << std::setw(3) << std::setfill('0') << k;
  return name.str();
}

/// One running draw.
struct Draw {
  int index;
  std::filesystem::path directory;
  std::chrono::steady_clock::time_point started;
};

/// Starts `shard run` of draw k: this program (/proc/self/exe) with the seed offset k, quiet, its
/// output to DIRECTORY/run.log, OMP_NUM_THREADS = threads.
pid_t start_draw(const RunOptions& run, const std::filesystem::path& directory, int k,
                 int threads) {
  std::filesystem::create_directories(directory);
  const std::string log = (directory / "run.log").string();
  std::vector<std::string> args = {"shard",
                                   "run",
                                   run.case_file.string(),
                                   "-o",
                                   directory.string(),
                                   "--seed-offset",
                                   std::to_string(k),
                                   "--quiet"};
  if (run.overwrite) args.push_back("--overwrite");
  const pid_t pid = fork();
  if (pid < 0)
    throw std::runtime_error(std::string("cannot start a draw: ") + std::strerror(errno));
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    setenv("OMP_NUM_THREADS", std::to_string(threads).c_str(), 1);
    std::vector<char*> argv;
    for (auto& a : args)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    execv("/proc/self/exe", argv.data());
    std::fprintf(stderr, "shard: cannot run /proc/self/exe: %s\n", std::strerror(errno));
    _exit(127);
  }
  return pid;
}

/// The exit code a wait status stands for: the code, or 128 + the signal.
int exit_code_of(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}
}  // namespace

int run_ensemble(const RunOptions& run, const EnsembleOptions& ensemble, std::ostream& out,
                 std::ostream& err) {
  if (ensemble.seeds < 2)
    throw std::invalid_argument("--seeds " + std::to_string(ensemble.seeds) +
                                ": an ensemble has at least 2 draws");
  if (ensemble.jobs < 0)
    throw std::invalid_argument("--jobs " + std::to_string(ensemble.jobs) + ": must be >= 0");
  if (run.seed_offset != 0)
    throw std::invalid_argument("--seed-offset and --seeds: an ensemble sets each draw's offset");
  const CaseSpec spec = read_case_file(run.case_file);  // a bad case stops here, before any draw
  const std::size_t seeds = count_flaw_seeds(spec);
  if (seeds == 0)
    throw std::invalid_argument("--seeds: " + run.case_file.string() +
                                " has no random draw (no failure or damage model with a seed), so "
                                "every draw would be the same run");
  const std::filesystem::path root = run_directory(run);
  std::vector<std::filesystem::path> results;
  for (int k = 0; k < ensemble.seeds; ++k) {
    results.push_back(root / draw_folder(k) / (spec.output.name + ".h5"));
    if (!run.overwrite && std::filesystem::exists(results.back()))
      throw std::invalid_argument(results.back().string() +
                                  " exists: give --overwrite to replace the ensemble's results");
  }
  // The threads this process may use (OMP_NUM_THREADS, default the cores), shared among the draws.
  const int cores = std::max(1, omp_get_max_threads());
  const int jobs = std::min(ensemble.seeds, ensemble.jobs > 0 ? ensemble.jobs : cores);
  const int threads = std::max(1, cores / jobs);
  err << "shard: ensemble of " << ensemble.seeds << " draws of " << run.case_file.string() << " ("
      << seeds << " flaw seed(s), each moved by the draw's index), " << jobs << " at a time, "
      << threads << " thread(s) each, into " << root.string() << "\n";

  // SIGINT / SIGTERM (interrupt_signals.hpp: no SA_RESTART, so waitpid returns on one) are passed
  // on to the running draws; a second one ends the driver at once.
  const InterruptSignals interrupts;
  const volatile std::sig_atomic_t& stop_signal = *InterruptSignals::flag();

  const auto start = std::chrono::steady_clock::now();
  std::map<pid_t, Draw> running;
  int next = 0, first_failure = 0, completed = 0;
  bool forwarded = false;
  while (next < ensemble.seeds || !running.empty()) {
    while (!stop_signal && next < ensemble.seeds && static_cast<int>(running.size()) < jobs) {
      const auto directory = root / draw_folder(next);
      running[start_draw(run, directory, next, threads)] = {next, directory,
                                                            std::chrono::steady_clock::now()};
      ++next;
    }
    if (stop_signal && !forwarded) {
      for (const auto& entry : running)
        kill(entry.first, stop_signal);  // each draw stops honestly on its own
      forwarded = true;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(std::string("waiting for a draw: ") + std::strerror(errno));
    }
    const auto found = running.find(pid);
    if (found == running.end()) continue;
    const Draw draw = found->second;
    running.erase(found);
    const int code = exit_code_of(status);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - draw.started).count();
    err << "shard: draw " << draw.index << " (seed offset " << draw.index << ") "
        << (code == 0 ? "completed" : "failed with exit code " + std::to_string(code)) << " in "
        << format_duration(seconds)
        << (code == 0 ? "" : "; see " + (draw.directory / "run.log").string()) << "\n";
    if (code == 0)
      ++completed;
    else if (first_failure == 0)
      first_failure = code;
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  out << "Ensemble of " << (spec.title.empty() ? run.case_file.filename().string() : spec.title)
      << "\n";
  out << "  draws                " << completed << " of " << ensemble.seeds << " completed";
  if (next < ensemble.seeds) out << " (" << ensemble.seeds - next << " not started: interrupted)";
  out << "\n";
  out << "  wall clock           " << format_duration(wall) << ", " << jobs << " draws at a time\n";
  out << "  results              " << (root / "draw-*" / (spec.output.name + ".h5")).string()
      << "\n";
  out << "  fragments            shard fragments "
      << (root / "draw-*" / (spec.output.name + ".h5")).string() << "\n";
  if (stop_signal && first_failure == 0) first_failure = exit_code_for_signal(stop_signal);
  return first_failure;
}

}  // namespace shard::cli
