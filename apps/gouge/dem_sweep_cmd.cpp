// SPDX-License-Identifier: MIT
// `gouge dem sweep`: a grid of velocity steps (gouge::experiments sweep grid and pool), one `gouge dem step`
// process per case, every case checked before anything is written, resumable, shardable across a cluster's job
// array, collected into one table.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/dem/errors.hpp>
#include <gouge/experiments/sweep.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "errors.hpp"
#include <gouge/io/dem_scene.hpp>
#include <gouge/io/sweep.hpp>
#include <gouge/io/output.hpp>

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct SweepCliOptions {
  std::string sweep;
  std::string out;
  int jobs = 1;
  int threads = 1;
  std::string shard;
  std::string collect;
};

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    const int i = std::stoi(text.substr(0, slash)), n = std::stoi(text.substr(slash + 1));
    if (n < 1 || i < 0 || i >= n) throw std::invalid_argument("range");
    return {i, n};
  } catch (const std::exception&) {
    throw InputError("--shard '" + text + "' is not i/n with 0 <= i < n (e.g. --shard 0/4)");
  }
}

// The `gouge dem step` processes of a sweep: one per case, its output in its log.txt.
class CaseProcesses {
 public:
  CaseProcesses(const io::Sweep& sweep, fs::path out, int threads)
      : sweep_(sweep), out_(std::move(out)), threads_(threads), self_(fs::read_symlink("/proc/self/exe")) {
    for (char** e = environ; *e != nullptr; ++e)
      if (std::string(*e).rfind("CI=", 0) != 0) env_.emplace_back(*e);
    env_.emplace_back("CI=1");  // no progress line in the log
  }

  // Runs the case to its end and returns its exit status (128 + signal if killed). Called from several threads.
  int run(const experiments::SweepCase& c) {
    const fs::path dir = out_ / "cases" / c.id;
    fs::create_directories(dir);
    std::vector<std::string> args{self_.string(), "dem", "step"};
    if (fs::exists(dir / "step.checkpoint") && fs::exists(dir / "request.json")) {
      args.insert(args.end(), {"--resume", dir.string()});
    } else {
      std::error_code ec;
      for (const char* f : {"request.json", "scene.toml"}) fs::remove(dir / f, ec);
      args.push_back(sweep_.scene.string());
      for (const auto& o : experiments::case_overrides(sweep_.grid, c)) args.insert(args.end(), {"--set", o});
      args.insert(args.end(), {"--out", dir.string()});
    }
    args.insert(args.end(), {"--threads", std::to_string(threads_)});
    // Everything the child needs is made before the fork: between fork and exec it calls only open, dup2 and
    // execve (the parent has threads).
    std::vector<char*> argv, envp;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    for (auto& e : env_) envp.push_back(e.data());
    envp.push_back(nullptr);
    const std::string log = (dir / "log.txt").string();
    std::unique_lock<std::mutex> g(lock_);
    if (stopping_) return 128 + SIGTERM;
    const pid_t pid = ::fork();
    if (pid < 0) throw RunFailure("sweep: cannot start a case process (fork failed)");
    if (pid == 0) {
      const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) {
        ::dup2(fd, STDOUT_FILENO);
        ::dup2(fd, STDERR_FILENO);
        ::close(fd);
      }
      ::execve(argv[0], argv.data(), envp.data());
      ::_exit(127);
    }
    running_.insert(pid);
    g.unlock();
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    g.lock();
    running_.erase(pid);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }

  // Ends the running cases (SIGTERM) and starts no more.
  void stop() {
    std::lock_guard<std::mutex> g(lock_);
    stopping_ = true;
    for (pid_t p : running_) ::kill(p, SIGTERM);
  }

 private:
  const io::Sweep& sweep_;
  fs::path out_;
  int threads_;
  fs::path self_;
  std::vector<std::string> env_;
  std::mutex lock_;
  std::set<pid_t> running_;
  bool stopping_ = false;
};

