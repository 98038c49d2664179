// SPDX-License-Identifier: MIT
// Typed errors of gouge::dem: bad scene parameters and numerical/physical failures during a run.
#pragma once

#include <charconv>
#include <stdexcept>
#include <string>

namespace gouge::dem {

/// A scene parameter is outside its allowed range. It carries the data, so that a caller formats its own
/// message from them and never parses what(): field() is the parameter's name in its struct ("dt" of Scene),
/// value() the value as the shortest text that reads back to it, allowed() the allowed range ("0 < dt <= 0.2"),
/// scope() what the field belongs to ("Scene"). what() reads "<scope>.<field> = <value> is invalid; allowed: <allowed>". A parameter error that is not one
/// field's range (records of different lengths, say) is built from its message alone; then field() is empty.
class InvalidParameter : public std::invalid_argument {
public:
    InvalidParameter(std::string field, std::string value, std::string allowed, const std::string& scope = "Scene")
        : std::invalid_argument(scope + "." + field + " = " + value + " is invalid; allowed: " + allowed),
          field_(std::move(field)), value_(std::move(value)), allowed_(std::move(allowed)), scope_(scope) {}
    InvalidParameter(std::string field, double value, std::string allowed, const std::string& scope = "Scene")
        : InvalidParameter(std::move(field), shortest(value), std::move(allowed), scope) {}
    /// A message without field data (field(), value(), allowed() and scope() are empty).
    explicit InvalidParameter(const std::string& message) : std::invalid_argument(message) {}

    [[nodiscard]] const std::string& field() const { return field_; }
    [[nodiscard]] const std::string& value() const { return value_; }
    [[nodiscard]] const std::string& allowed() const { return allowed_; }
    [[nodiscard]] const std::string& scope() const { return scope_; }

private:
    static std::string shortest(double v) {
        char buf[32];
        const auto res = std::to_chars(buf, buf + sizeof buf, v);
        return std::string(buf, res.ptr);
    }
    std::string field_, value_, allowed_, scope_;
};

/// The simulation blew up (NaN, or an overlap beyond Scene::max_overlap·d). The message names the step
/// and the likely cause (time step too large for k/m, pressure or velocity too high). A CLI maps it to exit 3.
class PhysicsFailure : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A checkpoint stream is refused: truncated, the wrong magic number, an unsupported version, or a count, index or
/// value that does not fit the rest (the message says which).
class CheckpointError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace gouge::dem
