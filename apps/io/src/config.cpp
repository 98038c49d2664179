// SPDX-License-Identifier: MIT
// Scene reading: TOML flattening, overrides, typed and range-checked access, unknown-key rejection.
#include "gouge/io/config.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include <toml.hpp>

#include "toml_text.hpp"

#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"

namespace gouge::io {

namespace {

std::string format_number(double v) { return shortest(v); }

// A TOML file (what names it in messages); InputError if it is missing, a directory, unreadable or not TOML.
toml::value read_toml_file(const std::filesystem::path& file, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(what + " '" + file.string() + "' does not exist");
  if (std::filesystem::is_directory(file, ec))
    throw InputError(what + " '" + file.string() + "' is a directory: give the TOML file in it");
  std::ifstream is(file, std::ios::binary);
  if (!is) throw InputError(what + " '" + file.string() + "' cannot be read: " + std::strerror(errno));
  try {
    return toml::parse(is, file.string());
  } catch (const toml::exception& e) {
    throw InputError(what + " '" + file.string() + "' is not valid TOML: " + e.what());
  } catch (const std::exception& e) {
    throw InputError(what + " '" + file.string() + "' cannot be read: " + e.what());
  }
}

// Whether two dotted keys name the same value, or one a table holding the other ("step" and "step.V1").
bool keys_overlap(const std::string& a, const std::string& b) {
  return a == b || a.rfind(b + ".", 0) == 0 || b.rfind(a + ".", 0) == 0;
}

// The key of an override "KEY=VALUE" (the whole text if it has no '=').
std::string override_key(const std::string& o) { return o.substr(0, o.find('=')); }

}  // namespace

std::vector<std::string> with_preset(const std::vector<std::string>& preset, const std::vector<std::string>& overrides) {
  std::vector<std::string> out;
  for (const auto& p : preset) {
    bool replaced = false;
    for (const auto& o : overrides) replaced = replaced || keys_overlap(override_key(p), override_key(o));
    if (!replaced) out.push_back(p);
  }
  out.insert(out.end(), overrides.begin(), overrides.end());
  return out;
}

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::text() const {
  const bool has_lo = lo > -1e307, has_hi = hi < 1e307;
  if (has_lo && has_hi)
    return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) + (hi_open ? ")" : "]");
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + format_number(hi);
  return "any finite number";
}

Config Config::load(const std::optional<std::filesystem::path>& file, const std::vector<std::string>& overrides) {
  Config cfg;
  auto add = [&cfg](auto&& self, const std::string& prefix, const toml::value& v) -> void {
    if (v.is_table()) {
      for (const auto& [k, sub] : v.as_table()) self(self, prefix.empty() ? k : prefix + "." + k, sub);
      return;
    }
    Leaf leaf;
    leaf.shown = detail::toml_text(v);
    if (v.is_floating()) {
      leaf.kind = "number";
      leaf.number = v.as_floating();
    } else if (v.is_integer()) {
      leaf.kind = "integer";
      leaf.integer = v.as_integer();
      leaf.number = static_cast<double>(leaf.integer);
    } else if (v.is_string()) {
      leaf.kind = "string";
      leaf.text = v.as_string().str;
      leaf.shown = "\"" + leaf.text + "\"";
    } else if (v.is_boolean()) {
      leaf.kind = "boolean";
      leaf.boolean = v.as_boolean();
    } else {
      leaf.kind = "other";
    }
    cfg.leaves_[prefix] = leaf;
  };
  if (file) {
    cfg.source_ = file->string();
    add(add, "", read_toml_file(*file, "scene file"));
  }
  std::map<std::string, std::string> given;  // key -> its --set text, to refuse a key set twice
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set '" + o + "' is not of the form KEY=VALUE (e.g. --set slider.C=0.5)");
    const std::string key = o.substr(0, eq);
    const std::string text = o.substr(eq + 1);
    if (o.find_first_of("\n\r") != std::string::npos)
      throw InputError("--set '" + o + "' spans several lines: give one KEY=VALUE per --set");
    for (const auto& [k, before] : given)
      if (keys_overlap(k, key))
        throw InputError("--set '" + o + "' and --set '" + before + "' both set key '" + (k.size() < key.size() ? k : key) +
                         "': give each key once");
    given.emplace(key, o);
    toml::value parsed;
    bool ok = false;
    try {
      std::istringstream is("v = " + text);
      const toml::value doc = toml::parse(is, "--set");
      parsed = toml::find(doc, "v");
      ok = doc.as_table().size() == 1;
    } catch (const std::exception&) {
      ok = false;
    }
    if (!ok) parsed = toml::value(text);  // a bare word: a string
    // An override replaces the key and anything below it.
    for (auto it = cfg.leaves_.lower_bound(key + "."); it != cfg.leaves_.end() && it->first.rfind(key + ".", 0) == 0;)
      it = cfg.leaves_.erase(it);
    add(add, key, parsed);
  }
  return cfg;
}

