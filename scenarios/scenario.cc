#include "naobox/scenarios/scenario.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "naobox/input/input_file.h"
#include "naobox/input/utf8.h"
#include "naobox/render/camera.h"
#include "naobox/robots/poses.h"
#include "naobox/robots/robot_model.h"
#include "naobox/scenarios/names.h"
#include "naobox/scenarios/output_folder.h"

namespace naobox::scenarios {
namespace {

// The bundled scenarios are under 2 KB and a thousand actions take about
// 50 KB: a larger file is not a scenario someone wrote.
constexpr std::uintmax_t kMaxScenarioBytes = 1 << 20;
// The name is a folder name (at most 255 bytes on Linux file systems), and
// it is printed in every message and report.
constexpr std::size_t kMaxNameLength = 100;

// True for names made of letters, digits, '_', '-' and '.', starting with a
// letter or digit: safe as a folder name.
bool IsFolderSafeName(std::string_view name) {
  auto alnum = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
  };
  if (name.empty() || !alnum(name.front())) return false;
  return std::all_of(name.begin(), name.end(),
                     [&](char c) { return alnum(c) || c == '_' || c == '-' || c == '.'; });
}

// Levenshtein distance, for "did you mean" suggestions.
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

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

// " (did you mean 'x'?)" when a name is close to one of `allowed`.
std::string Suggestion(std::string_view got, const std::vector<std::string>& allowed) {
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

// Reads YAML nodes into typed fields, with every error located and named.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  // `line` and `column` 0-based as in YAML::Mark; line -1 when unknown.
  [[noreturn]] void FailAt(int line, int column, const std::string& field,
                           const std::string& what) const {
    std::ostringstream os;
    os << file_;
    if (line >= 0) os << ':' << line + 1 << ':' << column + 1;
    os << ": error: " << (field.empty() ? "" : field + ": ") << what;
    // One line whatever the file holds: control bytes (yaml-cpp quotes them) are escaped.
    throw ScenarioError(input::Printable(os.str(), std::string::npos));
  }
  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& field,
                         const std::string& what) const {
    FailAt(mark.line, mark.column, field, what);
  }
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& field, const std::string& what) const {
    Fail(node.Mark(), field, what);
  }

  // A mapping whose keys are all in `allowed` (each at most once).
  void RequireMap(const YAML::Node& node, const std::string& field,
                  const std::vector<std::string>& allowed) const {
    if (!node.IsMap()) Fail(node, field, "expected a mapping with keys " + Join(allowed));
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar()) Fail(it->first, field, "keys must be plain names");
      const std::string key = input::Printable(it->first.Scalar());
      const std::string path = field.empty() ? key : field + "." + key;
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        Fail(it->first, path,
             "unknown key" + Suggestion(key, allowed) + " (expected one of " + Join(allowed) + ")");
      }
      if (!seen.insert(key).second) Fail(it->first, path, "given twice");
    }
  }

  static std::string Path(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }

  double Number(const YAML::Node& node, const std::string& field, double lo, double hi,
                const char* unit, bool lo_open = false) const {
    if (!node.IsScalar()) Fail(node, field, "expected a number");
    double v = 0.0;
    try {
      v = node.as<double>();
    } catch (const YAML::Exception&) {
      Fail(node, field, "expected a number, got '" + input::Printable(node.Scalar()) + "'");
    }
    if (!std::isfinite(v))
      Fail(node, field, "must be a finite number, got '" + input::Printable(node.Scalar()) + "'");
    if ((lo_open ? v <= lo : v < lo) || v > hi) {
      std::ostringstream os;
      os << "must be in " << (lo_open ? "(" : "[") << lo << ", " << hi << "] " << unit << ", got "
         << node.Scalar();
      Fail(node, field, os.str());
    }
    return v;
  }

  long long Integer(const YAML::Node& node, const std::string& field, long long lo, long long hi) const {
    if (!node.IsScalar()) Fail(node, field, "expected an integer");
    long long v = 0;
    try {
      v = node.as<long long>();
    } catch (const YAML::Exception&) {
      Fail(node, field, "expected an integer, got '" + input::Printable(node.Scalar()) + "'");
    }
    if (v < lo || v > hi) {
      Fail(node, field, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                            node.Scalar());
    }
    return v;
  }

  bool Bool(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) Fail(node, field, "expected true or false");
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      Fail(node, field, "expected true or false, got '" + input::Printable(node.Scalar()) + "'");
    }
  }

  // Valid UTF-8 (escapes such as "\ud800" can make invalid text): strings
  // end up in report.json, which must be valid UTF-8.
  std::string String(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) Fail(node, field, "expected a string");
    if (const auto bad = input::FindInvalidUtf8(node.Scalar())) {
      Fail(node, field, input::InvalidUtf8Reason(node.Scalar(), *bad));
    }
    return node.Scalar();
  }

  // One of `allowed`.
  std::string Choice(const YAML::Node& node, const std::string& field, const char* what,
                     const std::vector<std::string>& allowed) const {
    const std::string v = String(node, field);
    if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      Fail(node, field,
           "unknown " + std::string(what) + " '" + input::Printable(v) + "'" +
               Suggestion(v, allowed) + " (expected one of " + Join(allowed) + ")");
    }
    return v;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

