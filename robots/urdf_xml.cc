#include "urdf_xml.h"

#include <expat.h>

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <sstream>
#include <vector>

#include "naobox/input/utf8.h"
#include "naobox/robots/robot_model.h"

namespace naobox::robots {
namespace {

// URDF elements nest five deep (robot, link, visual, geometry, box); extension
// tags add a few. 64 leaves room for those and keeps TinyXML, which recurses
// once per level, far from the end of the stack.
constexpr int kMaxXmlDepth = 64;

// The numeric attributes urdfdom reads, with how many numbers each holds.
// They are checked here because urdfdom's own messages have no position.
struct NumericAttribute {
  std::string_view element, attribute;
  int count;
};
constexpr NumericAttribute kNumericAttributes[] = {
    {"origin", "xyz", 3},        {"origin", "rpy", 3},      {"axis", "xyz", 3},
    {"mass", "value", 1},        {"inertia", "ixx", 1},     {"inertia", "ixy", 1},
    {"inertia", "ixz", 1},       {"inertia", "iyy", 1},     {"inertia", "iyz", 1},
    {"inertia", "izz", 1},       {"limit", "lower", 1},     {"limit", "upper", 1},
    {"limit", "effort", 1},      {"limit", "velocity", 1},  {"box", "size", 3},
    {"sphere", "radius", 1},     {"cylinder", "radius", 1}, {"cylinder", "length", 1},
    {"mimic", "multiplier", 1},  {"mimic", "offset", 1},    {"dynamics", "damping", 1},
    {"dynamics", "friction", 1}, {"color", "rgba", 4},
};

// "" when `value` is `count` finite numbers separated by spaces, else why not.
std::string CheckNumbers(std::string_view value, int count) {
  int found = 0;
  size_t i = 0;
  while (true) {
    while (i < value.size() &&
           (value[i] == ' ' || value[i] == '\t' || value[i] == '\n' || value[i] == '\r'))
      ++i;
    if (i == value.size()) break;
    size_t end = i;
    while (end < value.size() && value[end] != ' ' && value[end] != '\t' && value[end] != '\n' &&
           value[end] != '\r')
      ++end;
    std::string_view token = value.substr(i, end - i);
    if (token.size() > 1 && token[0] == '+')
      token.remove_prefix(1);  // strtod takes it; from_chars does not
    double number = 0.0;
    const auto [stop, error] = std::from_chars(token.data(), token.data() + token.size(), number);
    const std::string shown(value.substr(i, std::min<size_t>(end - i, 40)));
    if (error == std::errc::result_out_of_range) return "'" + shown + "' is out of range";
    if (error != std::errc() || stop != token.data() + token.size())
      return "'" + shown + "' is not a number";
    if (!std::isfinite(number)) return "'" + shown + "' is not a finite number";
    ++found;
    i = end;
  }
  if (found != count) {
    return "expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", got " +
           std::to_string(found);
  }
  return "";
}

struct ScanState {
  XML_Parser parser = nullptr;
  UrdfXmlIndex index;
  int depth = 0;
  std::string owner;  // "link 'neck'", "joint 'HeadYaw'": the <robot> child being read
  bool saw_root = false;
  std::string refusal;  // set when a handler stopped the parser
  XmlPosition refusal_at;
};

XmlPosition Here(XML_Parser parser) {
  return {static_cast<int>(XML_GetCurrentLineNumber(parser)),
          static_cast<int>(XML_GetCurrentColumnNumber(parser)) + 1};
}

void Refuse(ScanState* state, const std::string& reason) {
  if (!state->refusal.empty()) return;
  state->refusal = reason;
  state->refusal_at = Here(state->parser);
  XML_StopParser(state->parser, XML_FALSE);
}

void OnStart(void* data, const XML_Char* name, const XML_Char** attributes) {
  auto* state = static_cast<ScanState*>(data);
  ++state->depth;
  if (state->depth > kMaxXmlDepth) {
    Refuse(state, "URDF: elements nest deeper than " + std::to_string(kMaxXmlDepth) + " levels");
    return;
  }
  const std::string_view element(name);
  if (state->depth == 1) {
    state->saw_root = true;
    if (element != "robot") {
      Refuse(state, "URDF: the top-level element is <" + std::string(element) + ">, not <robot>");
    }
    return;
  }
  if (state->depth == 2) {
    // append(): GCC 12 warns (-Wrestrict, a false positive) on "<" + std::string here.
    state->owner = std::string("<").append(element).append(">");
    for (const XML_Char** a = attributes; a[0] != nullptr; a += 2) {
      if (std::string_view(a[0]) == "name") state->owner = std::string(element) + " '" + a[1] + "'";
    }
  }
  for (const XML_Char** a = attributes; a[0] != nullptr; a += 2) {
    for (const NumericAttribute& numeric : kNumericAttributes) {
      if (numeric.element != element || numeric.attribute != a[0]) continue;
      if (const std::string why = CheckNumbers(a[1], numeric.count); !why.empty()) {
        Refuse(state, state->owner + ": <" + std::string(element) + "> " + a[0] + ": " + why);
        return;
      }
    }
  }
  if (state->depth != 2 || (element != "link" && element != "joint")) return;
  if (element == "link") ++state->index.link_elements;
  for (const XML_Char** a = attributes; a[0] != nullptr; a += 2) {
    if (std::string_view(a[0]) != "name") continue;
    auto& positions = element == "link" ? state->index.links : state->index.joints;
    positions.emplace(a[1], Here(state->parser));
  }
}

void OnEnd(void* data, const XML_Char*) { --static_cast<ScanState*>(data)->depth; }

// A DOCTYPE can declare entities (an "entity bomb" expands a few hundred
// bytes into gigabytes); URDF never uses one.
void OnDoctype(void* data, const XML_Char*, const XML_Char*, const XML_Char*, int) {
  Refuse(static_cast<ScanState*>(data), "URDF: a <!DOCTYPE> declaration (entities) is not allowed");
}

}  // namespace

void FailAt(const std::string& source, XmlPosition at, const std::string& reason) {
  throw ModelError(input::Location{source, std::max(at.line, 0), std::max(at.column, 0)}, "", reason);
}

UrdfXmlIndex CheckUrdfXml(std::string_view xml, const std::string& source) {
  if (const auto bad = input::FindInvalidUtf8(xml)) {
    const input::TextPosition p = input::PositionOf(xml, *bad);
    FailAt(source, {p.line, p.column}, "URDF text: " + input::InvalidUtf8Reason(xml, *bad));
  }
  if (xml.size() > static_cast<std::size_t>(INT_MAX)) FailAt(source, {}, "URDF text: too large");

  ScanState state;
  // The text was checked as UTF-8 above: read it as such whatever it declares.
  XML_Parser parser = XML_ParserCreate("UTF-8");
  if (parser == nullptr) FailAt(source, {}, "out of memory reading the XML");
  state.parser = parser;
  XML_SetUserData(parser, &state);
  XML_SetElementHandler(parser, OnStart, OnEnd);
  XML_SetStartDoctypeDeclHandler(parser, OnDoctype);
  const XML_Status status = XML_Parse(parser, xml.data(), static_cast<int>(xml.size()), XML_TRUE);
  const XmlPosition at = Here(parser);
  const std::string expat_error =
      status == XML_STATUS_OK ? "" : XML_ErrorString(XML_GetErrorCode(parser));
  XML_ParserFree(parser);

  if (!state.refusal.empty()) FailAt(source, state.refusal_at, state.refusal);
  if (status != XML_STATUS_OK) FailAt(source, at, "malformed XML: " + expat_error);
  if (!state.saw_root) FailAt(source, {}, "no <robot> element at the top level");
  return std::move(state.index);
}

}  // namespace naobox::robots
