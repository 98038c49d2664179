// SPDX-License-Identifier: MIT
// The files of a velocity-step campaign (see campaign.hpp).
#include "gouge/io/campaign.hpp"

#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include <toml.hpp>

#include "toml_text.hpp"

#include "gouge/dem/errors.hpp"
#include "gouge/dem/simulation.hpp"
#include "gouge/io/config.hpp"
#include "gouge/io/dem_scene.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"
#include "gouge_version.hpp"

namespace gouge::io {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* layer_format = "gouge-layer-steps-1";
constexpr const char* checkpoint_format = "gouge-layer-checkpoint-1";

// One group: its name and records beside what the runner needs (scene, protocol, layers, first seed).

experiments::Trace trace_from(const json& j) {
  experiments::Trace t;
  t.x = j.at("x").get<std::vector<double>>();
  t.t = j.at("t").get<std::vector<double>>();
  t.mu_top = j.at("mu_top").get<std::vector<double>>();
  t.mu_bottom = j.at("mu_bottom").get<std::vector<double>>();
  t.mu = j.at("mu").get<std::vector<double>>();
  t.H = j.at("H").get<std::vector<double>>();
  t.v = j.at("v").get<std::vector<double>>();
  const std::size_t n = t.x.size();
  for (const auto* v : {&t.t, &t.mu_top, &t.mu_bottom, &t.mu, &t.H, &t.v})
    if (v->size() != n) throw std::runtime_error("a trace's columns differ in length");
  return t;
}
experiments::GateResult gate_from(const json& j) {
  experiments::GateResult g;
  g.passed = j.at("passed").get<bool>();
  g.extensions = j.at("extensions").get<int>();
  g.window_slip = j.at("window_slip").get<double>();
  g.drift_H = j.at("drift_H").get<double>();
  g.drift_H_err = j.at("drift_H_err").get<double>();
  g.drift_mu = j.at("drift_mu").get<double>();
  g.drift_mu_err = j.at("drift_mu_err").get<double>();
  return g;
}
}  // namespace

std::string campaign_help() {
  return "Campaign file (TOML):\n"
         "  scene = \"FILE\"            base scene (engine keys of `gouge dem run`), relative to the campaign file\n"
         "  set = [\"KEY=VALUE\", ...]  scene overrides for every group\n"
         "  [protocol]                 layer-protocol keys for every group (below)\n"
         "  [[group]]                  one or more: name (letters, digits, _ -), layers (>= 1), first_seed (>= 0),\n"
         "                             and optionally scene, set (after the campaign's: a key in both takes the\n"
         "                             group's value), and any protocol key (overrides)\n"
         "Protocol keys (DEM units; docs/velocity-step.md):\n"
         "  V_prepare 3e-3, prepare_strain 1, V1 1e-4, settle_slip 3 [d]     preparation, then at V1\n"
         "  gate_slip 1 [d], gate_batches 10, gate_sigma 2, extend_slip 1 [d], max_extensions 2   stationarity gate\n"
         "  V2 = [1e-3, ...], origins 1, origin_spacing 1 [d], before_slip 0.5 [d]                steps\n"
         "  record_slip 8 [d], record_time 15 [H sqrt(m/(P d))], first_slip 0.002 [d], log_per_decade 20,\n"
         "  uniform_samples 40, trace_slip 0.05 [d]                                             record\n"
         "Outputs: DIR/campaign.json (the resolved groups), DIR/GROUP/layer_SEED.json (one per finished layer,\n"
         "written atomically). Rerunning the same command skips finished layers; a layer file made with another\n"
         "scene or protocol is refused. A running layer checkpoints DIR/GROUP/layer_SEED.resume (atomically, at the\n"
         "end of its pre-shear, at each time origin and after each branch; removed when its file is written): a\n"
         "killed run resumes it from there and records what the uninterrupted run records.\n";
}