SourceLocation LocationOf(const YAML::Node& node) {
  return {node.Mark().line + 1, node.Mark().column + 1};
}

std::filesystem::path ResolveUrdf(const Reader& reader, const YAML::Node& node,
                                  const std::string& field, const std::string& written,
                                  const std::filesystem::path& scenario_file) {
  const std::filesystem::path p(written);
  std::vector<std::filesystem::path> candidates;
  if (p.is_absolute()) {
    candidates.push_back(p);
  } else {
    candidates.push_back(scenario_file.parent_path() / p);
    candidates.push_back(ProjectDir() / p);
  }
  std::error_code ec;
  // The first that exists, file or not: the loader says what is wrong with a folder or a device.
  for (const auto& c : candidates) {
    if (std::filesystem::exists(c, ec)) return std::filesystem::absolute(c).lexically_normal();
  }
  std::string tried;
  for (const auto& c : candidates) tried += (tried.empty() ? "" : ", ") + c.lexically_normal().string();
  reader.Fail(node, field, "URDF file '" + written + "' not found (looked in " + tried + ")");
}

// Joint names of a model, for messages and checks.
std::vector<std::string> DofNames(const robots::RobotModel& model) {
  std::vector<std::string> names;
  for (int d = 0; d < model.num_dofs(); ++d) names.push_back(model.dof_name(d));
  return names;
}

void ReadJointsDeg(const Reader& r, const YAML::Node& node, const std::string& field,
                   const robots::RobotModel& model, std::map<std::string, double>* out) {
  if (!node.IsMap()) r.Fail(node, field, "expected a mapping of joint name to angle in degrees");
  const std::vector<std::string> names = DofNames(model);
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string joint = it->first.Scalar();
    const std::string path = field + "." + input::Printable(joint);
    const int dof = model.FindDof(joint);
    if (dof < 0) {
      r.Fail(it->first, path,
             "unknown joint '" + input::Printable(joint) + "'" + Suggestion(joint, names) +
                 " (joints of " + model.name() + ": " + Join(names) + ")");
    }
    if (out->count(joint)) r.Fail(it->first, path, "given twice");
    const robots::Joint& j = model.dof_joint(dof);
    if (j.mimic_dof >= 0) {
      r.Fail(it->first, path, "follows " + model.dof_name(j.mimic_dof) +
                                  " (one motor drives both): set " + model.dof_name(j.mimic_dof) + " instead");
    }
    const double deg = 180.0 / std::numbers::pi;
    (*out)[joint] = r.Number(it->second, path, j.lower_rad * deg, j.upper_rad * deg, "deg");
  }
}

}  // namespace

Scenario LoadScenario(const std::filesystem::path& file) {
  std::string text;
  try {
    text = input::ReadInputFile(file, kMaxScenarioBytes, "scenario file");
  } catch (const input::InputFileError& e) {
    throw ScenarioError(e.what());
  }
  return ParseScenario(text, file);
}

