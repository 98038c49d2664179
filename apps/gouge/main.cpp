// SPDX-License-Identifier: MIT
// The gouge command line: parse, dispatch to a subcommand, map failures to exit codes 2 and 3.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <new>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include "errors.hpp"
#include "gouge_version.hpp"

namespace {

// The DEM engine synchronises its threads itself within a call (bounded spinning, then sleeping; dem/README.md,
// Threads), so OpenMP's own waiting only matters between calls: the fork that starts a team after the caller's
// observer or sampling (at every step in `gouge dem step`). libgomp's default spins ~300 000 pause
// instructions (~8 ms here) before sleeping, which on a shared machine burns a core whenever the caller does
// I/O; PASSIVE sleeps at once, so every fork pays a futex wake-up (measured on the bench scene, 2 threads
// stepping one step per call: 0.85x one thread under PASSIVE, 1.1-1.5x with 10 000 spins). 10 000 spins
// (~0.3 ms) keep the team awake across a short gap and give the core away soon after. libgomp reads GOMP_SPINCOUNT when it is loaded,
// before main, so the only way to default it is to set it and re-execute once. A user who sets
// OMP_WAIT_POLICY or GOMP_SPINCOUNT keeps theirs.
void default_to_short_spinning(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr || std::getenv("GOMP_SPINCOUNT") != nullptr) return;
  ::setenv("GOMP_SPINCOUNT", "10000", 1);
  ::execv("/proc/self/exe", argv);  // returns only on failure: then run on with the default policy
}

}  // namespace

int main(int argc, char** argv) {
  default_to_short_spinning(argv);
  using namespace gouge::cli;
  CLI::App app{
      "gouge: friction of granular fault gouge (Hatano 2009).\n"
      "Spring-block solvers on the length-free, slip-controlled and mixed evolution laws, and a DEM of sheared\n"
      "granular layers.\n"
      "Exit codes: 0 success, 2 bad input (the message names the key, the value and what is allowed),\n"
      "3 solver or physics failure (the message says where and why)."};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", std::string(gouge::version) + " (git " + gouge::git_revision + ")");
  add_slider_command(app);
  add_bench_command(app);
  add_dem_command(app);
  add_dem_lammps_commands(*app.get_subcommand("dem"));
  add_dem_step_command(*app.get_subcommand("dem"));
  add_dem_sweep_command(*app.get_subcommand("dem"));
  add_dem_campaign_command(*app.get_subcommand("dem"));
  add_fit_command(app);
  add_show_command(app);
  try {
    app.parse(argc, argv);
    if (app.get_subcommands().empty()) {
      std::cout << app.help();
      return 0;
    }
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : exit_bad_input;
  } catch (const InputError& e) {
    std::cerr << "gouge: error: " << e.what() << "\n";
    return exit_bad_input;
  } catch (const RunFailure& e) {
    std::cerr << "gouge: failure: " << e.what() << "\n";
    return exit_failure;
  } catch (const std::filesystem::filesystem_error& e) {  // a file operation no command wrapped: path and reason
    std::cerr << "gouge: failure: " << e.what() << "\n";
    return exit_failure;
  } catch (const std::bad_alloc&) {
    std::cerr << "gouge: failure: out of memory\n";
    return exit_failure;
  } catch (const std::exception& e) {  // any other failure still ends with a message and exit 3, never an abort
    std::cerr << "gouge: failure: " << e.what() << "\n";
    return exit_failure;
  } catch (...) {
    std::cerr << "gouge: failure: an unknown exception\n";
    return exit_failure;
  }
  return 0;
}
