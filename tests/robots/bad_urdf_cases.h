// Broken URDFs, each failing in one place: the robot model tests load them
// directly, the scenario tests through a scenario and through `naobox model`.
#pragma once

#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace naobox::robots::testing {

inline const std::string kNaoUrdf = std::string(NAOBOX_SOURCE_DIR) + "/robots/nao/nao.urdf";

inline std::string ReadNao() {
  std::ifstream in(kNaoUrdf);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The Nao URDF with the first occurrence of `from` (which must exist) replaced.
inline std::string NaoWith(const std::string& from, const std::string& to) {
  std::string xml = ReadNao();
  const size_t at = xml.find(from);
  if (at == std::string::npos) return "<robot name='missing replacement: " + from + "'/>";
  return xml.replace(at, from.size(), to);
}

struct BadUrdfCase {
  const char* label;
  std::string xml;
  bool located;        // the message gives line:column
  const char* reason;  // regex for what follows ": error: "
};

// gtest prints the parameter in test names and failures: show the label.
inline void PrintTo(const BadUrdfCase& c, std::ostream* os) { *os << c.label; }

// The Nao's HeadYaw joint limit, a convenient place to break a joint.
inline constexpr const char* kHeadYawLimit =
    R"(<limit lower="-2.0857" upper="2.0857" velocity="8.26797" effort="1.547"/>)";

inline std::vector<BadUrdfCase> BadUrdfCases() {
  const std::string deep = "<robot name='x'>" + std::string(5000, '\0') + "</robot>";
  std::string nested = "<robot name='x'><link name='a'>";
  for (int i = 0; i < 100; ++i) nested += "<n>";
  for (int i = 0; i < 100; ++i) nested += "</n>";
  nested += "</link></robot>";
  // 50 000 deep overflowed TinyXML's recursion (the issue's crash, exit 139).
  std::string very_deep = "<robot name='x'>";
  for (int i = 0; i < 50000; ++i) very_deep += "<a>";
  for (int i = 0; i < 50000; ++i) very_deep += "</a>";
  very_deep += "</robot>";
  std::string many_links = "<robot name='x'>";
  for (int i = 0; i < 501; ++i) many_links += "<link name='l" + std::to_string(i) + "'/>";
  many_links += "</robot>";
  return {
      {"broken XML", NaoWith("</robot>", "</robt>"), true, R"(malformed XML: mismatched tag)"},
      {"not a robot", "<?xml version=\"1.0\"?><model/>", true,
       R"(URDF: the top-level element is <model>, not <robot>)"},
      {"empty file", "", true, R"(malformed XML: no element found)"},
      {"text only", "just some words", true, R"(malformed XML: syntax error)"},
      {"NUL bytes", deep, true, R"(malformed XML: not well-formed)"},
      {"nested 100 deep", nested, true, R"(URDF: elements nest deeper than 64 levels)"},
      {"nested 50000 deep", very_deep, true, R"(URDF: elements nest deeper than 64 levels)"},
      {"entity bomb",
       "<?xml version=\"1.0\"?>\n<!DOCTYPE r [<!ENTITY a \"aaaaaaaaaa\"><!ENTITY b "
       "\"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\">]>\n<robot name=\"&b;\"/>\n",
       true, R"(URDF: a <!DOCTYPE> declaration \(entities\) is not allowed)"},
      {"external entity", "<!DOCTYPE r SYSTEM \"/etc/passwd\"><robot name='x'/>", true,
       R"(URDF: a <!DOCTYPE> declaration)"},
      {"invalid UTF-8 in a link name",
       NaoWith(R"(<link name="neck">)",
               "<link name=\"ne\xff"
               "ck\">"),
       true, R"(URDF text: not valid UTF-8 \(byte 0xff at offset \d+\))"},
      {"invalid UTF-8 in a joint name",
       NaoWith(R"(<joint name="HeadYaw" type="revolute">)",
               "<joint name=\"Head\xfe"
               "Yaw\" type=\"revolute\">"),
       true, R"(URDF text: not valid UTF-8 \(byte 0xfe at offset \d+\))"},
      {"overlong UTF-8", NaoWith(R"(<robot name="nao")", "<robot name=\"na\xc0\xafo\""), true,
       R"(URDF text: not valid UTF-8 \(byte 0xc0)"},
      {"surrogate character reference",
       NaoWith(R"(<robot name="nao")", "<robot name=\"&#xD800;\""), true,
       R"(malformed XML: reference to invalid character number)"},
      {"too many links", many_links, false,
       R"(the model has 501 links, more than the limit of 500)"},
      {"lower above upper",
       NaoWith(R"(lower="-2.0857" upper="2.0857")", R"(lower="2.5" upper="2.0857")"), true,
       R"(joint 'HeadYaw': limit lower .* must be less than upper)"},
      {"zero mass", NaoWith(R"(<mass value="0.07842"/>)", R"(<mass value="0"/>)"), true,
       R"(link 'neck': mass must be > 0)"},
      {"negative mass", NaoWith(R"(<mass value="0.07842"/>)", R"(<mass value="-1"/>)"), true,
       R"(link 'neck': mass must be > 0)"},
      {"malformed number", NaoWith(R"(<mass value="0.07842"/>)", R"(<mass value="abc"/>)"), true,
       R"(link 'neck': <mass> value: 'abc' is not a number)"},
      {"NaN mass", NaoWith(R"(<mass value="0.07842"/>)", R"(<mass value="nan"/>)"), true,
       R"(link 'neck': <mass> value: 'nan' is not a finite number)"},
      {"NaN in a joint origin",
       NaoWith(R"(<origin xyz="0 0 0.1265")", R"(<origin xyz="0 nan 0.1265")"), true,
       R"(joint 'HeadYaw': <origin> xyz: 'nan' is not a finite number)"},
      {"infinite rpy", NaoWith(R"(rpy="0 0 0")", R"(rpy="0 inf 0")"), true,
       R"(link 'torso': <origin> rpy: 'inf' is not a finite number)"},
      {"NaN in an inertia", NaoWith(R"(ixx="1.60324e-05")", R"(ixx="nan")"), true,
       R"(link 'neck': <inertia> ixx: 'nan' is not a finite number)"},
      {"number out of range", NaoWith(R"(ixx="1.60324e-05")", R"(ixx="1e999")"), true,
       R"(link 'neck': <inertia> ixx: '1e999' is out of range)"},
      {"origin with two numbers",
       NaoWith(R"(<origin xyz="0 0 0.1265")", R"(<origin xyz="0 0.1265")"), true,
       R"(joint 'HeadYaw': <origin> xyz: expected 3 numbers, got 2)"},
      {"huge axis", NaoWith(R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="1e308 1e308 1e308"/>)"), true,
       R"(joint 'HeadYaw': axis is not a finite direction)"},
      {"zero axis", NaoWith(R"(<axis xyz="0 0 1"/>)", R"(<axis xyz="0 0 0"/>)"), true,
       R"(joint 'HeadYaw': axis is zero)"},
      {"NaN velocity limit", NaoWith(R"(velocity="8.26797")", R"(velocity="nan")"), true,
       R"(joint 'HeadYaw': <limit> velocity: 'nan' is not a finite number)"},
      {"inertia not positive definite", NaoWith(R"(ixx="1.60324e-05")", R"(ixx="-1.60324e-05")"),
       true, R"(link 'neck': inertia is not positive definite)"},
      {"triangle inequality", NaoWith(R"(izz="5.53372e-06")", R"(izz="5.53372e-03")"), true,
       R"(link 'neck': inertia violates the triangle inequality)"},
      {"zero velocity limit", NaoWith(R"(velocity="8.26797")", R"(velocity="0")"), true,
       R"(joint 'HeadYaw': limit velocity must be > 0)"},
      {"zero effort limit", NaoWith(R"(effort="1.547")", R"(effort="0")"), true,
       R"(joint 'HeadYaw': limit effort must be > 0)"},
      {"revolute without limit", NaoWith(kHeadYawLimit, ""), true, R"(URDF rejected: .*HeadYaw)"},
      {"unsupported joint type",
       NaoWith(R"(<joint name="HeadYaw" type="revolute">)",
               R"(<joint name="HeadYaw" type="prismatic">)"),
       true, R"(joint 'HeadYaw': unsupported joint type)"},
      {"child link missing", NaoWith(R"(<child link="neck"/>)", R"(<child link="nekc"/>)"), true,
       R"(URDF rejected)"},
      {"two roots", NaoWith("</robot>", R"(<link name="stray"/></robot>)"), true,
       R"(URDF rejected)"},
      {"a link with two parents",
       NaoWith(
           "</robot>",
           R"(<joint name="Loop" type="fixed"><parent link="head"/><child link="neck"/></joint></robot>)"),
       true,
       R"(joint '(Loop|HeadYaw)': link 'neck' is already the child of joint '(HeadYaw|Loop)')"},
      {"mesh geometry", NaoWith(R"(<sphere radius="0.06"/>)", R"(<mesh filename="head.stl"/>)"),
       true, R"(link 'head': (visual|collision) geometry is not a primitive)"},
      {"mimic chain",
       NaoWith(kHeadYawLimit, std::string(kHeadYawLimit) + R"(<mimic joint="RHipYawPitch"/>)"),
       true, R"(joint 'HeadYaw': <mimic> of 'RHipYawPitch', which itself mimics another joint)"},
      {"mimic of an unknown joint",
       NaoWith(kHeadYawLimit, std::string(kHeadYawLimit) + R"(<mimic joint="Nope"/>)"), true,
       R"(joint 'HeadYaw': <mimic> names 'Nope', which is not another revolute joint)"},
      {"NaN mimic multiplier",
       NaoWith(kHeadYawLimit,
               std::string(kHeadYawLimit) + R"(<mimic joint="HeadPitch" multiplier="nan"/>)"),
       true, R"(joint 'HeadYaw': <mimic> multiplier: 'nan' is not a finite number)"},
      {"zero sphere radius", NaoWith(R"(<sphere radius="0.06"/>)", R"(<sphere radius="0"/>)"), true,
       R"(link 'head': .*sphere radius must be a positive number)"},
      {"negative box size", NaoWith(R"(<box size=")", R"(<box size="-)"), true,
       R"(link 'torso': visual box size x must be a positive number)"},
  };
}

}  // namespace naobox::robots::testing
