// SPDX-License-Identifier: MIT
// Option checks shared by the subcommands (commands.hpp) and the terminal test of the progress lines.
#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <iostream>
#include <optional>
#include <thread>

#include "commands.hpp"

namespace gouge::cli {

bool progress_on_terminal() {
  const char* ci = std::getenv("CI");
  return ::isatty(STDERR_FILENO) == 1 && (ci == nullptr || *ci == '\0');
}

namespace {

// The integer of an option's text, or an error message.
std::optional<long> integer_of(const std::string& text) {
  long v = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v);
  if (res.ec != std::errc() || res.ptr != text.data() + text.size()) return std::nullopt;
  return v;
}

// Processors this process may run on (its affinity mask, which a container or taskset narrows).
long usable_processors() {
  cpu_set_t set;
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace

CLI::Validator at_least(long lo) {
  return CLI::Validator(
      [lo](std::string& text) -> std::string {
        const auto v = integer_of(text);
        if (!v) return text + " is not an integer";
        if (*v < lo) return text + " is not allowed: allowed >= " + std::to_string(lo);
        return {};
      },
      "INT >= " + std::to_string(lo), "AT_LEAST");
}

CLI::Validator thread_count() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        const auto v = integer_of(text);
        if (!v) return text + " is not an integer";
        if (*v < 1) return text + " is not allowed: allowed >= 1";
        const long most = usable_processors();
        if (*v > most) {
          std::cerr << "gouge: note: --threads " << text << " is more than the " << most
                    << " processors this process can use: using " << most << "\n";
          text = std::to_string(most);
        }
        return {};
      },
      "INT >= 1", "THREADS");
}

void add_scene_options(CLI::App& cmd, std::string& scene, std::vector<std::string>& overrides,
                       const std::string& scene_help) {
  cmd.add_option("scene", scene, scene_help);
  cmd.add_option("--set", overrides, "override a scene key, KEY=VALUE (repeatable), e.g. --set loading.P=1e-4")
      ->allow_extra_args(false);
}

}  // namespace gouge::cli