Scenario ParseScenario(const std::string& yaml, const std::filesystem::path& file) {
  const Reader r(file.string());
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    r.Fail(e.mark, "", "YAML syntax: " + e.msg);
  }
  if (!root.IsMap()) {
    // An empty document has no position of its own (-1): point at its start.
    r.FailAt(std::max(root.Mark().line, 0), std::max(root.Mark().column, 0), "",
             "a scenario is a mapping (name: ..., duration_s: ..., ...)");
  }
  r.RequireMap(root, "", {"name", "description", "duration_s", "seed", "physics", "servo", "robots",
                          "actions", "output"});

  Scenario s;
  s.file = file;
  if (!root["name"]) r.Fail(root, "name", "required (it names the output folder)");
  s.name = r.String(root["name"], "name");
  if (s.name.size() > kMaxNameLength) {
    r.Fail(root["name"], "name",
           "is " + std::to_string(s.name.size()) + " characters long, more than " +
               std::to_string(kMaxNameLength) + " (it names a folder)");
  }
  if (!IsFolderSafeName(s.name)) {
    r.Fail(root["name"], "name",
           "'" + input::Printable(s.name) +
               "' must be letters, digits, '_', '-' or '.' (it names a folder)");
  }
  if (root["description"]) s.description = r.String(root["description"], "description");
  if (root["duration_s"]) s.duration_s = r.Number(root["duration_s"], "duration_s", 0.0, 600.0, "s", true);
  if (root["seed"]) s.seed = r.Integer(root["seed"], "seed", 0, 4294967295LL);

  if (const YAML::Node n = root["physics"]) {
    r.RequireMap(n, "physics", {"step_s", "solver_iterations", "impact_solver_iterations", "gravity_m_s2",
                                "friction", "restitution", "contact_stiffness_n_m", "contact_damping_n_s_m",
                                "max_link_speed_m_s", "max_joint_speed_rad_s"});
    arena::PhysicsDef& p = s.physics;
    if (n["step_s"]) p.step_s = r.Number(n["step_s"], "physics.step_s", 1e-4, 0.01, "s");
    if (n["solver_iterations"]) p.solver_iterations = static_cast<int>(r.Integer(n["solver_iterations"], "physics.solver_iterations", 1, 200));
    if (n["impact_solver_iterations"]) p.impact_solver_iterations = static_cast<int>(r.Integer(n["impact_solver_iterations"], "physics.impact_solver_iterations", 1, 500));
    if (n["contact_stiffness_n_m"]) p.contact_stiffness_n_m = r.Number(n["contact_stiffness_n_m"], "physics.contact_stiffness_n_m", 1e3, 1e9, "N/m");
    if (n["contact_damping_n_s_m"]) p.contact_damping_n_s_m = r.Number(n["contact_damping_n_s_m"], "physics.contact_damping_n_s_m", 1e2, 1e8, "N s/m");
    if (n["gravity_m_s2"]) p.gravity_m_s2 = r.Number(n["gravity_m_s2"], "physics.gravity_m_s2", 0.0, 30.0, "m/s^2");
    if (n["friction"]) p.friction = r.Number(n["friction"], "physics.friction", 0.0, 5.0, "");
    if (n["restitution"]) p.restitution = r.Number(n["restitution"], "physics.restitution", 0.0, 1.0, "");
    if (n["max_link_speed_m_s"]) p.max_link_speed_m_s = r.Number(n["max_link_speed_m_s"], "physics.max_link_speed_m_s", 0.0, 1000.0, "m/s", true);
    if (n["max_joint_speed_rad_s"]) p.max_joint_speed_rad_s = r.Number(n["max_joint_speed_rad_s"], "physics.max_joint_speed_rad_s", 0.0, 1000.0, "rad/s", true);
  }
  if (const YAML::Node n = root["servo"]) {
    r.RequireMap(n, "servo", {"tick_s", "max_step_deg", "use_urdf_velocity_limits",
                              "tracking_time_constant_s", "effort_scale"});
    arena::ServoDef& v = s.servo;
    if (n["tick_s"]) v.tick_s = r.Number(n["tick_s"], "servo.tick_s", 0.001, 0.1, "s");
    if (n["max_step_deg"]) v.max_step_deg = r.Number(n["max_step_deg"], "servo.max_step_deg", 0.0, 90.0, "deg", true);
    if (n["use_urdf_velocity_limits"]) v.use_urdf_velocity_limits = r.Bool(n["use_urdf_velocity_limits"], "servo.use_urdf_velocity_limits");
    if (n["tracking_time_constant_s"]) v.tracking_time_constant_s = r.Number(n["tracking_time_constant_s"], "servo.tracking_time_constant_s", 0.001, 1.0, "s");
    if (n["effort_scale"]) v.effort_scale = r.Number(n["effort_scale"], "servo.effort_scale", 0.0, 10.0, "");
  }
  {
    // Checked once both are known: either may be the one the file sets.
    const double ratio = s.servo.tick_s / s.physics.step_s;
    if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1) {
      const bool has_tick = root["servo"] && root["servo"]["tick_s"];
      const bool has_step = root["physics"] && root["physics"]["step_s"];
      const std::string why = "the servo tick (" + std::to_string(s.servo.tick_s) +
                              " s) must be a whole number of physics steps (" +
                              std::to_string(s.physics.step_s) + " s)";
      if (has_tick || !has_step) {
        r.Fail(has_tick ? root["servo"]["tick_s"] : root, "servo.tick_s", why);
      }
      r.Fail(root["physics"]["step_s"], "physics.step_s", why);
    }
  }
  if (std::llround(s.duration_s / s.physics.step_s) < 1) {
    r.Fail(root["duration_s"] ? root["duration_s"] : root, "duration_s",
           "is shorter than one physics step (" + std::to_string(s.physics.step_s) +
               " s): the run would simulate nothing");
  }

  // Robots: models are loaded here so that joint names can be checked.
  std::vector<robots::RobotModel> models;
  for (int i = 0; i < 2; ++i) {
    s.robots[i].urdf_field = "robots/nao/nao.urdf";
    s.robots[i].urdf = ProjectDir() / s.robots[i].urdf_field;
  }
  YAML::Node robot_nodes[2];
  if (const YAML::Node n = root["robots"]) {
    r.RequireMap(n, "robots", {"distance_m", "red", "blue"});
    if (n["distance_m"]) s.distance_m = r.Number(n["distance_m"], "robots.distance_m", 0.26, 5.0, "m");
    for (int i = 0; i < 2; ++i) {
      const std::string field = std::string("robots.") + kRobotNames[i];
      const YAML::Node rn = n[kRobotNames[i]];
      if (!rn) continue;
      robot_nodes[i] = rn;
      r.RequireMap(rn, field, {"urdf", "pose", "joints_deg"});
      RobotSpec& spec = s.robots[i];
      spec.location = LocationOf(rn);
      if (rn["urdf"]) {
        spec.urdf_field = r.String(rn["urdf"], field + ".urdf");
        spec.urdf = ResolveUrdf(r, rn["urdf"], field + ".urdf", spec.urdf_field, file);
      }
      if (rn["pose"]) spec.pose = r.Choice(rn["pose"], field + ".pose", "pose", robots::PoseNames());
    }
  }
  for (int i = 0; i < 2; ++i) {
    // A broken model is reported at both places: the scenario's field, then the URDF's own.
    try {
      models.push_back(robots::RobotModel::LoadFile(s.robots[i].urdf));
    } catch (const robots::ModelError& e) {
      const std::string field = std::string("robots.") + kRobotNames[i] + ".urdf";
      const YAML::Node& rn = robot_nodes[i];
      const YAML::Node where = rn && rn["urdf"] ? rn["urdf"] : (rn ? rn : root);
      // "robot.urdf:3:5: error: why" reads "robot.urdf:3:5: why" after the scenario's own "error:".
      constexpr std::string_view kErrorTag = ": error: ";
      std::string urdf_message = e.what();
      if (const size_t at = urdf_message.find(kErrorTag); at != std::string::npos) {
        urdf_message.replace(at, kErrorTag.size(), ": ");
      }
      r.Fail(where, field, "the model cannot be used: " + urdf_message);
    }
    if (robot_nodes[i] && robot_nodes[i]["joints_deg"]) {
      ReadJointsDeg(r, robot_nodes[i]["joints_deg"], std::string("robots.") + kRobotNames[i] + ".joints_deg",
                    models.back(), &s.robots[i].joints_deg);
    }
  }

  if (const YAML::Node n = root["actions"]) {
    if (!n.IsSequence()) r.Fail(n, "actions", "expected a list of actions (- at_s: ..., robot: ..., pose: ...)");
    if (n.size() > kMaxActions) {
      r.Fail(n, "actions",
             std::to_string(n.size()) + " actions, more than the limit of " +
                 std::to_string(kMaxActions));
    }
    double previous_at = 0.0;
    // The physics step of each robot's latest action: one action per robot per step.
    long long last_step[2] = {-1, -1};
    int last_index[2] = {-1, -1};
    for (size_t i = 0; i < n.size(); ++i) {
      const YAML::Node an = n[i];
      const std::string field = "actions[" + std::to_string(i) + "]";
      r.RequireMap(an, field, {"at_s", "robot", "pose", "joints_deg", "punch", "step_strike", "kick"});
      Action a;
      a.index = static_cast<int>(i);
      a.location = LocationOf(an);
      if (!an["at_s"]) r.Fail(an, field + ".at_s", "required: when the action starts, in s");
      a.at_s = r.Number(an["at_s"], field + ".at_s", 0.0, s.duration_s, "s");
      if (a.at_s >= s.duration_s) {
        r.Fail(an["at_s"], field + ".at_s", "at " + an["at_s"].Scalar() + " s is past the end (duration_s = " +
                                                std::to_string(s.duration_s) + ")");
      }
      if (a.at_s < previous_at) {
        r.Fail(an["at_s"], field + ".at_s", "actions must be in time order (" + an["at_s"].Scalar() +
                                                " s comes after " + std::to_string(previous_at) + " s)");
      }
      previous_at = a.at_s;
      if (!an["robot"]) r.Fail(an, field + ".robot", "required: red or blue");
      a.robot = r.Choice(an["robot"], field + ".robot", "robot", {"red", "blue"}) == "red" ? 0 : 1;
      const long long step = std::llround(a.at_s / s.physics.step_s);
      if (step == last_step[a.robot]) {
        r.Fail(an["at_s"], field + ".at_s",
               std::string(kRobotNames[a.robot]) + " already has an action at this time (actions[" +
                   std::to_string(last_index[a.robot]) +
                   "]); one action per robot at a time (combine them, or start this one later)");
      }
      last_step[a.robot] = step;
      last_index[a.robot] = a.index;
      const robots::RobotModel& model = models[static_cast<size_t>(a.robot)];

      int kinds = 0;
      for (const char* k : {"pose", "punch", "step_strike", "kick"}) kinds += an[k] ? 1 : 0;
      if (an["joints_deg"] && !an["pose"] && kinds == 0) kinds = 1;
      if (kinds != 1) {
        r.Fail(an, field, "needs exactly one of pose (or joints_deg), punch, step_strike, kick");
      }
      if (an["joints_deg"] && (an["punch"] || an["step_strike"] || an["kick"])) {
        r.Fail(an["joints_deg"], field + ".joints_deg", "goes with a pose action only");
      }
      if (an["pose"] || an["joints_deg"]) {
        a.kind = Action::Kind::kPose;
        if (an["pose"]) a.pose.pose = r.Choice(an["pose"], field + ".pose", "pose", robots::PoseNames());
        if (an["joints_deg"]) ReadJointsDeg(r, an["joints_deg"], field + ".joints_deg", model, &a.pose.joints_deg);
      } else if (const YAML::Node p = an["punch"]) {
        a.kind = Action::Kind::kPunch;
        const std::string pf = field + ".punch";
        r.RequireMap(p, pf, {"limb", "target", "planner", "timing", "retract"});
        if (p["limb"]) a.punch.limb = r.Choice(p["limb"], pf + ".limb", "limb", PunchLimbNames());
        if (p["target"]) a.punch.target = r.Choice(p["target"], pf + ".target", "target", TargetNames());
        if (p["planner"]) a.punch.planner = r.Choice(p["planner"], pf + ".planner", "planner", PlannerNames());
        if (p["timing"]) a.punch.timing = r.Choice(p["timing"], pf + ".timing", "timing", TimingNames());
        if (p["retract"]) a.punch.retract = r.Bool(p["retract"], pf + ".retract");
      } else if (const YAML::Node ss_node = an["step_strike"]) {
        a.kind = Action::Kind::kStepStrike;
        const std::string pf = field + ".step_strike";
        r.RequireMap(ss_node, pf, {"limb", "target", "step_m", "lead", "planner", "timing", "retract"});
        StepStrikeAction& ss = a.step_strike;
        if (ss_node["limb"]) ss.limb = r.Choice(ss_node["limb"], pf + ".limb", "limb", PunchLimbNames());
        if (ss_node["target"]) ss.target = r.Choice(ss_node["target"], pf + ".target", "target", TargetNames());
        if (ss_node["step_m"]) ss.step_m = r.Number(ss_node["step_m"], pf + ".step_m", 0.0, 0.1, "m");
        if (ss_node["lead"]) ss.lead = r.Choice(ss_node["lead"], pf + ".lead", "lead", {"same", "opposite"});
        if (ss_node["planner"]) ss.planner = r.Choice(ss_node["planner"], pf + ".planner", "planner", PlannerNames());
        if (ss_node["timing"]) ss.timing = r.Choice(ss_node["timing"], pf + ".timing", "timing", TimingNames());
        if (ss_node["retract"]) ss.retract = r.Bool(ss_node["retract"], pf + ".retract");
      } else if (const YAML::Node kick_node = an["kick"]) {
        a.kind = Action::Kind::kKick;
        const std::string pf = field + ".kick";
        r.RequireMap(kick_node, pf, {"limb", "target", "timing", "retract"});
        if (kick_node["limb"]) a.kick.limb = r.Choice(kick_node["limb"], pf + ".limb", "limb", KickLimbNames());
        if (kick_node["target"]) a.kick.target = r.Choice(kick_node["target"], pf + ".target", "target", TargetNames());
        if (kick_node["timing"]) a.kick.timing = r.Choice(kick_node["timing"], pf + ".timing", "timing", TimingNames());
        if (kick_node["retract"]) a.kick.retract = r.Bool(kick_node["retract"], pf + ".retract");
      }
      s.actions.push_back(a);
    }
  }

  if (const YAML::Node n = root["output"]) {
    r.RequireMap(n, "output", {"frames", "fps", "width", "height", "camera", "timeseries"});
    OutputSpec& o = s.output;
    if (n["frames"]) o.frames = r.Bool(n["frames"], "output.frames");
    if (n["fps"]) o.fps = static_cast<int>(r.Integer(n["fps"], "output.fps", 1, 240));
    if (n["width"]) o.width = static_cast<int>(r.Integer(n["width"], "output.width", 16, 4096));
    if (n["height"]) o.height = static_cast<int>(r.Integer(n["height"], "output.height", 16, 4096));
    if (n["camera"]) o.camera = r.Choice(n["camera"], "output.camera", "camera", CameraNames());
    if (const YAML::Node t = n["timeseries"]) {
      // true (the summary), false, or full.
      const std::string v = t.IsScalar() ? t.Scalar() : "";
      if (v == "full") {
        o.timeseries = o.timeseries_full = true;
      } else if (v == "summary" || v == "true") {
        o.timeseries = true;
      } else if (v == "false") {
        o.timeseries = false;
      } else {
        r.Fail(t, "output.timeseries", "expected true, false, summary or full, got '" + v + "'");
      }
    }
  }
  if (const std::string why = CheckOutputSize(s, s.output); !why.empty()) {
    r.Fail(root["output"] ? root["output"] : root, "output", why);
  }
  return s;
}

}  // namespace naobox::scenarios