namespace {

double number_of(const toml::value& v, const std::string& key) {
  if (v.is_floating()) return v.as_floating();
  if (v.is_integer()) return static_cast<double>(v.as_integer());
  throw InputError("campaign key '" + key + "' = " + detail::toml_text(v) + ": allowed a number");
}
int integer_of(const toml::value& v, const std::string& key) {
  if (!v.is_integer() || v.as_integer() < -1000000000 || v.as_integer() > 1000000000)
    throw InputError("campaign key '" + key + "' = " + detail::toml_text(v) + ": allowed a whole number");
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
        throw InputError("campaign key '" + key + "' = " + detail::toml_text(v) +
                         ": allowed a non-empty array of velocities");
      p.V2.clear();
      for (const auto& e : v.as_array()) p.V2.push_back(number_of(e, key));
    } else {
      throw InputError("campaign key '" + key + "' is not a known key (see `gouge dem campaign --help`)");
    }
  }
}

}  // namespace

json protocol_json(const experiments::LayerProtocol& p) {
  return json{{"V_prepare", p.V_prepare},
              {"prepare_strain", p.prepare_strain},
              {"V1", p.V1},
              {"settle_slip", p.settle_slip},
              {"gate_slip", p.gate_slip},
              {"gate_batches", p.gate_batches},
              {"gate_sigma", p.gate_sigma},
              {"extend_slip", p.extend_slip},
              {"max_extensions", p.max_extensions},
              {"V2", p.V2},
              {"origins", p.origins},
              {"origin_spacing", p.origin_spacing},
              {"before_slip", p.before_slip},
              {"record_slip", p.record_slip},
              {"record_time", p.record_time},
              {"first_slip", p.first_slip},
              {"log_per_decade", p.log_per_decade},
              {"uniform_samples", p.uniform_samples},
              {"trace_slip", p.trace_slip}};
}

namespace {

std::vector<std::string> string_array(const toml::value& v, const std::string& key) {
  if (!v.is_array())
    throw InputError("campaign key '" + key + "' = " + detail::toml_text(v) + ": allowed an array of \"KEY=VALUE\" strings");
  std::vector<std::string> out;
  for (const auto& e : v.as_array()) {
    if (!e.is_string())
      throw InputError("campaign key '" + key + "' = " + detail::toml_text(v) +
                       ": allowed an array of \"KEY=VALUE\" strings");
    out.push_back(e.as_string().str);
  }
  return out;
}

}  // namespace