// The last line a case wrote, without the command line's own "gouge: error: " prefix.
std::string last_line(const fs::path& log_file) {
  std::ifstream log(log_file);
  std::string last, line;
  while (std::getline(log, line))
    if (!line.empty()) last = line;
  for (const char* prefix : {"gouge: error: ", "gouge: failure: "})
    if (last.rfind(prefix, 0) == 0) return last.substr(std::string(prefix).size());
  return last;
}

const std::vector<std::string> table_columns{
    "V1", "V2", "P", "H", "Dc_mu", "Dc_mu_err", "Dc_H", "Dc_H_err", "tau", "tau_err", "tau_H", "tau_H_err",
    "tau_guess", "mu1", "mu2", "mu2_err", "H1", "H2", "H2_err", "mu_before", "mu_before_err", "H_before", "I1", "I2",
    "realizations", "seed", "wall_seconds", "Dc_mu_slow", "Dc_mu_slow_err", "tau_slow", "tau_slow_err", "Dc_mu_fast",
    "Dc_mu_fast_err", "H_before_err", "mu_wait_drift", "mu_wait_drift_err", "H_wait_drift", "H_wait_drift_err", "wait_slip", "x_peak", "Dc_mu_peak", "Dc_mu_peak_err",
    "tau_peak", "tau_peak_err"};

// fit.json's jackknife errors, written as jk_<name> columns.
const std::vector<std::string> jackknife_columns{"Dc_mu_err", "Dc_H_err", "Dc_mu_peak_err", "Dc_mu_slow_err", "H2_err"};

// Writes DIR/sweep.csv from every finished case; returns the number of cases in it.
std::size_t collect(const fs::path& dir) {
  if (!fs::exists(dir / "cases")) throw InputError("--collect '" + dir.string() + "': no cases/ directory in it");
  std::vector<fs::path> done;
  for (const auto& e : fs::directory_iterator(dir / "cases"))
    if (fs::exists(e.path() / "fit.json")) done.push_back(e.path());
  std::sort(done.begin(), done.end());
  std::ostringstream os;
  os.precision(10);
  os << "case";
  for (const auto& c : table_columns) os << "," << c;
  os << ",H_target";
  for (const auto& c : jackknife_columns) os << ",jk_" << c;
  os << "\n";
  for (const auto& p : done) {
    std::ifstream is(p / "fit.json");
    json j;
    try {
      j = json::parse(is);
    } catch (const json::exception& e) {
      throw InputError("--collect: '" + (p / "fit.json").string() + "' is not readable JSON (" + e.what() + ")");
    }
    os << p.filename().string();
    for (const auto& c : table_columns) {
      os << ",";
      if (j.contains(c) && j[c].is_number()) os << j[c].get<double>();
    }
    os << "," << j.at("scene").at("geometry").value("H", 0.0);
    // The jackknife errors over realizations (fit.json's "jackknife"; empty for cases fitted before it).
    const json jk = j.value("jackknife", json::object());
    for (const auto& c : jackknife_columns) {
      os << ",";
      if (jk.contains(c) && jk[c].is_number()) os << jk[c].get<double>();
    }
    os << "\n";
  }
  io::atomic_write(dir / "sweep.csv", os.str());
  return done.size();
}

