#include "naobox/input/diagnostic.h"

#include <cmath>
#include <sstream>

#include "naobox/input/utf8.h"

namespace naobox::input {

InputError::InputError(std::vector<std::string> fields, std::string reason)
    : std::runtime_error(Format({}, fields.empty() ? "" : fields.front(), reason)),
      fields_(std::move(fields)),
      reason_(std::move(reason)) {}

InputError::InputError(std::string field, std::string reason)
    : InputError(std::vector<std::string>{std::move(field)}, std::move(reason)) {}

InputError::InputError(Location where, std::string field, std::string reason)
    : std::runtime_error(Format(where, field, reason)),
      location_(std::move(where)),
      fields_{std::move(field)},
      reason_(std::move(reason)) {}

const std::string& InputError::field() const {
  static const std::string kNone;
  return fields_.empty() ? kNone : fields_.front();
}

InputError InputError::At(Location where, const std::string& field) const {
  return InputError(std::move(where), field, reason_);
}

std::string InputError::Format(const Location& where, const std::string& field, const std::string& reason) {
  std::ostringstream os;
  if (!where.file.empty()) {
    os << where.file;
    if (where.line > 0) os << ':' << where.line << ':' << where.column;
    os << ": ";
  }
  os << "error: ";
  if (!field.empty()) os << field << ": ";
  os << reason;
  // One line whatever the input holds: control bytes are escaped.
  return Printable(os.str(), std::string::npos);
}

std::string OutOfRange(double value, const Range& range) {
  const bool low = range.lo_open ? !(value > range.lo) : !(value >= range.lo);
  if (std::isfinite(value) && !low && value <= range.hi) return "";
  std::ostringstream os;
  if (!std::isfinite(value)) {
    os << "must be a finite number, got " << value;
    return os.str();
  }
  os << "must be in " << (range.lo_open ? "(" : "[") << range.lo << ", " << range.hi << "]";
  if (*range.unit) os << ' ' << range.unit;
  os << ", got " << value;
  return os.str();
}

}  // namespace naobox::input
