// SPDX-License-Identifier: MIT
// `gouge dem campaign`: velocity steps on independent layers (gouge::experiments::run_layer), groups of
// layers run by the experiments' worker pool (campaign_runner.hpp), one JSON file per finished layer;
// rerunning resumes from those files.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/dem/errors.hpp>
#include <gouge/experiments/campaign_runner.hpp>
#include <gouge/experiments/layer_steps.hpp>
#include <nlohmann/json.hpp>
#include <toml.hpp>

#include "commands.hpp"
#include <gouge/io/config.hpp>
#include <gouge/io/dem_scene.hpp>
#include "errors.hpp"
#include "fit_campaign.hpp"
#include "gouge_version.hpp"
#include <gouge/io/output.hpp>

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* layer_format = "gouge-layer-steps-1";

struct CampaignCliOptions {
  std::string campaign;
  std::string out;
  int jobs = 1;
  std::optional<int> layers;   // at most this many layers per group in this run (the rest stay to do)
  std::vector<std::string> groups;  // only these groups
};

// One group: its name and records beside what the runner needs (scene, protocol, layers, first seed).
struct Group {
  std::string name;
  experiments::LayerGroupSpec spec;
  json scene_record;            // the resolved scene (every engine key)
  json protocol_record;
};

const char* campaign_help =
    "Campaign file (TOML):\n"
    "  scene = \"FILE\"            base scene (engine keys of `gouge dem run`), relative to the campaign file\n"
    "  set = [\"KEY=VALUE\", ...]  scene overrides for every group\n"
    "  [protocol]                 layer-protocol keys for every group (below)\n"
    "  [[group]]                  one or more: name (letters, digits, _ -), layers (>= 1), first_seed (>= 0),\n"
    "                             and optionally scene, set (appended), and any protocol key (overrides)\n"
    "Protocol keys (DEM units; docs/velocity-step.md):\n"
    "  V_prepare 3e-3, prepare_strain 1, V1 1e-4, settle_slip 3 [d]     preparation, then at V1\n"
    "  gate_slip 1 [d], gate_batches 10, gate_sigma 2, extend_slip 1 [d], max_extensions 2   stationarity gate\n"
    "  V2 = [1e-3, ...], origins 1, origin_spacing 1 [d], before_slip 0.5 [d]                steps\n"
    "  record_slip 8 [d], record_time 15 [H sqrt(m/(P d))], first_slip 0.002 [d], log_per_decade 20,\n"
    "  uniform_samples 40, trace_slip 0.05 [d]                                             record\n"
    "Outputs: DIR/campaign.json (the resolved groups), DIR/GROUP/layer_SEED.json (one per finished layer,\n"
    "written atomically). Rerunning the same command skips finished layers; a layer file made with another\n"
    "scene or protocol is refused. A killed run loses at most the layers that were running.\n";

