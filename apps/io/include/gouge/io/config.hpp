// SPDX-License-Identifier: MIT
// A scene: a TOML file plus --set KEY=VALUE overrides, read key by key with types and ranges checked.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gouge::io {

// An allowed range of a number; the text is what the error message shows ("> 0", "in [0, 1]").
struct Range {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  [[nodiscard]] bool contains(double v) const;
  [[nodiscard]] std::string text() const;

  static Range positive() { return {0.0, 1e308, true, false}; }
  static Range non_negative() { return {0.0, 1e308, false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }
  static Range at_least(double lo) { return {lo, 1e308, false, false}; }
  static Range any() { return {}; }
};

// A preset's overrides and the user's --set texts as one list for Config::load: each preset KEY=VALUE whose key the
// user sets (the same key, a table above it or a key below it) is left out, so the user's value wins; the rest of
// the preset comes first, then the user's overrides as given (a key the user sets twice stays an error of load).
[[nodiscard]] std::vector<std::string> with_preset(const std::vector<std::string>& preset,
                                                   const std::vector<std::string>& overrides);

// Flattened scene: every leaf of the TOML document under its dotted key ("slider.C"). Keys that are
// read are marked; reject_unknown() names the first key nobody asked for (a typo, usually).
class Config {
 public:
  // Reads file (if given) then applies overrides "KEY=VALUE" (VALUE parsed as TOML, else a string).
  // Throws InputError on a missing or unreadable file, a parse error or a malformed override.
  static Config load(const std::optional<std::filesystem::path>& file, const std::vector<std::string>& overrides);

  [[nodiscard]] bool has(const std::string& key) const;
  [[nodiscard]] std::optional<double> number(const std::string& key, Range range = Range::any());
  [[nodiscard]] double number(const std::string& key, double fallback, Range range = Range::any());
  [[nodiscard]] std::optional<std::int64_t> integer(const std::string& key, Range range = Range::any());
  [[nodiscard]] std::int64_t integer(const std::string& key, std::int64_t fallback, Range range = Range::any());
  [[nodiscard]] std::optional<std::string> string(const std::string& key);
  [[nodiscard]] std::string string(const std::string& key, const std::string& fallback);
  // A string that must be one of choices.
  [[nodiscard]] std::string choice(const std::string& key, const std::string& fallback,
                                   const std::vector<std::string>& choices);
  [[nodiscard]] std::optional<bool> boolean(const std::string& key);
  [[nodiscard]] bool boolean(const std::string& key, bool fallback);
  // A physical quantity given as a table {value = ..., unit = "..."} or a string "1.5 kg". The unit
  // must be one of units (SI spellings, each with its factor to the SI base). Returns SI.
  [[nodiscard]] std::optional<double> quantity(const std::string& key, const std::map<std::string, double>& units,
                                               Range range = Range::any());

  // Marks key as known even if unread (e.g. keys of an option that was switched off).
  void accept(const std::string& key);
  // Throws InputError naming the first key that was never read or accepted.
  void reject_unknown() const;
  // Every key read so far with its value, for the summary's record of parameters used.
  [[nodiscard]] const nlohmann::json& used() const { return used_; }
  // What `gouge show` prints of one key read so far: the value used, the default (null for a key without one),
  // whether the scene or --set gave it, and what is allowed ("" where any value of its type is).
  struct Resolved {
    nlohmann::json value;
    nlohmann::json fallback;
    bool given = false;
    std::string allowed;
  };
  [[nodiscard]] const std::map<std::string, Resolved>& resolved() const { return resolved_; }
  [[nodiscard]] std::string source() const { return source_; }

 private:
  struct Leaf {
    std::string kind;  // "number", "integer", "string", "boolean", "table", "other"
    double number = 0.0;
    std::int64_t integer = 0;
    std::string text;
    bool boolean = false;
    std::string shown;  // the value as the user wrote it, for messages
  };
  const Leaf* find(const std::string& key);
  [[noreturn]] void wrong_type(const std::string& key, const Leaf& leaf, const std::string& expected) const;
  void check(const std::string& key, double v, const Range& range, const std::string& shown) const;
  void record(const std::string& key, const nlohmann::json& value, const std::string& allowed = "");
  void record_default(const std::string& key, const nlohmann::json& fallback, const std::string& allowed = "");

  std::map<std::string, Leaf> leaves_;
  std::map<std::string, Resolved> resolved_;
  std::set<std::string> read_;
  nlohmann::json used_ = nlohmann::json::object();
  std::string source_;
};

// Output size. The bytes of a CSV table of rows x numbers_per_row numbers written as shortest round-trip
// decimals (about 18 characters each with its separator), for the estimate below.
[[nodiscard]] double csv_bytes(double rows, double numbers_per_row);
// Before anything is written: refuses (InputError, exit 2) a scene whose outputs would take more than
// output.max_bytes (a key of the scene, default 1e9 bytes) with the estimate; what says what was estimated.
void limit_output_size(Config& cfg, double bytes, const std::string& what);

// Sets a dotted key in a JSON object ("a.b" -> {"a": {"b": v}}).
void set_dotted(nlohmann::json& object, const std::string& key, const nlohmann::json& value);

}  // namespace gouge::io
