#include "naobox/input/diagnostic.h"

#include <algorithm>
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

namespace {

// Levenshtein distance.
size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string DidYouMean(std::string_view got, const std::vector<std::string>& allowed) {
  // A name the user started typing ("potential" for "potential_field").
  if (got.size() >= 3) {
    for (const auto& name : allowed) {
      if (name.size() > got.size() && name.compare(0, got.size(), got) == 0) {
        return " (did you mean '" + name + "'?)";
      }
    }
  }
  std::string best;
  size_t best_distance = std::max<size_t>(2, got.size() / 3) + 1;
  for (const auto& name : allowed) {
    const size_t d = EditDistance(got, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  return best.empty() ? "" : " (did you mean '" + best + "'?)";
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

std::string FormatNumber(double value) {
  std::ostringstream os;
  os.precision(6);
  os << value;
  return os.str();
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
