// SPDX-License-Identifier: MIT
// `gouge dem sweep`: a grid of velocity steps, one `gouge dem step` process per case, resumable,
// shardable across a cluster's job array, collected into one table.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <toml.hpp>

#include "commands.hpp"
#include "errors.hpp"
#include "output.hpp"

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

const char* sweep_help =
    "Sweep file (TOML):\n"
    "  scene = \"path.toml\"      the base step scene, relative to the sweep file (required)\n"
    "  [grid]                    one array per scene key to vary; the cases are their Cartesian product,\n"
    "    \"step.V2\" = [1e-3, 3e-3]   e.g. also \"loading.P\", \"geometry.H\", \"numerics.seed\"\n"
    "  [set]                     scene keys fixed for the whole sweep (optional)\n"
    "  order = [\"geometry.H\", ...]  the grid keys from slowest- to fastest-varying (optional; cases run in\n"
    "                            index order, so list the costly axis first to finish the cheap cases first)\n"
    "Each case runs `gouge dem step` in DIR/cases/<id>/ (log in log.txt); a case is done when its\n"
    "fit.json exists, so rerunning the sweep skips finished cases and resumes interrupted ones from their\n"
    "checkpoint. --shard i/n runs the cases with index % n == i (i from 0), e.g. one per array task of a\n"
    "Slurm job; `gouge dem sweep --collect DIR` then writes DIR/sweep.csv from every finished case.\n"
    "Without --shard, sweep.csv is written when all cases are done.\n";

struct Case {
  std::size_t index = 0;
  std::string id;
  std::vector<std::pair<std::string, std::string>> values;  // key, TOML text of the value
};

std::string toml_text(const toml::value& v) {
  std::ostringstream os;
  os << v;
  std::string s = os.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

std::string id_part(const std::string& key, const std::string& value) {
  std::string k = key.substr(key.rfind('.') + 1), out;
  for (char c : k + "=" + value)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '=' || c == '+') ? c : '_';
  return out;
}

struct Sweep {
  fs::path scene;
  std::vector<std::string> fixed;  // KEY=VALUE
  std::vector<Case> cases;
};

Sweep read_sweep(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw InputError("sweep file '" + file.string() + "' does not exist or is not a file");
  toml::value doc;
  try {
    doc = toml::parse(file.string());
  } catch (const std::exception& e) {
    throw InputError("sweep file '" + file.string() + "' is not valid TOML: " + e.what());
  }
  Sweep s;
  std::vector<std::pair<std::string, std::vector<std::string>>> axes;
  std::vector<std::string> order;
  for (const auto& [key, value] : doc.as_table()) {
    if (key == "scene") {
      if (!value.is_string()) throw InputError("key 'scene' = " + toml_text(value) + " must be a string (a scene path)");
      s.scene = file.parent_path() / value.as_string().str;
      if (!fs::exists(s.scene)) throw InputError("key 'scene' = \"" + value.as_string().str + "\": file '" + s.scene.string() + "' does not exist");
    } else if (key == "grid") {
      if (!value.is_table()) throw InputError("key 'grid' must be a table of arrays");
      for (const auto& [k, arr] : value.as_table()) {
        if (!arr.is_array() || arr.as_array().empty())
          throw InputError("key 'grid.\"" + k + "\"' = " + toml_text(arr) + " must be a non-empty array of values");
        std::vector<std::string> vals;
        for (const auto& v : arr.as_array()) vals.push_back(toml_text(v));
        axes.emplace_back(k, vals);
      }
    } else if (key == "set") {
      if (!value.is_table()) throw InputError("key 'set' must be a table of scene keys");
      for (const auto& [k, v] : value.as_table()) s.fixed.push_back(k + "=" + toml_text(v));
    } else if (key == "order") {
      if (!value.is_array()) throw InputError("key 'order' = " + toml_text(value) + " must be an array of grid keys");
      for (const auto& v : value.as_array()) {
        if (!v.is_string()) throw InputError("key 'order' = " + toml_text(value) + " must be an array of grid keys (strings)");
        order.push_back(v.as_string().str);
      }
    } else {
      throw InputError("key '" + key + "' is not a known sweep key (allowed: scene, grid, set, order)");
    }
  }
  if (s.scene.empty()) throw InputError("key 'scene' is missing: a sweep needs its base step scene");
  if (axes.empty()) throw InputError("key 'grid' is missing or empty: a sweep needs at least one axis");
  if (!order.empty()) {  // the listed axes first (slowest-varying), the rest after them as read
    std::vector<std::pair<std::string, std::vector<std::string>>> sorted;
    for (const auto& k : order) {
      const auto it = std::find_if(axes.begin(), axes.end(), [&k](const auto& a) { return a.first == k; });
      if (it == axes.end()) throw InputError("key 'order' names '" + k + "', which is not a key of [grid] (or is listed twice)");
      sorted.push_back(*it);
      axes.erase(it);
    }
    for (auto& a : axes) sorted.push_back(a);
    axes = sorted;
  }
  std::size_t total = 1;
  for (const auto& a : axes) total *= a.second.size();
  for (std::size_t n = 0; n < total; ++n) {
    Case c;
    c.index = n;
    std::size_t rest = n;
    std::ostringstream id;
    id << "c" << std::setw(4) << std::setfill('0') << n;
    for (auto it = axes.rbegin(); it != axes.rend(); ++it) {
      const std::size_t k = rest % it->second.size();
      rest /= it->second.size();
      c.values.insert(c.values.begin(), {it->first, it->second[k]});
    }
    for (const auto& [k, v] : c.values) id << "_" << id_part(k, v);
    c.id = id.str();
    s.cases.push_back(c);
  }
  return s;
}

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

