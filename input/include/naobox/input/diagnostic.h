// The one error type for bad input: where it is (file, line, column), which
// field, and why. Every module's input error is one (robots::ModelError,
// arena::ArenaError, scenarios::ScenarioError): an error the libraries raise
// without knowing the file (a start too close, a tick that is not a whole
// number of steps) names its field, and the scenario reader locates it at
// the YAML line that set that field.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace naobox::input {

struct Location {
  std::string file;  // empty: not located
  int line = 0;      // 1-based; 0: the whole file
  int column = 0;
};

class InputError : public std::runtime_error {
 public:
  // Not yet located: `fields` names the definition fields that cause it,
  // the first the one to blame when the input sets several ("physics.step_s").
  InputError(std::vector<std::string> fields, std::string reason);
  InputError(std::string field, std::string reason);
  InputError(Location where, std::string field, std::string reason);

  // what(): "<file>:<line>:<column>: error: <field>: <reason>", on one line,
  // the parts that are unknown left out.
  const Location& location() const { return location_; }
  bool located() const { return !location_.file.empty(); }
  const std::string& field() const;  // "" when none
  const std::vector<std::string>& fields() const { return fields_; }
  const std::string& reason() const { return reason_; }

  // The same error, blamed on `field` (one of fields()) at `where`.
  InputError At(Location where, const std::string& field) const;

 private:
  static std::string Format(const Location& where, const std::string& field, const std::string& reason);
  Location location_;
  std::vector<std::string> fields_;
  std::string reason_;
};

// A number a definition field must hold, stated once beside the field.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
  bool lo_open = false;  // (lo, hi] instead of [lo, hi]
  const char* unit = "";
};
// " (did you mean 'x'?)" when `got` is close to one of `allowed` (a
// prefix of it, or a few edits away), else "".
std::string DidYouMean(std::string_view got, const std::vector<std::string>& allowed);
// "a, b, c".
std::string JoinNames(const std::vector<std::string>& names);

// A number for a message: shortest form, no trailing zeros ("0.2", "1e-05").
std::string FormatNumber(double value);

// Why `value` is not in `range` ("must be in [0.0001, 0.01] s, got 0.5"), or "".
std::string OutOfRange(double value, const Range& range);

}  // namespace naobox::input
