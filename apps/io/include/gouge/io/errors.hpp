// SPDX-License-Identifier: MIT
// The two failure kinds of gouge::io, with what they are about as data: bad input in a file or an override (the
// key, the value as written, what is allowed), and an output that could not be written (the path, the reason).
#pragma once

#include <stdexcept>
#include <string>

namespace gouge::io {

// Bad input a user can fix: a scene key out of range or of the wrong type, an unknown key, a file that is missing
// or not TOML/JSON, an unusable output path. key(), value() and allowed() are empty where the error is not about
// one key (a missing file); what() is the full message, which names them.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  InputError(const std::string& message, std::string key, std::string value, std::string allowed)
      : std::runtime_error(message), key_(std::move(key)), value_(std::move(value)), allowed_(std::move(allowed)) {}
  [[nodiscard]] const std::string& key() const { return key_; }
  [[nodiscard]] const std::string& value() const { return value_; }
  [[nodiscard]] const std::string& allowed() const { return allowed_; }

 private:
  std::string key_, value_, allowed_;
};

// "key 'KEY' = VALUE is not allowed: allowed ALLOWED", with the three as data.
[[nodiscard]] inline InputError out_of_range(const std::string& key, const std::string& value, const std::string& allowed) {
  return {"key '" + key + "' = " + value + " is not allowed: allowed " + allowed, key, value, allowed};
}

// The same for any typed parameter error of the libraries (gouge::slider, gouge::dem, gouge::experiments), which
// all carry the field, the value as text and the allowed range; key_of maps the library's field to the scene key.
template <class E, class KeyOf>
[[nodiscard]] InputError from_invalid(const E& e, KeyOf&& key_of) {
  return out_of_range(key_of(e.field()), e.value(), e.allowed());
}
template <class E>
[[nodiscard]] InputError from_invalid(const E& e) {
  return out_of_range(e.field(), e.value(), e.allowed());
}

// A library's parameter error as it stands, after a context ("the scene cannot be built: "), with its field, value
// and allowed range as data.
template <class E>
[[nodiscard]] InputError with_context(const std::string& context, const E& e) {
  return {context + e.what(), e.field(), e.value(), e.allowed()};
}

// Writing an output failed once it was open (a full disk, an I/O error): the path and the OS's reason.
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& message, std::string path, std::string reason)
      : std::runtime_error(message), path_(std::move(path)), reason_(std::move(reason)) {}
  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& reason() const { return reason_; }

 private:
  std::string path_, reason_;
};

}  // namespace gouge::io