// Runs `gouge dem step` for one case; output to log.txt. Returns the child's pid.
pid_t spawn_case(const fs::path& self, const Sweep& sweep, const Case& c, const fs::path& dir, int threads) {
  fs::create_directories(dir);
  std::vector<std::string> args{self.string(), "dem", "step"};
  if (fs::exists(dir / "step.checkpoint") && fs::exists(dir / "request.json")) {
    args.insert(args.end(), {"--resume", dir.string()});
  } else {
    std::error_code ec;
    for (const char* f : {"request.json", "scene.toml"}) fs::remove(dir / f, ec);
    args.push_back(sweep.scene.string());
    for (const auto& f : sweep.fixed) args.insert(args.end(), {"--set", f});
    for (const auto& [k, v] : c.values) args.insert(args.end(), {"--set", k + "=" + v});
    args.insert(args.end(), {"--out", dir.string()});
  }
  args.insert(args.end(), {"--threads", std::to_string(threads)});
  const pid_t pid = ::fork();
  if (pid < 0) throw RunFailure("sweep: cannot start a case process (fork failed)");
  if (pid == 0) {
    const int fd = ::open((dir / "log.txt").c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    ::setenv("CI", "1", 1);  // no progress line in the log
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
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
    const json j = json::parse(is);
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
  atomic_write(dir / "sweep.csv", os.str());
  return done.size();
}

void run_sweep(const SweepCliOptions& o) {
  if (!o.collect.empty()) {
    const std::size_t n = collect(o.collect);
    std::cout << "collected " << n << " finished cases into " << (fs::path(o.collect) / "sweep.csv").string() << "\n";
    return;
  }
  if (o.sweep.empty()) throw InputError("a sweep file is required (or --collect DIR)");
  const Sweep sweep = read_sweep(o.sweep);
  int shard_i = 0, shard_n = 1;
  if (!o.shard.empty()) std::tie(shard_i, shard_n) = parse_shard(o.shard);
  const fs::path out = o.out.empty() ? fs::path("out") / fs::path(o.sweep).stem() : fs::path(o.out);
  make_output_dir(out / "cases");
  atomic_write(out / "sweep.request.json",
               json{{"sweep", o.sweep}, {"scene", sweep.scene.string()}, {"cases", sweep.cases.size()}}.dump(2) + "\n");
  std::vector<const Case*> todo;
  std::size_t skipped = 0;
  for (const auto& c : sweep.cases) {
    if (static_cast<int>(c.index % static_cast<std::size_t>(shard_n)) != shard_i) continue;
    if (fs::exists(out / "cases" / c.id / "fit.json"))
      ++skipped;
    else
      todo.push_back(&c);
  }
  const fs::path self = fs::read_symlink("/proc/self/exe");
  const bool show = progress_on_terminal();
  std::map<pid_t, const Case*> running;
  std::size_t next = 0, finished = 0;
  std::vector<std::string> failed;
  const auto start = std::chrono::steady_clock::now();
  auto report = [&] {
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream line;
    line << "[gouge dem sweep] done " << skipped + finished << "/" << skipped + todo.size() << ", running " << running.size()
         << ", failed " << failed.size() << ", elapsed " << static_cast<long>(t) << " s";
    if (finished > 0)
      line << ", ETA " << static_cast<long>(t / static_cast<double>(finished) * static_cast<double>(todo.size() - finished)) << " s";
    if (show)
      std::cerr << "\r\033[K" << line.str() << std::flush;
    else
      std::cerr << line.str() << "\n";
  };
  report();
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && static_cast<int>(running.size()) < o.jobs) {
      const Case* c = todo[next++];
      // Another process (a shard, a second sweep on the same DIR) may have finished it meanwhile:
      // starting it again would meet its fit.json and fail as bad input.
      if (fs::exists(out / "cases" / c->id / "fit.json")) {
        ++finished;
        continue;
      }
      running[spawn_case(self, sweep, *c, out / "cases" / c->id, o.threads)] = c;
    }
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) break;
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const Case* c = it->second;
    running.erase(it);
    ++finished;
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
      const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      failed.push_back(c->id + " (exit " + std::to_string(code) + ", see " + (out / "cases" / c->id / "log.txt").string() + ")");
      if (code == exit_bad_input) {
        // Bad input in one case is bad input in the sweep: stop the others and say which.
        for (const auto& [p, rc] : running) ::kill(p, SIGTERM);
        for (const auto& [p, rc] : running) ::waitpid(p, &status, 0);
        if (show) std::cerr << "\n";
        std::ifstream log(out / "cases" / c->id / "log.txt");
        std::string last, line;
        while (std::getline(log, line))
          if (!line.empty()) last = line;
        throw InputError("sweep case " + c->id + ": " + last);
      }
    }
    report();
  }
  if (show) std::cerr << "\n";
  if (shard_n == 1 && failed.empty()) {
    const std::size_t n = collect(out);
    std::cout << "sweep complete: " << n << " cases -> " << (out / "sweep.csv").string() << "\n";
  } else if (failed.empty()) {
    std::cout << "shard " << shard_i << "/" << shard_n << " complete; collect with `gouge dem sweep --collect " << out.string() << "`\n";
  }
  if (!failed.empty()) {
    std::string list;
    for (const auto& f : failed) list += "\n  " + f;
    throw RunFailure(std::to_string(failed.size()) + " sweep case(s) failed; rerun the sweep to retry them:" + list);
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
  cmd->footer(sweep_help);
  cmd->callback([opts] { run_sweep(*opts); });
}

}  // namespace gouge::cli
