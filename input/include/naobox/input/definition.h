// A definition struct's fields as data: each one's name (as the scenario
// format spells it), where it lives in the struct and the range it must be
// in, stated once beside the struct. The scenario reader fills a struct by
// this table; the library checks it by the same table.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "naobox/input/diagnostic.h"

namespace naobox::input {

template <class Def>
struct Field {
  const char* name;
  std::variant<double Def::*, int Def::*, bool Def::*> member;
  Range range;  // numbers only
};

// The first field of `def` out of its range, named "<prefix>.<name>".
template <class Def>
std::optional<InputError> CheckFields(const Def& def, const std::vector<Field<Def>>& fields,
                                      const std::string& prefix) {
  for (const Field<Def>& f : fields) {
    double value = 0.0;
    if (const auto* d = std::get_if<double Def::*>(&f.member)) {
      value = def.*(*d);
    } else if (const auto* i = std::get_if<int Def::*>(&f.member)) {
      value = def.*(*i);
    } else {
      continue;  // a bool has no range
    }
    if (std::string why = OutOfRange(value, f.range); !why.empty()) {
      return InputError(prefix.empty() ? f.name : prefix + "." + f.name, std::move(why));
    }
  }
  return std::nullopt;
}

template <class Def>
std::vector<std::string> FieldNames(const std::vector<Field<Def>>& fields) {
  std::vector<std::string> names;
  for (const Field<Def>& f : fields) names.emplace_back(f.name);
  return names;
}

}  // namespace naobox::input
