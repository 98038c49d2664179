// SPDX-License-Identifier: MIT
// `gouge show SCENE.toml [--set KEY=VALUE]...`: the resolved scene as TOML a user can save and rerun (gouge::io's
// scene_show.hpp), checked as the command would check it.
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "errors.hpp"
#include "gouge_version.hpp"
#include <gouge/io/scene_show.hpp>

namespace gouge::cli {

namespace {

constexpr const char* show_help =
    "Print the resolved scene: every key the command reads, with the value it would use, its default, what is "
    "allowed and its unit, as TOML that can be saved and rerun (the same scene again). Checks the scene as the "
    "command would (exit 2 on bad input) and runs nothing.";

struct ShowOptions {
  std::string scene;
  std::vector<std::string> overrides;
  std::string command = "auto";
};

void run_show(const ShowOptions& o) {
  io::Config cfg = io::Config::load(o.scene.empty() ? std::nullopt : std::optional<std::filesystem::path>(o.scene),
                                    o.overrides);
  const std::string command = io::scene_command(cfg, o.command);
  with_errors("show", [&] { io::read_scene_for(cfg, command, o.overrides); });
  std::cout << io::resolved_toml(cfg, command, gouge::version);
}

}  // namespace

void add_show_command(CLI::App& app) {
  auto o = std::make_shared<ShowOptions>();
  CLI::App& cmd = *app.add_subcommand("show", show_help);
  add_scene_options(cmd, o->scene, o->overrides, "scene file (TOML); without it every key takes its default");
  cmd.add_option("--for", o->command,
                 "the command the scene is for: \"slider\", \"dem run\" or \"dem step\" (default: from the scene's "
                 "tables: [step] -> dem step, [geometry], [loading], ... -> dem run, else slider)")
      ->check(CLI::IsMember({"auto", "slider", "dem run", "dem step"}));
  cmd.callback([o] { run_show(*o); });
}

}  // namespace gouge::cli
