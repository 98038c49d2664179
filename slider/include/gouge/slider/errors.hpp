// SPDX-License-Identifier: MIT
// Typed errors of gouge::slider: a bad parameter (before solving) and a solver failure (during).
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace gouge::slider {

// A parameter outside its allowed range. what() reads "<field> = <value> is out of range: allowed <allowed>".
class InvalidParameter : public std::invalid_argument {
 public:
  InvalidParameter(std::string field, std::string value, std::string allowed)
      : std::invalid_argument(field + " = " + value + " is not allowed: allowed " + allowed), field_(std::move(field)),
        value_(std::move(value)), allowed_(std::move(allowed)) {}
  [[nodiscard]] const std::string& field() const { return field_; }
  [[nodiscard]] const std::string& value() const { return value_; }
  [[nodiscard]] const std::string& allowed() const { return allowed_; }

 private:
  std::string field_, value_, allowed_;
};

// The backend gave up: where (the time s = Omega t reached) and why (the backend's own message).
class SolverFailure : public std::runtime_error {
 public:
  SolverFailure(std::string method, double t_reached, std::string backend_message)
      : std::runtime_error(method + " failed at s = " + format_time(t_reached) + ": " + backend_message),
        method_(std::move(method)), t_reached_(t_reached), backend_message_(std::move(backend_message)) {}
  [[nodiscard]] const std::string& method() const { return method_; }
  [[nodiscard]] double t_reached() const { return t_reached_; }
  [[nodiscard]] const std::string& backend_message() const { return backend_message_; }

 private:
  static std::string format_time(double t) {
    std::ostringstream os;
    os.precision(10);
    os << t;
    return os.str();
  }
  std::string method_;
  double t_reached_;
  std::string backend_message_;
};

}  // namespace gouge::slider
