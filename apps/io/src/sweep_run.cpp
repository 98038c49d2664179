// SPDX-License-Identifier: MIT
// The case processes of a sweep and its table (sweep_run.hpp).
#include "gouge/io/sweep_run.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"

namespace gouge::io {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The `EXE dem step` processes of a sweep: one per case, its output in its log.txt.
class CaseProcesses {
 public:
  CaseProcesses(const Sweep& sweep, fs::path out, const SweepProcessOptions& options)
      : sweep_(sweep), out_(std::move(out)), threads_(options.threads), exe_(options.executable) {
    for (char** e = environ; *e != nullptr; ++e)
      if (std::string(*e).rfind("CI=", 0) != 0) env_.emplace_back(*e);
    env_.emplace_back("CI=1");  // no progress line in the log
  }

  // Runs the case to its end and returns its exit status (128 + signal if killed). Called from several threads.
  int run(const experiments::SweepCase& c) {
    const fs::path dir = out_ / "cases" / c.id;
    fs::create_directories(dir);
    std::vector<std::string> args{exe_.string(), "dem", "step"};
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
    if (pid < 0) throw std::runtime_error("sweep: cannot start a case process (fork failed)");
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
  const Sweep& sweep_;
  fs::path out_;
  int threads_;
  fs::path exe_;
  std::vector<std::string> env_;
  std::mutex lock_;
  std::set<pid_t> running_;
  bool stopping_ = false;
};

}  // namespace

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

const std::vector<std::string>& sweep_table_columns() {
  static const std::vector<std::string> columns{"V1",
                                                "V2",
                                                "P",
                                                "H",
                                                "Dc_mu",
                                                "Dc_mu_err",
                                                "Dc_H",
                                                "Dc_H_err",
                                                "tau",
                                                "tau_err",
                                                "tau_H",
                                                "tau_H_err",
                                                "tau_guess",
                                                "mu1",
                                                "mu2",
                                                "mu2_err",
                                                "H1",
                                                "H2",
                                                "H2_err",
                                                "mu_before",
                                                "mu_before_err",
                                                "H_before",
                                                "I1",
                                                "I2",
                                                "realizations",
                                                "seed",
                                                "wall_seconds",
                                                "Dc_mu_slow",
                                                "Dc_mu_slow_err",
                                                "tau_slow",
                                                "tau_slow_err",
                                                "Dc_mu_fast",
                                                "Dc_mu_fast_err",
                                                "H_before_err",
                                                "mu_wait_drift",
                                                "mu_wait_drift_err",
                                                "H_wait_drift",
                                                "H_wait_drift_err",
                                                "wait_slip",
                                                "x_peak",
                                                "Dc_mu_peak",
                                                "Dc_mu_peak_err",
                                                "tau_peak",
                                                "tau_peak_err"};
  return columns;
}

const std::vector<std::string>& sweep_jackknife_columns() {
  static const std::vector<std::string> columns{"Dc_mu_err", "Dc_H_err", "Dc_mu_peak_err", "Dc_mu_slow_err", "H2_err"};
  return columns;
}

std::size_t collect_sweep(const fs::path& dir) {
  if (!fs::exists(dir / "cases")) throw InputError("--collect '" + dir.string() + "': no cases/ directory in it");
  std::vector<fs::path> done;
  for (const auto& e : fs::directory_iterator(dir / "cases"))
    if (fs::exists(e.path() / "fit.json")) done.push_back(e.path());
  std::sort(done.begin(), done.end());
  std::ostringstream os;
  os.precision(10);
  os << "case";
  for (const auto& c : sweep_table_columns()) os << "," << c;
  os << ",H_target";
  for (const auto& c : sweep_jackknife_columns()) os << ",jk_" << c;
  os << "\n";
  // A number of j under key, or an empty cell.
  const auto number = [&](const json& j, const std::string& key) {
    os << ",";
    if (j.contains(key) && j[key].is_number()) os << j[key].get<double>();
  };
  for (const auto& p : done) {
    std::ifstream is(p / "fit.json");
    json j;
    try {
      j = json::parse(is);
    } catch (const json::exception& e) {
      throw InputError("--collect: '" + (p / "fit.json").string() + "' is not readable JSON (" + e.what() + ")");
    }
    os << p.filename().string();
    for (const auto& c : sweep_table_columns()) number(j, c);
    os << "," << j.at("scene").at("geometry").value("H", 0.0);
    // The jackknife errors over realizations (fit.json's "jackknife"; empty for cases fitted before it).
    const json jk = j.value("jackknife", json::object());
    for (const auto& c : sweep_jackknife_columns()) number(jk, c);
    os << "\n";
  }
  atomic_write(dir / "sweep.csv", os.str());
  return done.size();
}

std::string last_log_line(const fs::path& log_file) {
  std::ifstream log(log_file);
  std::string last, line;
  while (std::getline(log, line))
    if (!line.empty()) last = line;
  for (const char* prefix : {"gouge: error: ", "gouge: failure: "})
    if (last.rfind(prefix, 0) == 0) return last.substr(std::string(prefix).size());
  return last;
}

experiments::SweepOutcome run_sweep_cases(const Sweep& sweep, const std::string& sweep_file, const fs::path& out,
                                          const SweepProcessOptions& o,
                                          const std::function<void(const experiments::SweepProgress&)>& progress) {
  make_output_dir(out / "cases");
  atomic_write(out / "sweep.request.json",
               json{{"sweep", sweep_file}, {"scene", sweep.scene.string()}, {"cases", sweep.cases.size()}}.dump(2) + "\n");
  CaseProcesses processes(sweep, out, o);
  experiments::SweepRunner runner;
  runner.finished = [&](const experiments::SweepCase& c) { return fs::exists(out / "cases" / c.id / "fit.json"); };
  runner.run = [&](const experiments::SweepCase& c) { return processes.run(c); };
  runner.fatal = [&](int status) { return status == o.fatal_status; };
  runner.stop = [&] { processes.stop(); };
  runner.progress = progress;
  return experiments::run_cases(experiments::shard(sweep.cases, o.shard_i, o.shard_n), o.jobs, runner);
}

}  // namespace gouge::io