bool Config::has(const std::string& key) const {
  if (leaves_.count(key)) return true;
  auto it = leaves_.lower_bound(key + ".");
  return it != leaves_.end() && it->first.rfind(key + ".", 0) == 0;
}

const Config::Leaf* Config::find(const std::string& key) {
  auto it = leaves_.find(key);
  if (it == leaves_.end()) {
    if (has(key)) throw InputError("key '" + key + "' is a table here, but a single value is expected");
    return nullptr;
  }
  read_.insert(key);
  return &it->second;
}

void Config::wrong_type(const std::string& key, const Leaf& leaf, const std::string& expected) const {
  throw InputError("key '" + key + "' = " + leaf.shown + " has the wrong type: expected " + expected, key, leaf.shown,
                   expected);
}

void Config::check(const std::string& key, double v, const Range& range, const std::string& shown) const {
  if (!range.contains(v)) throw out_of_range(key, shown, range.text());
}

void Config::record(const std::string& key, const nlohmann::json& value, const std::string& allowed) {
  set_dotted(used_, key, value);
  Resolved& r = resolved_[key];
  r.value = value;
  r.given = leaves_.count(key) > 0 || has(key);
  if (!allowed.empty()) r.allowed = allowed;
}

void Config::record_default(const std::string& key, const nlohmann::json& fallback, const std::string& allowed) {
  if (!resolved_.count(key)) record(key, fallback, allowed);
  resolved_[key].fallback = fallback;
}

namespace {
std::string allowed_text(const Range& r) { return r.lo > -1e307 || r.hi < 1e307 ? r.text() : std::string(); }
}  // namespace

std::optional<double> Config::number(const std::string& key, Range range) {
  const Leaf* leaf = find(key);
  if (!leaf) return std::nullopt;
  if (leaf->kind != "number" && leaf->kind != "integer") wrong_type(key, *leaf, "a number");
  check(key, leaf->number, range, leaf->shown);
  record(key, leaf->number, allowed_text(range));
  return leaf->number;
}

double Config::number(const std::string& key, double fallback, Range range) {
  const auto v = number(key, range);
  record_default(key, fallback, allowed_text(range));
  return v ? *v : fallback;
}

std::optional<std::int64_t> Config::integer(const std::string& key, Range range) {
  const Leaf* leaf = find(key);
  if (!leaf) return std::nullopt;
  if (leaf->kind != "integer") wrong_type(key, *leaf, "an integer");
  check(key, leaf->number, range, leaf->shown);
  record(key, leaf->integer, allowed_text(range));
  return leaf->integer;
}

std::int64_t Config::integer(const std::string& key, std::int64_t fallback, Range range) {
  const auto v = integer(key, range);
  record_default(key, fallback, allowed_text(range));
  return v ? *v : fallback;
}

std::optional<std::string> Config::string(const std::string& key) {
  const Leaf* leaf = find(key);
  if (!leaf) return std::nullopt;
  if (leaf->kind != "string") wrong_type(key, *leaf, "a string");
  record(key, leaf->text);
  return leaf->text;
}

std::string Config::string(const std::string& key, const std::string& fallback) {
  const auto v = string(key);
  record_default(key, fallback);
  return v ? *v : fallback;
}

std::string Config::choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices) {
  const std::string v = string(key, fallback);
  std::string allowed;
  for (const auto& c : choices) allowed += (allowed.empty() ? "" : ", ") + ("\"" + c + "\"");
  resolved_[key].allowed = "one of " + allowed;
  for (const auto& c : choices)
    if (c == v) return v;
  throw InputError("key '" + key + "' = \"" + v + "\" is not allowed: expected one of " + allowed, key, "\"" + v + "\"",
                   "one of " + allowed);
}

