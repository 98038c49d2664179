// SPDX-License-Identifier: MIT
// Sweep grids, their cases and the pool that runs them (see sweep.hpp).
#include "gouge/experiments/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <exception>
#include <iomanip>
#include <mutex>
#include <set>
#include <sstream>

#include "gouge/dem/errors.hpp"
#include "work_queue.hpp"

namespace gouge::experiments {

namespace {

// "P=0.01" from ("loading.P", "0.01"): the key's last part and the value, other characters as '_'.
std::string id_part(const std::string& key, const std::string& value) {
  std::string out;
  for (char c : key.substr(key.rfind('.') + 1) + "=" + value)
    out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '=' || c == '+') ? c : '_';
  return out;
}

}  // namespace

void validate(const SweepGrid& grid) {
  if (grid.axes.empty()) throw dem::InvalidParameter("grid", "{}", "at least one key with its values", "sweep");
  std::set<std::string> varied;
  for (const auto& a : grid.axes) {
    if (a.values.empty()) throw dem::InvalidParameter("grid." + a.key, "[]", "a non-empty array of values", "sweep");
    if (!varied.insert(a.key).second) throw dem::InvalidParameter("grid." + a.key, a.key, "each key once", "sweep");
  }
  for (const auto& [key, value] : grid.fixed) {
    const auto axis = std::find_if(grid.axes.begin(), grid.axes.end(), [&](const SweepAxis& a) { return a.key == key; });
    if (axis == grid.axes.end()) continue;
    std::string values = "[";
    for (const auto& v : axis->values) values += (values.size() > 1 ? ", " : "") + v;
    throw dem::InvalidParameter("grid." + key, values + "]",
                                "a key in [grid] or in [set], not in both (set." + key + " = " + value + ")", "sweep");
  }
}

std::vector<SweepAxis> order_axes(std::vector<SweepAxis> axes, const std::vector<std::string>& order) {
  std::vector<SweepAxis> sorted;
  for (const auto& k : order) {
    const auto it = std::find_if(axes.begin(), axes.end(), [&k](const SweepAxis& a) { return a.key == k; });
    if (it == axes.end()) throw dem::InvalidParameter("order", k, "each key of [grid] at most once", "sweep");
    sorted.push_back(std::move(*it));
    axes.erase(it);
  }
  for (auto& a : axes) sorted.push_back(std::move(a));
  return sorted;
}

std::vector<SweepCase> expand(const SweepGrid& grid) {
  validate(grid);
  std::size_t total = 1;
  for (const auto& a : grid.axes) total *= a.values.size();
  std::vector<SweepCase> cases;
  cases.reserve(total);
  for (std::size_t n = 0; n < total; ++n) {
    SweepCase c;
    c.index = n;
    c.values.resize(grid.axes.size());
    std::size_t rest = n;
    for (std::size_t a = grid.axes.size(); a-- > 0;) {  // the last axis varies fastest
      const auto& axis = grid.axes[a];
      c.values[a] = {axis.key, axis.values[rest % axis.values.size()]};
      rest /= axis.values.size();
    }
    std::ostringstream id;
    id << "c" << std::setw(4) << std::setfill('0') << n;
    for (const auto& [k, v] : c.values) id << "_" << id_part(k, v);
    c.id = id.str();
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<std::string> case_overrides(const SweepGrid& grid, const SweepCase& c) {
  std::vector<std::string> out;
  for (const auto& [k, v] : grid.fixed) out.push_back(k + "=" + v);
  for (const auto& [k, v] : c.values) out.push_back(k + "=" + v);
  return out;
}

std::vector<SweepCase> shard(const std::vector<SweepCase>& cases, int i, int n) {
  if (n < 1 || i < 0 || i >= n)
    throw dem::InvalidParameter("shard", std::to_string(i) + "/" + std::to_string(n), "i/n with 0 <= i < n", "sweep");
  std::vector<SweepCase> out;
  for (const auto& c : cases)
    if (c.index % static_cast<std::size_t>(n) == static_cast<std::size_t>(i)) out.push_back(c);
  return out;
}

SweepOutcome run_cases(const std::vector<SweepCase>& cases, int jobs, const SweepRunner& runner) {
  SweepOutcome out;
  std::vector<const SweepCase*> todo;
  for (const auto& c : cases) {
    if (runner.finished && runner.finished(c))
      ++out.skipped;
    else
      todo.push_back(&c);
  }
  std::mutex lock;
  std::atomic<bool> stopped{false};
  std::exception_ptr error;
  std::size_t running = 0;
  const auto progress = [&] {  // under lock
    if (runner.progress)
      runner.progress({out.skipped + out.finished, out.skipped + todo.size(), running, out.failed.size()});
  };
  {
    std::lock_guard<std::mutex> g(lock);
    progress();
  }
  detail::run_queue(
      todo.size(), jobs,
      [&](std::size_t item, int) {
        const SweepCase& c = *todo[item];
        {
          std::lock_guard<std::mutex> g(lock);
          if (stopped) return;
          if (runner.finished && runner.finished(c)) {  // finished by another process meanwhile
            ++out.finished;
            return;
          }
          ++running;
        }
        int status = 0;
        try {
          status = runner.run(c);
        } catch (...) {  // the runner itself failed (not the case): stop, and rethrow after the pool ends
          std::lock_guard<std::mutex> g(lock);
          --running;
          if (!error) error = std::current_exception();
          if (!stopped.exchange(true) && runner.stop) runner.stop();
          return;
        }
        std::lock_guard<std::mutex> g(lock);
        --running;
        ++out.finished;
        if (status != 0) {
          out.failed.emplace_back(c, status);
          if (!stopped && runner.fatal && runner.fatal(status)) {
            stopped = true;
            out.stopped = true;
            out.fatal_case = c;
            out.fatal_status = status;
            if (runner.stop) runner.stop();
          }
        }
        if (!stopped) progress();
      },
      [&] { return stopped.load(); });
  if (error) std::rethrow_exception(error);
  return out;
}

}  // namespace gouge::experiments
