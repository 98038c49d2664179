// SPDX-License-Identifier: MIT
// A resolved scene as TOML a user can save and rerun (`gouge show`): every key a command reads, with the value it
// would use and, beside it, its default, what is allowed and its unit.
#pragma once

#include <string>
#include <vector>

#include "gouge/io/config.hpp"

namespace gouge::io {

// The command a scene is for: `asked` unless it is "auto"; then from the scene's tables: [step] is "dem step", the
// DEM's tables ([geometry], [loading], [contact], [numerics], [preparation], [run]) are "dem run", else "slider".
[[nodiscard]] std::string scene_command(const Config& cfg, const std::string& asked);

// Reads the scene as `command` ("slider", "dem run" or "dem step") would: every key checked and marked read, unknown
// keys refused (InputError). overrides are the --set texts (a `dem run` length or sampling key they set supersedes
// the file's alternative).
void read_scene_for(Config& cfg, const std::string& command, const std::vector<std::string>& overrides);

// The unit of a slider key (the slider's dimensionless units; physical keys carry theirs in the value).
[[nodiscard]] std::string slider_key_unit(const std::string& key);

// A value of Config::resolved() as TOML: numbers that read back to the same double (a float keeps its point),
// quoted strings, and a physical quantity ({value, unit, si}) as "VALUE UNIT".
[[nodiscard]] std::string toml_value(const nlohmann::json& v);

// The keys read so far (read_scene_for first) as TOML, by table; each followed by a comment with its default, what
// is allowed and its unit; a key left to its default is commented out. version names the gouge that wrote it.
[[nodiscard]] std::string resolved_toml(const Config& cfg, const std::string& command, const std::string& version);

}  // namespace gouge::io