std::optional<bool> Config::boolean(const std::string& key) {
  const Leaf* leaf = find(key);
  if (!leaf) return std::nullopt;
  if (leaf->kind != "boolean") wrong_type(key, *leaf, "true or false");
  record(key, leaf->boolean);
  return leaf->boolean;
}

bool Config::boolean(const std::string& key, bool fallback) {
  const auto v = boolean(key);
  record_default(key, fallback);
  return v ? *v : fallback;
}

std::optional<double> Config::quantity(const std::string& key, const std::map<std::string, double>& units, Range range) {
  std::string allowed;
  for (const auto& [u, f] : units) allowed += (allowed.empty() ? "" : ", ") + ("\"" + u + "\"");
  double value = 0.0;
  std::string unit, shown;
  if (leaves_.count(key)) {
    const Leaf* leaf = find(key);
    if (leaf->kind != "string")
      throw InputError("key '" + key + "' = " + leaf->shown +
                           " has no unit: write it as \"<number> <unit>\" with unit one of " + allowed +
                           " (or as {value = ..., unit = \"...\"})",
                       key, leaf->shown, "\"<number> <unit>\" with unit one of " + allowed);
    std::istringstream is(leaf->text);
    std::string rest;
    if (!(is >> value) || !(is >> unit) || (is >> rest))
      throw InputError("key '" + key + "' = " + leaf->shown + " is not \"<number> <unit>\" with unit one of " + allowed, key,
                       leaf->shown, "\"<number> <unit>\" with unit one of " + allowed);
    shown = leaf->shown;
  } else if (has(key)) {
    const auto v = number(key + ".value");
    const auto u = string(key + ".unit");
    for (auto it = leaves_.lower_bound(key + "."); it != leaves_.end() && it->first.rfind(key + ".", 0) == 0; ++it)
      if (it->first != key + ".value" && it->first != key + ".unit")
        throw InputError("key '" + it->first + "' is not allowed: a quantity has only 'value' and 'unit'");
    if (!v) throw InputError("key '" + key + ".value' is missing: a quantity needs a value and a unit");
    if (!u) throw InputError("key '" + key + ".unit' is missing: allowed units are " + allowed);
    value = *v;
    unit = *u;
    shown = format_number(value) + " " + unit;
  } else {
    return std::nullopt;
  }
  const auto it = units.find(unit);
  if (it == units.end())
    throw InputError("key '" + key + "' has unit \"" + unit + "\", which is not allowed: expected one of " + allowed, key,
                     shown, "units " + allowed);
  const double si = value * it->second;
  check(key, si, range, shown);
  record(key, nlohmann::json{{"value", value}, {"unit", unit}, {"si", si}}, allowed_text(range));
  resolved_[key].allowed = (resolved_[key].allowed.empty() ? "" : resolved_[key].allowed + " (SI); ") + "units " + allowed;
  return si;
}

void Config::accept(const std::string& key) {
  for (auto it = leaves_.lower_bound(key); it != leaves_.end() && it->first.rfind(key, 0) == 0; ++it)
    if (it->first == key || it->first[key.size()] == '.') read_.insert(it->first);
}

void Config::reject_unknown() const {
  for (const auto& [key, leaf] : leaves_)
    if (!read_.count(key))
      throw InputError("key '" + key + "' = " + leaf.shown + " is not a known key here (see --help for the keys)", key,
                       leaf.shown, "");
}

double csv_bytes(double rows, double numbers_per_row) { return rows * numbers_per_row * 18.0; }

void limit_output_size(Config& cfg, double bytes, const std::string& what) {
  const double limit = cfg.number("output.max_bytes", 1e9, Range::positive());
  if (!(bytes > limit)) return;
  char size[32];
  std::snprintf(size, sizeof size, bytes >= 1e9 ? "%.1f GB" : "%.1f MB", bytes >= 1e9 ? bytes / 1e9 : bytes / 1e6);
  throw InputError("the outputs would take about " + std::string(size) + " (" + what + "), more than output.max_bytes = " +
                   shortest(limit) + " bytes: ask for fewer rows, or raise output.max_bytes");
}

void set_dotted(nlohmann::json& object, const std::string& key, const nlohmann::json& value) {
  nlohmann::json* node = &object;
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    if (dot == std::string::npos) {
      (*node)[key.substr(start)] = value;
      return;
    }
    node = &(*node)[key.substr(start, dot - start)];
    start = dot + 1;
  }
}

}  // namespace gouge::io