std::vector<CampaignGroup> read_campaign(const fs::path& file) {
  const toml::value doc = detail::parse_toml_file(file, "campaign");
  const fs::path base = file.parent_path();
  std::optional<fs::path> scene;
  std::vector<std::string> set;
  experiments::LayerProtocol defaults;
  for (const auto& [k, v] : doc.as_table()) {
    if (k == "scene") {
      if (!v.is_string()) throw InputError("campaign key 'scene' = " + detail::toml_text(v) + ": allowed a file name");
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
  std::vector<CampaignGroup> groups;
  std::set<std::string> names;
  const std::set<std::string> group_keys{"name", "layers", "first_seed", "scene", "set"};
  for (const auto& g : doc.at("group").as_array()) {
    if (!g.is_table()) throw InputError("campaign: every [[group]] must be a table");
    CampaignGroup out;
    if (!g.contains("name") || !g.at("name").is_string())
      throw InputError("campaign: a [[group]] lacks its name (allowed: letters, digits, _ and -)");
    out.name = g.at("name").as_string().str;
    const std::string ctx = "group " + out.name + ": ";
    if (out.name.empty() ||
        out.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != std::string::npos)
      throw InputError("campaign key 'group.name' = \"" + out.name +
                       "\": allowed letters, digits, _ and - (it names a folder)");
    if (!names.insert(out.name).second) throw InputError("campaign key 'group.name' = \"" + out.name + "\" appears twice");
    out.spec.layers = g.contains("layers") ? integer_of(g.at("layers"), ctx + "layers") : 1;
    if (out.spec.layers < 1 || out.spec.layers > 100000)
      throw InputError("campaign key '" + ctx + "layers' = " + std::to_string(out.spec.layers) + ": allowed [1, 100000]");
    const int seed = g.contains("first_seed") ? integer_of(g.at("first_seed"), ctx + "first_seed") : 1;
    if (seed < 0) throw InputError("campaign key '" + ctx + "first_seed' = " + std::to_string(seed) + ": allowed >= 0");
    out.spec.first_seed = static_cast<std::uint64_t>(seed);
    std::optional<fs::path> gscene = scene;
    if (g.contains("scene")) {
      if (!g.at("scene").is_string())
        throw InputError("campaign key '" + ctx + "scene' = " + detail::toml_text(g.at("scene")) + ": allowed a file name");
      gscene = base / g.at("scene").as_string().str;
    }
    // The group's set after the campaign's: a key both give takes the group's value.
    const std::vector<std::string> gset = g.contains("set") ? with_preset(set, string_array(g.at("set"), ctx + "set")) : set;
    out.spec.protocol = defaults;
    apply_protocol(out.spec.protocol, g, ctx, group_keys);
    try {
      experiments::validate(out.spec.protocol);
    } catch (const dem::InvalidParameter& e) {
      throw InputError(
          ctx + "layer protocol '" + e.field() + "' = " + e.value() + " is out of range: allowed " + e.allowed(), e.field(),
          e.value(), e.allowed());
    }
    out.protocol_record = protocol_json(out.spec.protocol);
    Config cfg = Config::load(gscene, gset);
    DemRunSpec spec = read_dem_scene(cfg, false, gset);
    out.spec.scene = spec.scene;
    out.scene_record = scene_json(spec.scene);
    groups.push_back(std::move(out));
  }
  return groups;
}

namespace {

json trace_json(const experiments::Trace& t) {
  return json{{"x", t.x}, {"t", t.t}, {"mu_top", t.mu_top}, {"mu_bottom", t.mu_bottom}, {"mu", t.mu},
              {"H", t.H}, {"v", t.v}};
}
json gate_json(const experiments::GateResult& g) {
  return json{
      {"passed", g.passed},           {"extensions", g.extensions}, {"window_slip", g.window_slip},  {"drift_H", g.drift_H},
      {"drift_H_err", g.drift_H_err}, {"drift_mu", g.drift_mu},     {"drift_mu_err", g.drift_mu_err}};
}

}  // namespace

json layer_json(const CampaignGroup& g, const experiments::LayerRecord& r, double seconds) {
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

fs::path layer_path(const fs::path& out, const CampaignGroup& g, std::uint64_t seed) {
  return out / g.name / ("layer_" + std::to_string(seed) + ".json");
}

namespace {

// Whether a layer record (layer_json) was made with g's scene and protocol.
bool same_group(const json& layer, const CampaignGroup& g) {
  return normalized_scene(layer.value("scene", json())) == normalized_scene(g.scene_record) &&
         layer.value("protocol", json()) == g.protocol_record;
}

}  // namespace

fs::path checkpoint_path(const fs::path& out, const CampaignGroup& g, std::uint64_t seed) {
  return out / g.name / ("layer_" + std::to_string(seed) + ".resume");
}

void write_layer_checkpoint(const fs::path& path, const CampaignGroup& g, const experiments::LayerCheckpoint& c,
                            double seconds) {
  using Stage = experiments::LayerCheckpoint::Stage;
  const json head{{"format", checkpoint_format},
                  {"layer", layer_json(g, c.record, seconds)},
                  {"stage", c.stage == Stage::pre_sheared ? "pre_sheared" : "at_origin"},
                  {"origin", c.origin},
                  {"branches", c.branches},
                  {"settle_slip", c.settle_slip},
                  {"settle_time", c.settle_time},
                  {"progress", {{"phase", c.progress.phase}, {"done", c.progress.done}, {"planned", c.progress.planned}}},
                  {"engine_bytes", c.engine.size()}};
  atomic_write(path, head.dump() + "\n" + c.engine);
}

experiments::LayerCheckpoint read_layer_checkpoint(const fs::path& path, const CampaignGroup& g, std::uint64_t seed) {
  using Stage = experiments::LayerCheckpoint::Stage;
  const std::string name = "layer checkpoint '" + path.string() + "'";
  const std::string remedy = ": delete it to run that layer from its start";
  std::ifstream is(path, std::ios::binary);
  if (!is) throw InputError(name + " cannot be read" + remedy);
  experiments::LayerCheckpoint c;
  try {
    std::string line;
    if (!std::getline(is, line)) throw std::runtime_error("it is empty");
    const json head = json::parse(line);
    if (head.at("format").get<std::string>() != checkpoint_format)
      throw std::runtime_error("its format is not " + std::string(checkpoint_format));
    const json& layer = head.at("layer");
    if (!same_group(layer, g))
      throw InputError(name + " was made with another scene or protocol than group " + g.name + " of this campaign" +
                       remedy);
    c.record = layer_from_json(layer);
    c.seconds = layer.at("wall_seconds").get<double>();
    const std::string stage = head.at("stage").get<std::string>();
    if (stage != "pre_sheared" && stage != "at_origin") throw std::runtime_error("stage '" + stage + "' is not known");
    c.stage = stage == "pre_sheared" ? Stage::pre_sheared : Stage::at_origin;
    c.origin = head.at("origin").get<int>();
    c.branches = head.at("branches").get<std::size_t>();
    c.settle_slip = head.at("settle_slip").get<double>();
    c.settle_time = head.at("settle_time").get<double>();
    const json& progress = head.at("progress");
    c.progress = {progress.at("phase").get<std::string>(), progress.at("done").get<std::int64_t>(),
                  progress.at("planned").get<std::int64_t>()};
    c.engine.assign(std::istreambuf_iterator<char>(is), std::istreambuf_iterator<char>());
    const auto bytes = head.at("engine_bytes").get<std::size_t>();
    if (c.engine.size() != bytes)
      throw std::runtime_error("its engine state has " + std::to_string(c.engine.size()) + " bytes, its header says " +
                               std::to_string(bytes));
    std::istringstream engine(c.engine, std::ios::in | std::ios::binary);
    (void)dem::Simulation::load(engine);  // every count checked, the payload's CRC-32 against its header's
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(name + " is damaged (" + e.what() + ")" + remedy);
  }
  dem::Scene scene = g.spec.scene;
  scene.seed = seed;
  try {
    experiments::check_resumable(c, scene, g.spec.protocol);
  } catch (const dem::CheckpointError& e) {
    throw InputError(name + " does not fit group " + g.name + " (" + e.what() + ")" + remedy);
  }
  return c;
}

// Whether a finished layer file exists for (g, seed); refuses one made with another scene or protocol.
bool layer_done(const fs::path& path, const CampaignGroup& g) {
  if (!fs::exists(path)) return false;
  json j;
  try {
    std::ifstream is(path);
    j = json::parse(is);
  } catch (const std::exception& e) {
    throw InputError("layer file '" + path.string() + "' is not readable JSON (" + e.what() +
                     "); move it away to run that layer again");
  }
  if (j.value("format", "") != layer_format || !same_group(j, g))
    throw InputError("layer file '" + path.string() + "' was made with another scene or protocol than group " + g.name +
                     " of this campaign; use another --out or move it away");
  return true;
}

experiments::LayerRecord layer_from_json(const json& j) {
  experiments::LayerRecord r;
  r.seed = j.at("seed").get<std::uint64_t>();
  r.grains = j.at("grains").get<std::size_t>();
  r.H_prepared = j.at("H_prepared").get<double>();
  r.gate = gate_from(j.at("gate"));
  r.v1 = trace_from(j.at("v1"));
  for (const auto& o : j.at("origins")) {
    experiments::OriginRecord org;
    org.slip = o.at("slip").get<double>();
    org.H_before = o.at("H_before").get<double>();
    org.mu_top_before = o.at("mu_top_before").get<double>();
    org.mu_bottom_before = o.at("mu_bottom_before").get<double>();
    org.mu_before = o.at("mu_before").get<double>();
    org.v_before = o.at("v_before").get<double>();
    org.drift = gate_from(o.at("drift"));
    for (const auto& b : o.at("branches")) {
      experiments::BranchRecord br;
      br.V2 = b.at("V2").get<double>();
      br.window_slip = b.at("window_slip").get<double>();
      br.after = trace_from(b.at("after"));
      org.branches.push_back(std::move(br));
    }
    r.origins.push_back(std::move(org));
  }
  return r;
}

json read_json_file(const fs::path& p) {
  std::ifstream is(p);
  if (!is) throw InputError("cannot read '" + p.string() + "'");
  try {
    return json::parse(is);
  } catch (const std::exception& e) {
    throw InputError("'" + p.string() + "' is not valid JSON: " + e.what());
  }
}

std::vector<experiments::LayerGroup> read_campaign_layers(const fs::path& dir, json& provenance) {
  const json campaign = read_json_file(dir / "campaign.json");
  std::vector<experiments::LayerGroup> groups;
  for (const auto& g : campaign.at("groups")) {
    experiments::LayerGroup lg;
    lg.name = g.at("name").get<std::string>();
    const json& sc = g.at("scene");
    lg.scene.P = sc.at("loading").at("P").get<double>();
    lg.scene.L = sc.at("geometry").at("L").get<double>();
    lg.scene.H = sc.at("geometry").at("H").get<double>();
    lg.scene.m = sc.at("contact").at("m").get<double>();
    const json& pr = g.at("protocol");
    lg.protocol.V1 = pr.at("V1").get<double>();
    lg.protocol.V2 = pr.at("V2").get<std::vector<double>>();
    json files = json::array();
    const int layers = g.at("layers").get<int>();
    const auto first = g.at("first_seed").get<std::uint64_t>();
    for (int k = 0; k < layers; ++k) {
      const fs::path p = dir / lg.name / ("layer_" + std::to_string(first + static_cast<std::uint64_t>(k)) + ".json");
      if (!fs::exists(p)) continue;  // not run yet
      const json j = read_json_file(p);
      if (normalized_scene(j.value("scene", json())) != normalized_scene(sc) || j.value("protocol", json()) != pr)
        throw InputError("layer file '" + p.string() + "' was made with another scene or protocol than campaign.json says");
      try {
        lg.layers.push_back(layer_from_json(j));
      } catch (const std::exception& e) {
        throw InputError("layer file '" + p.string() + "' is not a layer record: " + e.what());
      }
      files.push_back(json{{"file", fs::relative(p, dir).string()},
                           {"git_revision", j.value("git_revision", "")},
                           {"wall_seconds", j.value("wall_seconds", 0.0)}});
    }
    provenance[lg.name] = files;
    if (!lg.layers.empty()) groups.push_back(std::move(lg));
  }
  if (groups.empty()) throw InputError("campaign '" + dir.string() + "' has no finished layer yet");
  return groups;
}

nlohmann::json normalized_scene(nlohmann::json scene) {
  if (scene.contains("contact") && !scene["contact"].contains("sliding_rule")) scene["contact"]["sliding_rule"] = "paper";
  return scene;
}

bool is_campaign_dir(const std::string& dir) { return fs::exists(fs::path(dir) / "campaign.json"); }

}  // namespace gouge::io