void run_sweep(const SweepCliOptions& o) {
  if (!o.collect.empty()) {
    const std::size_t n = collect(o.collect);
    std::cout << "collected " << n << " finished cases into " << (fs::path(o.collect) / "sweep.csv").string() << "\n";
    return;
  }
  if (o.sweep.empty()) throw InputError("a sweep file is required (or --collect DIR)");
  int shard_i = 0, shard_n = 1;
  if (!o.shard.empty()) std::tie(shard_i, shard_n) = parse_shard(o.shard);
  const io::Sweep sweep = io::read_sweep(o.sweep);  // every case checked: nothing is written for a bad sweep
  const fs::path out = o.out.empty() ? fs::path("out") / fs::path(o.sweep).stem() : fs::path(o.out);
  io::make_output_dir(out / "cases");
  io::atomic_write(out / "sweep.request.json",
               json{{"sweep", o.sweep}, {"scene", sweep.scene.string()}, {"cases", sweep.cases.size()}}.dump(2) + "\n");

  CaseProcesses processes(sweep, out, o.threads);
  const bool show = progress_on_terminal();
  const auto start = std::chrono::steady_clock::now();
  std::optional<std::size_t> skipped;  // the cases done before this run (the first progress report's count)
  experiments::SweepRunner runner;
  runner.finished = [&](const experiments::SweepCase& c) { return fs::exists(out / "cases" / c.id / "fit.json"); };
  runner.run = [&](const experiments::SweepCase& c) { return processes.run(c); };
  runner.fatal = [](int status) { return status == exit_bad_input; };  // bad input in one case is the sweep's
  runner.stop = [&] { processes.stop(); };
  runner.progress = [&](const experiments::SweepProgress& p) {
    if (!skipped) skipped = p.done;
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::size_t finished = p.done - *skipped;
    std::ostringstream line;
    line << "[gouge dem sweep] done " << p.done << "/" << p.total << ", running " << p.running << ", failed " << p.failed
         << ", elapsed " << static_cast<long>(t) << " s";
    if (finished > 0)
      line << ", ETA " << static_cast<long>(t / static_cast<double>(finished) * static_cast<double>(p.total - p.done)) << " s";
    if (show)
      std::cerr << "\r\033[K" << line.str() << std::flush;
    else
      std::cerr << line.str() << "\n";
  };
  const experiments::SweepOutcome result =
      experiments::run_cases(experiments::shard(sweep.cases, shard_i, shard_n), o.jobs, runner);
  if (show) std::cerr << "\n";
  const auto log_of = [&](const experiments::SweepCase& c) { return out / "cases" / c.id / "log.txt"; };
  if (result.stopped) throw InputError("sweep case " + result.fatal_case.id + ": " + last_line(log_of(result.fatal_case)));
  if (!result.failed.empty()) {
    std::string list;
    for (const auto& [c, code] : result.failed)
      list += "\n  " + c.id + " (exit " + std::to_string(code) + ", see " + log_of(c).string() + ")";
    throw RunFailure(std::to_string(result.failed.size()) + " sweep case(s) failed; rerun the sweep to retry them:" + list);
  }
  if (shard_n == 1) {
    const std::size_t n = collect(out);
    std::cout << "sweep complete: " << n << " cases -> " << (out / "sweep.csv").string() << "\n";
  } else {
    std::cout << "shard " << shard_i << "/" << shard_n << " complete; collect with `gouge dem sweep --collect " << out.string() << "`\n";
  }
}

}  // namespace

void add_dem_sweep_command(CLI::App& dem) {
  auto opts = std::make_shared<SweepCliOptions>();
  CLI::App* cmd = dem.add_subcommand("sweep", "A grid of velocity steps over V2, P, H and seeds; resumable and shardable");
  cmd->add_option("sweep", opts->sweep, "Sweep TOML");
  cmd->add_option("--out", opts->out, "Output directory (default out/<sweep name>)");
  cmd->add_option("--jobs", opts->jobs, "Cases run at once (processes)")->check(CLI::Range(1, 256));
  cmd->add_option("--threads", opts->threads, "OpenMP threads per case (default 1)")->transform(thread_count());
  cmd->add_option("--shard", opts->shard, "Run only slice i of n (i/n, 0-based): cases with index % n == i");
  cmd->add_option("--collect", opts->collect, "Gather DIR/cases/*/fit.json into DIR/sweep.csv and exit");
  cmd->footer(io::sweep_help());
  cmd->callback([opts] { run_sweep(*opts); });
}

}  // namespace gouge::cli