std::string shown(const toml::value& v) {
  std::ostringstream os;
  os << v;
  std::string s = os.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

double number_of(const toml::value& v, const std::string& key) {
  if (v.is_floating()) return v.as_floating();
  if (v.is_integer()) return static_cast<double>(v.as_integer());
  throw InputError("campaign key '" + key + "' = " + shown(v) + ": allowed a number");
}
int integer_of(const toml::value& v, const std::string& key) {
  if (!v.is_integer() || v.as_integer() < -1000000000 || v.as_integer() > 1000000000)
    throw InputError("campaign key '" + key + "' = " + shown(v) + ": allowed a whole number");
  return static_cast<int>(v.as_integer());
}

// Applies the protocol keys of table t (context names where they are, for messages); returns the keys it did not know.
void apply_protocol(experiments::LayerProtocol& p, const toml::value& t, const std::string& context,
                    const std::set<std::string>& other_keys) {
  auto& pr = p;
  const std::map<std::string, double*> numbers{
      {"V_prepare", &pr.V_prepare},     {"prepare_strain", &pr.prepare_strain}, {"V1", &pr.V1},
      {"settle_slip", &pr.settle_slip}, {"gate_slip", &pr.gate_slip},           {"gate_sigma", &pr.gate_sigma},
      {"extend_slip", &pr.extend_slip}, {"origin_spacing", &pr.origin_spacing}, {"before_slip", &pr.before_slip},
      {"record_slip", &pr.record_slip}, {"record_time", &pr.record_time},       {"first_slip", &pr.first_slip},
      {"trace_slip", &pr.trace_slip}};
  const std::map<std::string, int*> integers{{"gate_batches", &pr.gate_batches},
                                             {"max_extensions", &pr.max_extensions},
                                             {"origins", &pr.origins},
                                             {"log_per_decade", &pr.log_per_decade},
                                             {"uniform_samples", &pr.uniform_samples}};
  for (const auto& [k, v] : t.as_table()) {
    const std::string key = context + k;
    if (other_keys.count(k)) continue;
    if (auto it = numbers.find(k); it != numbers.end()) {
      *it->second = number_of(v, key);
    } else if (auto jt = integers.find(k); jt != integers.end()) {
      *jt->second = integer_of(v, key);
    } else if (k == "V2") {
      if (!v.is_array() || v.as_array().empty())
        throw InputError("campaign key '" + key + "' = " + shown(v) + ": allowed a non-empty array of velocities");
      p.V2.clear();
      for (const auto& e : v.as_array()) p.V2.push_back(number_of(e, key));
    } else {
      throw InputError("campaign key '" + key + "' is not a known key (see `gouge dem campaign --help`)");
    }
  }
}

json protocol_json(const experiments::LayerProtocol& p) {
  return json{{"V_prepare", p.V_prepare},     {"prepare_strain", p.prepare_strain}, {"V1", p.V1},
              {"settle_slip", p.settle_slip}, {"gate_slip", p.gate_slip},           {"gate_batches", p.gate_batches},
              {"gate_sigma", p.gate_sigma},   {"extend_slip", p.extend_slip},       {"max_extensions", p.max_extensions},
              {"V2", p.V2},                   {"origins", p.origins},               {"origin_spacing", p.origin_spacing},
              {"before_slip", p.before_slip}, {"record_slip", p.record_slip},       {"record_time", p.record_time},
              {"first_slip", p.first_slip},   {"log_per_decade", p.log_per_decade}, {"uniform_samples", p.uniform_samples},
              {"trace_slip", p.trace_slip}};
}

std::vector<std::string> string_array(const toml::value& v, const std::string& key) {
  if (!v.is_array()) throw InputError("campaign key '" + key + "' = " + shown(v) + ": allowed an array of \"KEY=VALUE\" strings");
  std::vector<std::string> out;
  for (const auto& e : v.as_array()) {
    if (!e.is_string()) throw InputError("campaign key '" + key + "' = " + shown(v) + ": allowed an array of \"KEY=VALUE\" strings");
    out.push_back(e.as_string().str);
  }
  return out;
}

std::vector<Group> read_campaign(const fs::path& file) {
  if (!fs::is_regular_file(file)) throw InputError("campaign file '" + file.string() + "' does not exist or is not a file");
  toml::value doc;
  try {
    doc = toml::parse(file.string());
  } catch (const std::exception& e) {
    throw InputError("campaign file '" + file.string() + "' is not valid TOML: " + e.what());
  }
  const fs::path base = file.parent_path();
  std::optional<fs::path> scene;
  std::vector<std::string> set;
  experiments::LayerProtocol defaults;
  for (const auto& [k, v] : doc.as_table()) {
    if (k == "scene") {
      if (!v.is_string()) throw InputError("campaign key 'scene' = " + shown(v) + ": allowed a file name");
      scene = base / v.as_string().str;
    } else if (k == "set") {
      set = string_array(v, "set");
    } else if (k == "protocol") {
      if (!v.is_table()) throw InputError("campaign key 'protocol' must be a table");
      apply_protocol(defaults, v, "protocol.", {});
    } else if (k != "group") {
      throw InputError("campaign key '" + k + "' is not a known key (allowed: scene, set, protocol, group)");
    }
  }
  if (!doc.contains("group") || !doc.at("group").is_array() || doc.at("group").as_array().empty())
    throw InputError("campaign file '" + file.string() + "': no [[group]] (allowed: one or more)");
  std::vector<Group> groups;
  std::set<std::string> names;
  const std::set<std::string> group_keys{"name", "layers", "first_seed", "scene", "set"};
  for (const auto& g : doc.at("group").as_array()) {
    if (!g.is_table()) throw InputError("campaign: every [[group]] must be a table");
    Group out;
    if (!g.contains("name") || !g.at("name").is_string())
      throw InputError("campaign: a [[group]] lacks its name (allowed: letters, digits, _ and -)");
    out.name = g.at("name").as_string().str;
    const std::string ctx = "group " + out.name + ": ";
    if (out.name.empty() || out.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != std::string::npos)
      throw InputError("campaign key 'group.name' = \"" + out.name + "\": allowed letters, digits, _ and - (it names a folder)");
    if (!names.insert(out.name).second) throw InputError("campaign key 'group.name' = \"" + out.name + "\" appears twice");
    out.spec.layers = g.contains("layers") ? integer_of(g.at("layers"), ctx + "layers") : 1;
    if (out.spec.layers < 1 || out.spec.layers > 100000) throw InputError("campaign key '" + ctx + "layers' = " + std::to_string(out.spec.layers) + ": allowed [1, 100000]");
    const int seed = g.contains("first_seed") ? integer_of(g.at("first_seed"), ctx + "first_seed") : 1;
    if (seed < 0) throw InputError("campaign key '" + ctx + "first_seed' = " + std::to_string(seed) + ": allowed >= 0");
    out.spec.first_seed = static_cast<std::uint64_t>(seed);
    std::optional<fs::path> gscene = scene;
    if (g.contains("scene")) {
      if (!g.at("scene").is_string()) throw InputError("campaign key '" + ctx + "scene' = " + shown(g.at("scene")) + ": allowed a file name");
      gscene = base / g.at("scene").as_string().str;
    }
    std::vector<std::string> gset = set;
    if (g.contains("set"))
      for (auto& s : string_array(g.at("set"), ctx + "set")) gset.push_back(s);
    out.spec.protocol = defaults;
    apply_protocol(out.spec.protocol, g, ctx, group_keys);
    try {
      experiments::validate(out.spec.protocol);
    } catch (const dem::InvalidParameter& e) {
      throw InputError(ctx + e.what());
    }
    out.protocol_record = protocol_json(out.spec.protocol);
    io::Config cfg = io::Config::load(gscene, gset);
    io::DemRunSpec spec = io::read_dem_scene(cfg, false, gset);
    out.spec.scene = spec.scene;
    out.scene_record = io::scene_json(spec.scene);
    groups.push_back(std::move(out));
  }
  return groups;
}

json trace_json(const experiments::Trace& t) {
  return json{{"x", t.x},   {"t", t.t}, {"mu_top", t.mu_top}, {"mu_bottom", t.mu_bottom},
              {"mu", t.mu}, {"H", t.H}, {"v", t.v}};
}
json gate_json(const experiments::GateResult& g) {
  return json{{"passed", g.passed},   {"extensions", g.extensions},     {"window_slip", g.window_slip},
              {"drift_H", g.drift_H}, {"drift_H_err", g.drift_H_err},   {"drift_mu", g.drift_mu},
              {"drift_mu_err", g.drift_mu_err}};
}

json layer_json(const Group& g, const experiments::LayerRecord& r, double seconds) {
  json origins = json::array();
  for (const auto& o : r.origins) {
    json branches = json::array();
    for (const auto& b : o.branches)
      branches.push_back(json{{"V2", b.V2}, {"window_slip", b.window_slip}, {"after", trace_json(b.after)}});
    origins.push_back(json{{"slip", o.slip},
                           {"H_before", o.H_before},
                           {"mu_top_before", o.mu_top_before},
                           {"mu_bottom_before", o.mu_bottom_before},
                           {"mu_before", o.mu_before},
                           {"v_before", o.v_before},
                           {"drift", gate_json(o.drift)},
                           {"branches", branches}});
  }
  return json{{"format", layer_format},
              {"gouge_version", gouge::version},
              {"git_revision", gouge::git_revision},
              {"group", g.name},
              {"seed", r.seed},
              {"scene", g.scene_record},
              {"protocol", g.protocol_record},
              {"grains", r.grains},
              {"H_prepared", r.H_prepared},
              {"wall_seconds", seconds},
              {"gate", gate_json(r.gate)},
              {"v1", trace_json(r.v1)},
              {"origins", origins}};
}

fs::path layer_path(const fs::path& out, const Group& g, std::uint64_t seed) {
  return out / g.name / ("layer_" + std::to_string(seed) + ".json");
}

// Whether a finished layer file exists for (g, seed); refuses one made with another scene or protocol.
bool layer_done(const fs::path& path, const Group& g) {
  if (!fs::exists(path)) return false;
  json j;
  try {
    std::ifstream is(path);
    j = json::parse(is);
  } catch (const std::exception& e) {
    throw InputError("layer file '" + path.string() + "' is not readable JSON (" + e.what() +
                     "); move it away to run that layer again");
  }
  if (j.value("format", "") != layer_format || normalized_scene(j.value("scene", json())) != normalized_scene(g.scene_record) ||
      j.value("protocol", json()) != g.protocol_record)
    throw InputError("layer file '" + path.string() + "' was made with another scene or protocol than group " + g.name +
                     " of this campaign; use another --out or move it away");
  return true;
}

void run_campaign(const CampaignCliOptions& o) {
  const std::vector<Group> groups = read_campaign(o.campaign);
  for (const auto& name : o.groups) {
    bool found = false;
    for (const auto& g : groups) found = found || g.name == name;
    if (!found) throw InputError("--group '" + name + "' is not a group of " + o.campaign);
  }
  const fs::path out = o.out.empty() ? fs::path("out") / fs::path(o.campaign).stem() : fs::path(o.out);
  std::vector<experiments::LayerGroupSpec> specs;
  std::vector<bool> selected;
  for (const auto& g : groups) {
    specs.push_back(g.spec);
    if (!o.groups.empty()) selected.push_back(std::find(o.groups.begin(), o.groups.end(), g.name) != o.groups.end());
  }
  const experiments::LayerPlan plan = experiments::plan_layers(specs, selected, o.layers, [&](std::size_t g, std::uint64_t seed) {
    return layer_done(layer_path(out, groups[g], seed), groups[g]);
  });
  io::make_output_dir(out);
  json record = json::array();
  for (const auto& g : groups)
    record.push_back(json{{"name", g.name}, {"layers", g.spec.layers}, {"first_seed", g.spec.first_seed},
                          {"scene", g.scene_record}, {"protocol", g.protocol_record}});
  io::atomic_write(out / "campaign.json",
               json{{"campaign", o.campaign}, {"git_revision", gouge::git_revision}, {"groups", record}}.dump(2) + "\n");

  const bool show = progress_on_terminal();
  std::map<int, std::string> running;  // worker -> its line
  std::size_t finished = 0;
  const auto start = std::chrono::steady_clock::now();
  double last = -1.0;
  auto print = [&](bool force) {  // called under the runner's lock
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!force && (!show || t - last < 1.0)) return;
    last = t;
    std::ostringstream line;
    line << "[gouge dem campaign] layers " << plan.done + finished << "/" << plan.done + plan.todo.size() << " done, "
         << static_cast<long>(t) << " s";
    for (const auto& [w, s] : running) line << " | " << s;
    if (show)
      std::cerr << "\r\033[K" << line.str() << std::flush;
    else
      std::cerr << line.str() << "\n";
  };
  const auto tag = [&](const experiments::LayerJob& job) { return groups[job.group].name + "/" + std::to_string(job.seed); };
  experiments::LayerRunEvents events;
  events.progress = [&](const experiments::LayerJob& job, int worker, const experiments::LayerProgress& p) {
    std::ostringstream s;
    s << tag(job) << " " << p.phase;
    if (p.planned > 0) s << " " << static_cast<int>(100.0 * static_cast<double>(p.done) / static_cast<double>(p.planned)) << "%";
    running[worker] = s.str();
    print(false);
  };
  events.completed = [&](const experiments::LayerJob& job, int worker, const experiments::LayerRecord& r, double seconds) {
    running.erase(worker);
    const fs::path path = layer_path(out, groups[job.group], job.seed);
    fs::create_directories(path.parent_path());
    io::atomic_write(path, layer_json(groups[job.group], r, seconds).dump() + "\n");
    ++finished;
    if (!show) std::cerr << "[gouge dem campaign] " << tag(job) << " done in " << static_cast<long>(seconds) << " s"
                         << (r.gate.passed ? "" : " (stationarity gate not passed: flagged)") << "\n";
    print(false);
  };
  const experiments::LayerRunOutcome result = experiments::run_layers(specs, plan.todo, o.jobs, events);
  if (show) std::cerr << "\n";
  if (!result.failures.empty())
    throw RunFailure("campaign layer " + tag(result.failures.front().first) + ": " + result.failures.front().second +
                     " (finished layers are kept in " + out.string() + ")");
  std::size_t remaining = 0;
  for (const auto& g : groups)
    for (int k = 0; k < g.spec.layers; ++k)
      if (!fs::exists(layer_path(out, g, g.spec.first_seed + static_cast<std::uint64_t>(k)))) ++remaining;
  std::cout << "campaign: " << result.finished << " layers run, " << plan.done << " already done, " << remaining
            << " still to run -> " << out.string() << "\n";
}

}  // namespace

void add_dem_campaign_command(CLI::App& dem) {
  auto opts = std::make_shared<CampaignCliOptions>();
  CLI::App* cmd = dem.add_subcommand("campaign", "Velocity steps on independent layers, resumable: one file per layer");
  cmd->add_option("campaign", opts->campaign, "Campaign TOML")->required();
  cmd->add_option("--out", opts->out, "Output directory (default out/CAMPAIGN)");
  cmd->add_option("--jobs", opts->jobs, "Layers run at once (one thread each)")->check(CLI::Range(1, 64));
  cmd->add_option("--layers", opts->layers, "Run at most the first N layers of each group now (a chunk; rerun for more)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--group", opts->groups, "Run only this group (repeatable)");
  cmd->footer(campaign_help);
  cmd->callback([opts] {
    with_errors("campaign", [&] { run_campaign(*opts); });
  });
}

}  // namespace gouge::cli
