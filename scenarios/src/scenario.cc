#include "naobox/scenarios/scenario.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "naobox/input/definition.h"
#include "naobox/input/input_file.h"
#include "naobox/input/utf8.h"
#include "naobox/render/camera.h"
#include "naobox/render/renderer.h"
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

// Reads YAML nodes into typed fields, with every error located and named.
class Reader {
 public:
  // Records where each field it reads was set into `locations`.
  Reader(std::string file, std::map<std::string, input::Location>* locations)
      : file_(std::move(file)), locations_(locations) {}

  // `line` and `column` 0-based as in YAML::Mark; line -1 when unknown.
  [[noreturn]] void FailAt(int line, int column, const std::string& field,
                           const std::string& what) const {
    throw ScenarioError(At(line, column), field, what);
  }
  input::Location At(int line, int column) const {
    return line >= 0 ? input::Location{file_, line + 1, column + 1} : input::Location{file_, 0, 0};
  }
  // Where `node` was set: the option that put it into the document (its
  // marks are the option's text's, or none), else its line in the file.
  input::Location At(const YAML::Node& node) const {
    if (!overridden_.empty() && node.IsDefined()) {
      // The latest first: a later override replaces what an earlier one set.
      for (auto it = overridden_.rbegin(); it != overridden_.rend(); ++it) {
        if (it->first.is(node)) return input::Location{it->second, 0, 0};
      }
    }
    return At(node.Mark().line, node.Mark().column);
  }
  // `node` came from the command line's `option` (ScenarioOverride).
  void AddOverridden(const YAML::Node& node, const std::string& option) { overridden_.emplace_back(node, option); }
  void Record(const std::string& field, const YAML::Node& node) const { (*locations_)[field] = At(node); }
  [[noreturn]] void Fail(const YAML::Mark& mark, const std::string& field,
                         const std::string& what) const {
    FailAt(mark.line, mark.column, field, what);
  }
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& field, const std::string& what) const {
    throw ScenarioError(At(node), field, what);
  }

  // A mapping whose keys are all in `allowed` (each at most once).
  void RequireMap(const YAML::Node& node, const std::string& field,
                  const std::vector<std::string>& allowed) const {
    if (!node.IsMap()) Fail(node, field, "expected a mapping with keys " + input::JoinNames(allowed));
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar()) Fail(it->first, field, "keys must be plain names");
      const std::string key = input::Printable(it->first.Scalar());
      const std::string path = field.empty() ? key : field + "." + key;
      if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        Fail(it->first, path,
             "unknown key" + input::DidYouMean(key, allowed) + " (expected one of " + input::JoinNames(allowed) + ")");
      }
      if (!seen.insert(key).second) Fail(it->first, path, "given twice");
      Record(path, it->second);
    }
  }

  // The fields of a definition struct, each by its table entry: the type
  // here, the range where the library checks it (ArenaDef::Check).
  template <class Def>
  void Fields(const YAML::Node& node, const std::string& field, const std::vector<input::Field<Def>>& fields,
              Def* def) const {
    RequireMap(node, field, input::FieldNames(fields));
    for (const input::Field<Def>& f : fields) {
      const YAML::Node v = node[f.name];
      if (!v) continue;
      const std::string path = Path(field, f.name);
      if (const auto* d = std::get_if<double Def::*>(&f.member)) {
        def->*(*d) = Number(v, path, f.range);
      } else if (const auto* i = std::get_if<int Def::*>(&f.member)) {
        def->*(*i) = static_cast<int>(Integer(v, path, static_cast<long long>(f.range.lo),
                                              static_cast<long long>(f.range.hi)));
      } else {
        def->*std::get<bool Def::*>(f.member) = Bool(v, path);
      }
    }
  }
  double Number(const YAML::Node& node, const std::string& field, const input::Range& range) const {
    return Number(node, field, range.lo, range.hi, range.unit, range.lo_open);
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
               input::DidYouMean(v, allowed) + " (expected one of " + input::JoinNames(allowed) + ")");
    }
    return v;
  }

  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::map<std::string, input::Location>* locations_;
  std::vector<std::pair<YAML::Node, std::string>> overridden_;  // node, option
};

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

// A mapping of joint name to degrees: absolute angles (`base` null), or
// offsets added to the angles of `base` (joints_offset_deg), the sum in the
// joint's limits either way.
void ReadJointsDeg(const Reader& r, const YAML::Node& node, const std::string& field,
                   const robots::RobotModel& model, std::map<std::string, double>* out,
                   const Eigen::VectorXd* base = nullptr, const std::string& base_name = "") {
  if (!node.IsMap()) r.Fail(node, field, "expected a mapping of joint name to angle in degrees");
  const std::vector<std::string> names = DofNames(model);
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string joint = it->first.Scalar();
    const std::string path = field + "." + input::Printable(joint);
    const int dof = model.FindDof(joint);
    if (dof < 0) {
      r.Fail(it->first, path,
             "unknown joint '" + input::Printable(joint) + "'" + input::DidYouMean(joint, names) +
                 " (joints of " + model.name() + ": " + input::JoinNames(names) + ")");
    }
    if (out->count(joint)) r.Fail(it->first, path, "given twice");
    const robots::Joint& j = model.dof_joint(dof);
    if (j.mimic_dof >= 0) {
      r.Fail(it->first, path, "follows " + model.dof_name(j.mimic_dof) +
                                  " (one motor drives both): set " + model.dof_name(j.mimic_dof) + " instead");
    }
    const double deg = 180.0 / std::numbers::pi;
    if (base == nullptr) {
      (*out)[joint] = r.Number(it->second, path, j.lower_rad * deg, j.upper_rad * deg, "deg");
      continue;
    }
    const double offset = r.Number(it->second, path, -360.0, 360.0, "deg");
    const double from = (*base)[dof] * deg;
    if (from + offset < j.lower_rad * deg - 1e-9 || from + offset > j.upper_rad * deg + 1e-9) {
      r.Fail(it->second, path,
             base_name + "'s " + input::FormatNumber(from) + " deg + " + input::FormatNumber(offset) + " = " +
                 input::FormatNumber(from + offset) + " deg is outside the joint's limits [" +
                 input::FormatNumber(j.lower_rad * deg) + ", " + input::FormatNumber(j.upper_rad * deg) + "] deg");
    }
    (*out)[joint] = offset;
  }
}

// joints_offset_deg beside joints_deg: a joint in both is ambiguous.
void RefuseBoth(const Reader& r, const YAML::Node& offsets, const std::string& field,
                const std::map<std::string, double>& absolute) {
  if (!offsets.IsMap()) return;  // ReadJointsDeg says what it should be
  for (auto it = offsets.begin(); it != offsets.end(); ++it) {
    if (absolute.count(it->first.Scalar())) {
      r.Fail(it->first, field + "." + input::Printable(it->first.Scalar()),
             "is in joints_deg too: give a joint an angle or an offset, not both");
    }
  }
}

// The keys a punch and a step-and-strike share, into the planner's request.
void ReadPunchRequest(const Reader& r, const YAML::Node& node, const std::string& field,
                      planner::PunchRequest* request) {
  if (node["limb"]) robots::ParseLimbName(r.Choice(node["limb"], field + ".limb", "limb", PunchLimbNames()), &request->limb);
  if (node["target"]) planner::ParseTarget(r.Choice(node["target"], field + ".target", "target", TargetNames()), &request->target);
  if (node["planner"]) {
    planner::ParsePlanner(r.Choice(node["planner"], field + ".planner", "planner", PlannerNames()), &request->planner);
  }
  if (node["kind"]) {
    planner::ParsePunchKind(r.Choice(node["kind"], field + ".kind", "kind", planner::PunchKindNames()), &request->kind);
  }
  if (node["arc_angle_deg"]) {
    request->arc_angle_deg = r.Number(node["arc_angle_deg"], field + ".arc_angle_deg", 0.0, 90.0, "deg", true);
  }
  const bool arc = request->kind == planner::PunchKind::kHook || request->kind == planner::PunchKind::kUppercut;
  if (node["arc_angle_deg"] && !arc) {
    r.Fail(node["arc_angle_deg"], field + ".arc_angle_deg", "shapes a hook or an uppercut only (kind: hook, uppercut)");
  }
  if (arc && request->planner != planner::PathPlanner::kStraight) {
    r.Fail(node["planner"], field + ".planner",
           "must be straight (or left out) for kind " + std::string(planner::PunchKindName(request->kind)) +
               ": a hook or an uppercut is an arc of its own");
  }
  if (node["timing"]) planner::ParseTiming(r.Choice(node["timing"], field + ".timing", "timing", TimingNames()), &request->timing);
  if (node["adaptive_step_m"]) {
    request->adaptive_step_max_m = r.Number(node["adaptive_step_m"], field + ".adaptive_step_m", 0.0, 0.05, "m");
    if (arc || request->planner == planner::PathPlanner::kSwing || request->planner == planner::PathPlanner::kRrtConnect) {
      r.Fail(node["adaptive_step_m"], field + ".adaptive_step_m",
             "adapts the IK steps of the straight and potential-field paths only (not a hook, an uppercut, "
             "swing or rrt_connect)");
    }
  }
  if (node["timing"] && request->planner == planner::PathPlanner::kSwing) {
    r.Fail(node["timing"], field + ".timing",
           "is not used by planner swing, which moves every joint at its speed limit: leave timing out");
  }
  if (node["retract"]) request->retract = r.Bool(node["retract"], field + ".retract");
}

// The keys that name what an action does: exactly one per action.
const std::vector<std::string> kActionKinds = {"pose", "punch", "step_strike", "kick", "step", "move", "push", "get_up"};

// The keys an action's mapping may hold: `keys` (at_s, robot), the pose's
// joint changes, and the kinds.
std::vector<std::string> ActionKeys(std::vector<std::string> keys) {
  keys.insert(keys.end(), {"joints_deg", "joints_offset_deg"});
  keys.insert(keys.end(), kActionKinds.begin(), kActionKinds.end());
  return keys;
}

// What an action does (pose, joints_deg, punch, step_strike, kick, step, move, push), into `a`.
void ReadActionBody(const Reader& r, const YAML::Node& an, const std::string& field,
                    const robots::RobotModel& model, Action* a) {
  int kinds = 0;
  for (const std::string& k : kActionKinds) kinds += an[k] ? 1 : 0;
  if (an["joints_deg"] && !an["pose"] && kinds == 0) kinds = 1;
  if (an["joints_offset_deg"] && !an["pose"] && kinds == 0) {
    r.Fail(an["joints_offset_deg"], field + ".joints_offset_deg", "needs a pose to be offset from (pose: guard, ...)");
  }
  if (kinds != 1) {
    r.Fail(an, field, "needs exactly one of pose (or joints_deg), " +
                          input::JoinNames({kActionKinds.begin() + 1, kActionKinds.end()}));
  }
  bool other_kind = false;  // than a pose
  for (const std::string& k : kActionKinds) other_kind = other_kind || (k != "pose" && an[k]);
  for (const char* key : {"joints_deg", "joints_offset_deg"}) {
    if (an[key] && other_kind) r.Fail(an[key], field + "." + key, "goes with a pose action only");
  }
  if (an["pose"] || an["joints_deg"]) {
    a->kind = Action::Kind::kPose;
    if (an["pose"]) a->pose.pose = r.Choice(an["pose"], field + ".pose", "pose", robots::PoseNames());
    if (an["joints_deg"]) ReadJointsDeg(r, an["joints_deg"], field + ".joints_deg", model, &a->pose.joints_deg);
    if (const YAML::Node offsets = an["joints_offset_deg"]) {
      Eigen::VectorXd base;
      robots::NamedPose(model, a->pose.pose, &base);
      RefuseBoth(r, offsets, field + ".joints_offset_deg", a->pose.joints_deg);
      ReadJointsDeg(r, offsets, field + ".joints_offset_deg", model, &a->pose.joints_offset_deg, &base,
                    a->pose.pose);
    }
  } else if (const YAML::Node p = an["punch"]) {
    a->kind = Action::Kind::kPunch;
    const std::string pf = field + ".punch";
    r.RequireMap(p, pf, {"limb", "target", "kind", "arc_angle_deg", "planner", "timing", "adaptive_step_m", "retract"});
    ReadPunchRequest(r, p, pf, &a->punch.request);
  } else if (const YAML::Node ss_node = an["step_strike"]) {
    a->kind = Action::Kind::kStepStrike;
    const std::string pf = field + ".step_strike";
    r.RequireMap(ss_node, pf, {"limb", "target", "kind", "arc_angle_deg", "step_m", "lead", "planner", "timing",
                               "adaptive_step_m", "retract"});
    StepStrikeAction& ss = a->step_strike;
    ReadPunchRequest(r, ss_node, pf, &ss.punch);
    if (ss_node["step_m"]) ss.step.step_m = r.Number(ss_node["step_m"], pf + ".step_m", 0.0, 0.1, "m");
    if (ss_node["lead"]) ss.lead_same = r.Choice(ss_node["lead"], pf + ".lead", "lead", {"same", "opposite"}) == "same";
    // lead 'opposite': the right hand punches as the left foot steps (a cross).
    const bool right_hand = ss.punch.limb == robots::LimbId::kRArm;
    ss.step.stepping = ss.lead_same == right_hand ? planner::Side::kRight : planner::Side::kLeft;
  } else if (const YAML::Node kick_node = an["kick"]) {
    a->kind = Action::Kind::kKick;
    const std::string pf = field + ".kick";
    r.RequireMap(kick_node, pf, {"limb", "target", "timing", "retract"});
    KickAction& kick = a->kick;
    if (kick_node["limb"]) {
      kick.kick.kicking = r.Choice(kick_node["limb"], pf + ".limb", "limb", KickLimbNames()) == "LLeg"
                              ? planner::Side::kLeft
                              : planner::Side::kRight;
    }
    if (kick_node["target"]) {
      // The punches' targets and the low kick's thigh.
      std::vector<std::string> targets = TargetNames();
      targets.push_back("thigh");
      const std::string target = r.Choice(kick_node["target"], pf + ".target", "target", targets);
      kick.thigh = target == "thigh";
      if (!kick.thigh) planner::ParseTarget(target, &kick.target);
    }
    if (kick_node["timing"]) {
      planner::Timing timing = planner::Timing::kBezier;
      // The kick's own timing (whole_body.h) is fast at the end or not;
      // time-optimal timing is the arms'.
      static const std::vector<std::string> kKickTimings{"none", "bezier"};
      planner::ParseTiming(r.Choice(kick_node["timing"], pf + ".timing", "timing", kKickTimings), &timing);
      kick.kick.fast_end = timing != planner::Timing::kNone;
    }
    if (kick_node["retract"]) kick.retract = r.Bool(kick_node["retract"], pf + ".retract");
  } else if (const YAML::Node step_node = an["step"]) {
    a->kind = Action::Kind::kStep;
    const std::string pf = field + ".step";
    r.RequireMap(step_node, pf, {"foot", "forward_m"});
    planner::StepDef& step = a->step.step;
    if (step_node["foot"]) {
      step.stepping = r.Choice(step_node["foot"], pf + ".foot", "foot", {"left", "right"}) == "left"
                          ? planner::Side::kLeft
                          : planner::Side::kRight;
    }
    if (step_node["forward_m"]) step.step_m = r.Number(step_node["forward_m"], pf + ".forward_m", StepAction::kForwardRange);
  } else if (const YAML::Node move_node = an["move"]) {
    a->kind = Action::Kind::kMove;
    const std::string pf = field + ".move";
    r.RequireMap(move_node, pf, {"forward_m", "left_m", "turn_deg", "stride_m", "lead", "gait", "step_s"});
    if (move_node["gait"]) a->move.zmp_gait = r.Choice(move_node["gait"], pf + ".gait", "gait", {"zmp", "static"}) == "zmp";
    if (const YAML::Node step_s = move_node["step_s"]) {
      if (!a->move.zmp_gait) r.Fail(step_s, pf + ".step_s", "is the zmp gait's: a static step takes 2 s");
      const double period = r.Number(step_s, pf + ".step_s", MoveAction::kStepRange);
      a->move.gait.single_support_s = MoveAction::kSingleSupportShare * period;
      a->move.gait.double_support_s = period - a->move.gait.single_support_s;
    }
    planner::WalkDef& walk = a->move.walk;
    if (move_node["forward_m"]) walk.forward_m = r.Number(move_node["forward_m"], pf + ".forward_m", MoveAction::kForwardRange);
    if (move_node["left_m"]) walk.left_m = r.Number(move_node["left_m"], pf + ".left_m", MoveAction::kLeftRange);
    if (move_node["turn_deg"]) {
      walk.turn_rad = r.Number(move_node["turn_deg"], pf + ".turn_deg", MoveAction::kTurnRange) * std::numbers::pi / 180.0;
    }
    if (std::abs(walk.forward_m) < 0.001 && std::abs(walk.left_m) < 0.001 && std::abs(walk.turn_rad) < 0.001) {
      r.Fail(move_node, pf, "moves less than 1 mm and turns less than 0.06 deg: give forward_m, left_m or turn_deg");
    }
    if (move_node["stride_m"]) walk.stride_m = r.Number(move_node["stride_m"], pf + ".stride_m", MoveAction::kStrideRange);
    if (move_node["lead"]) {
      walk.lead = r.Choice(move_node["lead"], pf + ".lead", "lead", {"left", "right"}) == "left" ? planner::Side::kLeft
                                                                                              : planner::Side::kRight;
    }
  } else if (const YAML::Node push_node = an["push"]) {
    a->kind = Action::Kind::kPush;
    const std::string pf = field + ".push";
    r.RequireMap(push_node, pf, {"impulse_n_s", "link"});
    const YAML::Node impulse = push_node["impulse_n_s"];
    if (!impulse || !impulse.IsSequence() || impulse.size() != 3) {
      r.Fail(impulse ? impulse : push_node, pf + ".impulse_n_s",
             "expected [forward, left, up] in N s, in the robot's start heading");
    }
    for (int i = 0; i < 3; ++i) {
      a->push.impulse_n_s[i] =
          r.Number(impulse[i], pf + ".impulse_n_s[" + std::to_string(i) + "]", PushAction::kImpulseRange);
    }
    if (push_node["link"]) a->push.link = r.String(push_node["link"], pf + ".link");
    // The default too: another URDF may have no "torso".
    if (model.FindLink(a->push.link) < 0) {
      std::vector<std::string> names;
      for (const robots::Link& link : model.links()) names.push_back(link.name);
      r.Fail(push_node["link"] ? push_node["link"] : push_node, pf + ".link",
             "unknown link '" + input::Printable(a->push.link) + "' of " + model.source() +
                 input::DidYouMean(a->push.link, names));
    }
  } else if (const YAML::Node get_up = an["get_up"]) {
    a->kind = Action::Kind::kGetUp;
    const std::string pf = field + ".get_up";
    // `get_up: {}`; an empty value (`get_up:`) too.
    if (!get_up.IsNull()) {
      r.RequireMap(get_up, pf, {"side"});
      if (get_up["side"]) {
        const std::string side = r.Choice(get_up["side"], pf + ".side", "side", {"auto", "front", "back"});
        if (side != "auto") a->get_up.front = side == "front";
      }
    }
  }
}

// Between rounds the rest holds a count begun at the bell (docs/referee.md).
void RefuseShortRest(const Reader& r, const YAML::Node& node, const std::string& field,
                     const referee::RefereeRules& rules) {
  if (rules.rounds > 1 && rules.rest_s < rules.count_s) {
    r.Fail(node["rest_s"] ? node["rest_s"] : node, field + ".rest_s",
           "must be at least the count (" + input::FormatNumber(rules.count_s) +
               " s) between rounds: a count begun at the bell ends within the rest");
  }
}

// referee: the rules a scripted run is scored by. By default one round as
// long as the run (rounds * round_s + the rests between them fill it).
referee::RefereeRules ReadReferee(const Reader& r, const YAML::Node& node, double duration_s) {
  r.RequireMap(node, "referee", {"rounds", "round_s", "rest_s", "clean_impulse_n_s", "count_s"});
  referee::RefereeRules rules;
  rules.rounds = 1;
  rules.rest_s = 0.0;
  if (node["rounds"]) rules.rounds = static_cast<int>(r.Integer(node["rounds"], "referee.rounds", 1, 15));
  if (node["rest_s"]) rules.rest_s = r.Number(node["rest_s"], "referee.rest_s", 0.0, 600.0, "s");
  if (node["count_s"]) rules.count_s = r.Number(node["count_s"], "referee.count_s", 0.0, 60.0, "s", true);
  if (node["clean_impulse_n_s"]) {
    rules.clean_impulse_n_s = r.Number(node["clean_impulse_n_s"], "referee.clean_impulse_n_s", 0.0, 10.0, "N s", true);
    rules.min_event_impulse_n_s = std::min(rules.min_event_impulse_n_s, rules.clean_impulse_n_s);
  }
  RefuseShortRest(r, node, "referee", rules);
  if (node["round_s"]) {
    rules.round_s = r.Number(node["round_s"], "referee.round_s", 0.0, 600.0, "s", true);
  } else {
    rules.round_s = (duration_s - (rules.rounds - 1) * rules.rest_s) / rules.rounds;
    if (!(rules.round_s > 0.0)) {
      r.Fail(node, "referee.round_s",
             "left out, it fills duration_s with the rounds and their rests, and the rests (" +
                 input::FormatNumber((rules.rounds - 1) * rules.rest_s) + " s) leave no time: give round_s");
    }
  }
  return rules;
}

// One boxer of fight: a style's name, or {style: NAME, field: value, ...}
// overriding the named style's fields.
BoxerStyle ReadBoxer(const Reader& r, const YAML::Node& node, const std::string& field) {
  std::vector<std::string> names;
  for (const BoxerStyle& st : BoxerStyles()) names.push_back(st.name);
  const auto named = [&](const YAML::Node& n, const std::string& f) {
    const std::string name = r.Choice(n, f, "style", names);
    return *std::find_if(BoxerStyles().begin(), BoxerStyles().end(),
                         [&](const BoxerStyle& st) { return st.name == name; });
  };
  if (node.IsScalar()) return named(node, field);
  r.RequireMap(node, field, {"style", "aggression", "decide_every_s", "recover_s", "kinds", "blocks",
                             "block_speed_m_s", "block_distance_m", "keep_min_m", "keep_max_m", "guard_pitch_deg",
                             "step_strike_share", "footwork"});
  if (!node["style"]) r.Fail(node, field + ".style", "required: " + input::JoinNames(names));
  BoxerStyle st = named(node["style"], field + ".style");
  const auto number = [&](const char* key, double lo, double hi, const char* unit, double* out) {
    if (node[key]) *out = r.Number(node[key], field + "." + key, lo, hi, unit);
  };
  number("aggression", 0.0, 1.0, "", &st.aggression);
  if (node["decide_every_s"]) {
    st.decide_every_s = r.Number(node["decide_every_s"], field + ".decide_every_s", 0.0, 2.0, "s", true);
  }
  number("recover_s", 0.0, 5.0, "s", &st.recover_s);
  number("block_speed_m_s", 0.0, 10.0, "m/s", &st.block_speed_m_s);
  number("block_distance_m", 0.0, 0.5, "m", &st.block_distance_m);
  number("keep_min_m", 0.0, 5.0, "m", &st.keep_min_m);
  number("keep_max_m", 0.0, 5.0, "m", &st.keep_max_m);
  number("guard_pitch_deg", -30.0, 30.0, "deg", &st.guard_pitch_deg);
  number("step_strike_share", 0.0, 1.0, "", &st.step_strike_share);
  if (node["blocks"]) st.blocks = r.Bool(node["blocks"], field + ".blocks");
  if (node["footwork"]) st.walks = r.Choice(node["footwork"], field + ".footwork", "footwork", {"step", "walk"}) == "walk";
  if (const YAML::Node k = node["kinds"]) {
    if (!k.IsSequence() || k.size() == 0) r.Fail(k, field + ".kinds", "expected a non-empty list of kinds ([jab, hook])");
    st.kinds.clear();
    for (size_t i = 0; i < k.size(); ++i) {
      const std::string kf = field + ".kinds[" + std::to_string(i) + "]";
      planner::PunchKind kind = planner::PunchKind::kJab;
      planner::ParsePunchKind(r.Choice(k[i], kf, "kind", planner::PunchKindNames()), &kind);
      st.kinds.push_back(kind);
    }
  }
  if (st.keep_min_m > st.keep_max_m) {
    r.Fail(node["keep_min_m"] ? node["keep_min_m"] : node, field + ".keep_min_m",
           "must not exceed keep_max_m (" + input::FormatNumber(st.keep_max_m) + " m)");
  }
  return st;
}

// fight: the bout's rounds and the boxers; a robot left out follows the actions list.
FightSpec ReadFight(const Reader& r, const YAML::Node& node) {
  r.RequireMap(node, "fight", {"rounds", "round_s", "rest_s", "red", "blue"});
  FightSpec fight;
  referee::RefereeRules& rules = fight.rules;
  if (node["rounds"]) rules.rounds = static_cast<int>(r.Integer(node["rounds"], "fight.rounds", 1, 15));
  if (node["round_s"]) rules.round_s = r.Number(node["round_s"], "fight.round_s", 0.0, 600.0, "s", true);
  if (node["rest_s"]) rules.rest_s = r.Number(node["rest_s"], "fight.rest_s", 0.0, 600.0, "s");
  RefuseShortRest(r, node, "fight", rules);
  for (int i = 0; i < 2; ++i) {
    if (const YAML::Node b = node[kRobotNames[i]]) fight.boxers[i] = ReadBoxer(r, b, std::string("fight.") + kRobotNames[i]);
  }
  if (!fight.boxers[0] && !fight.boxers[1]) r.Fail(node, "fight", "needs a boxer: red, blue or both (red: swarmer)");
  return fight;
}

// start_jitter: the ranges, and a start distance the arena takes whatever the seed draws.
StartJitter ReadStartJitter(const Reader& r, const YAML::Node& node, double distance_m) {
  r.RequireMap(node, "start_jitter", {"distance_m", "joints_deg"});
  StartJitter jitter;
  if (node["distance_m"]) {
    jitter.distance_m = r.Number(node["distance_m"], "start_jitter.distance_m", StartJitter::kDistanceRange);
  }
  if (node["joints_deg"]) {
    jitter.joints_deg = r.Number(node["joints_deg"], "start_jitter.joints_deg", StartJitter::kJointsRange);
  }
  const input::Range& range = arena::ArenaDef::kDistanceRange;
  if (distance_m - jitter.distance_m < range.lo || distance_m + jitter.distance_m > range.hi) {
    r.Fail(node["distance_m"] ? node["distance_m"] : node, "start_jitter.distance_m",
           "robots.distance_m +- start_jitter.distance_m (" + input::FormatNumber(distance_m) + " +- " +
               input::FormatNumber(jitter.distance_m) + " m) must stay in [" + input::FormatNumber(range.lo) +
               ", " + input::FormatNumber(range.hi) + "] m, whatever the seed draws");
  }
  return jitter;
}

// A list index in an override's path: digits only, short enough to convert.
bool ParseIndex(const std::string& key, std::size_t* index) {
  constexpr std::size_t kMaxDigits = 9;
  if (key.empty() || key.size() > kMaxDigits) return false;
  if (!std::all_of(key.begin(), key.end(), [](char c) { return c >= '0' && c <= '9'; })) return false;
  *index = std::stoul(key);
  return true;
}

// Every node of the tree under `node`, keys too, as the option's.
void AddOverriddenTree(Reader* r, const YAML::Node& node, const std::string& option) {
  r->AddOverridden(node, option);
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      r->AddOverridden(it->first, option);
      AddOverriddenTree(r, it->second, option);
    }
  } else if (node.IsSequence()) {
    for (auto it = node.begin(); it != node.end(); ++it) AddOverriddenTree(r, *it, option);
  }
}

// The key node of `key` in `map`, which holds it.
YAML::Node KeyNode(const YAML::Node& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->first;
  }
  return YAML::Node();
}

// One override into the document: its path walked from the top (mappings by
// key, lists by index), the missing mapping keys added, its value put at the
// end. The nodes it adds are recorded as the option's, so that the reader
// places their errors at the option.
void ApplyOverride(Reader* r, const YAML::Node& root, const ScenarioOverride& o) {
  const input::Location where{o.option, 0, 0};
  std::string field;  // the path walked so far, as the reader names fields: "actions[0].at_s"
  std::string whole;
  for (const std::string& key : o.path) {
    std::size_t index = 0;
    whole += ParseIndex(key, &index) ? "[" + key + "]" : (whole.empty() ? key : "." + key);
  }
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(where, whole, "YAML syntax: " + e.msg);
  }
  // Handles are moved with reset(): assigning one YAML::Node to another
  // would overwrite the node it refers to.
  YAML::Node node;
  node.reset(root);
  for (std::size_t i = 0; i < o.path.size(); ++i) {
    const std::string& key = o.path[i];
    const bool last = i + 1 == o.path.size();
    YAML::Node next;
    if (node.IsSequence()) {
      std::size_t index = 0;
      if (!ParseIndex(key, &index)) {
        throw ScenarioError(where, field.empty() ? key : field,
                            "is a list: expected an index (0, 1, ...), got '" + input::Printable(key) + "'");
      }
      const std::string list = field;
      field += "[" + key + "]";
      if (index >= node.size()) {
        throw ScenarioError(where, field,
                            "past the end of " + list + ", which has " + std::to_string(node.size()) +
                                (node.size() == 1 ? " entry" : " entries") +
                                " (to add one, set the whole list: --set '" + list + "=[...]')");
      }
      if (last) node[index] = value;
      next.reset(node[index]);
    } else if (node.IsMap() || node.IsNull()) {  // a key with no value becomes a mapping
      field = field.empty() ? key : field + "." + key;
      const bool added = !static_cast<const YAML::Node&>(node)[key].IsDefined();
      if (last) {
        node[key] = value;
      } else if (added) {
        node[key] = YAML::Node(YAML::NodeType::Map);
      }
      next.reset(node[key]);
      if (added) r->AddOverridden(KeyNode(node, key), o.option);
      if (added && !last) r->AddOverridden(next, o.option);
    } else {
      throw ScenarioError(where, field,
                          "holds a value, not a mapping or list: " + whole + " cannot be set in it");
    }
    if (last) AddOverriddenTree(r, next, o.option);
    node.reset(next);
  }
}

// "a.b[2].c" into {"a", "b", "2", "c"}: each part between dots a key, not
// empty, then any number of "[index]". False when it is not of that form.
bool SplitOverridePath(const std::string& path, std::vector<std::string>* keys) {
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string part = path.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    const std::size_t bracket = part.find('[');
    const std::string key = part.substr(0, bracket);
    if (key.empty() || key.find(']') != std::string::npos) return false;
    keys->push_back(key);
    for (std::size_t i = bracket; i != std::string::npos && i < part.size();) {
      const std::size_t close = part.find(']', i);
      std::size_t index = 0;
      if (part[i] != '[' || close == std::string::npos || !ParseIndex(part.substr(i + 1, close - i - 1), &index)) {
        return false;
      }
      keys->push_back(part.substr(i + 1, close - i - 1));
      i = close + 1;
    }
    if (dot == std::string::npos) return true;
    start = dot + 1;
  }
}

// The reader, with the overrides put into the document first.
Scenario ReadScenario(const std::string& yaml, const std::filesystem::path& file,
                      const std::vector<ScenarioOverride>& overrides);

}  // namespace

bool ParseOverride(const std::string& text, ScenarioOverride* out, std::string* why) {
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    *why = "expected PATH=VALUE (e.g. --set physics.step_s=0.0005), got '" + input::Printable(text) + "'";
    return false;
  }
  ScenarioOverride o;
  o.option = "--set " + input::Printable(text);
  o.value = text.substr(equals + 1);
  if (!SplitOverridePath(text.substr(0, equals), &o.path)) {
    *why = "PATH '" + input::Printable(text.substr(0, equals)) +
           "' must be keys joined by '.', a list's index as a key or in brackets "
           "(physics.step_s, actions.0.at_s, actions[0].at_s)";
    return false;
  }
  *out = std::move(o);
  return true;
}

Scenario LoadScenarioWithOverrides(const std::filesystem::path& file,
                                   const std::vector<ScenarioOverride>& overrides) {
  std::string text;
  try {
    text = input::ReadInputFile(file, kMaxScenarioBytes, "scenario file");
  } catch (const input::InputFileError& e) {
    throw ScenarioError(e);
  }
  return ReadScenario(text, file, overrides);
}

Scenario ParseScenarioWithOverrides(const std::string& yaml, const std::filesystem::path& file,
                                    const std::vector<ScenarioOverride>& overrides) {
  return ReadScenario(yaml, file, overrides);
}

Scenario LoadScenario(const std::filesystem::path& file) { return LoadScenarioWithOverrides(file, {}); }

Scenario ParseScenario(const std::string& yaml, const std::filesystem::path& file) {
  return ReadScenario(yaml, file, {});
}

namespace {

Scenario ReadScenario(const std::string& yaml, const std::filesystem::path& file,
                      const std::vector<ScenarioOverride>& overrides) {
  Scenario s;
  s.file = file;
  Reader r(file.string(), &s.locations);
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
  for (const ScenarioOverride& o : overrides) ApplyOverride(&r, root, o);
  r.RequireMap(root, "", {"name", "description", "duration_s", "seed", "start_jitter", "physics", "servo",
                          "robots", "actions", "output", "referee", "fight"});
  r.Record("", root);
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
  if (root["duration_s"]) s.duration_s = r.Number(root["duration_s"], "duration_s", kDurationRange);
  if (root["seed"]) s.seed = r.Integer(root["seed"], "seed", 0, 4294967295LL);

  if (const YAML::Node n = root["physics"]) r.Fields(n, "physics", arena::PhysicsDef::Fields(), &s.physics);
  if (const YAML::Node n = root["servo"]) r.Fields(n, "servo", arena::ServoDef::Fields(), &s.servo);
  if (root["robots"] && root["robots"].IsMap() && root["robots"]["distance_m"]) {
    s.distance_m = r.Number(root["robots"]["distance_m"], "robots.distance_m", arena::ArenaDef::kDistanceRange);
  }
  {
    // What only the combination can tell (a tick that is not a whole number
    // of steps), checked where the arena checks it.
    arena::ArenaDef def;
    def.physics = s.physics;
    def.servo = s.servo;
    def.distance_m = s.distance_m;
    if (const std::optional<input::InputError> e = def.Check()) throw Locate(s, *e);
  }
  if (const std::string why = WhyNotDuration(s.duration_s, s.physics.step_s); !why.empty()) {
    r.Fail(root["duration_s"] ? root["duration_s"] : root, "duration_s", why);
  }
  if (const YAML::Node n = root["start_jitter"]) s.start_jitter = ReadStartJitter(r, n, s.distance_m);
  if (const YAML::Node n = root["fight"]) {
    if (root["referee"]) r.Fail(root["referee"], "referee", "goes without fight: a fight has its own referee (fight.rounds, ...)");
    s.fight = ReadFight(r, n);
    s.referee = s.fight->rules;
    // Left out, the run holds the whole bout and a count begun at the last bell.
    if (!root["duration_s"]) {
      s.duration_s = std::ceil(s.fight->rules.bout_s() + s.fight->rules.count_s + 1.0);
      if (s.duration_s > kDurationRange.hi) {
        r.Fail(n, "fight", "the bout and a last count (" + input::FormatNumber(s.duration_s) +
                               " s) are longer than a run may be (600 s): fewer or shorter rounds");
      }
    }
  } else if (root["referee"]) {
    s.referee = ReadReferee(r, root["referee"], s.duration_s);
  }

  // Robots: models are loaded here so that joint names can be checked.
  for (int i = 0; i < 2; ++i) {
    s.robots[i].urdf_field = "robots/nao/nao.urdf";
    s.robots[i].urdf = ProjectDir() / s.robots[i].urdf_field;
  }
  YAML::Node robot_nodes[2];
  if (const YAML::Node n = root["robots"]) {
    r.RequireMap(n, "robots", {"distance_m", "red", "blue"});
    for (int i = 0; i < 2; ++i) {
      const std::string field = std::string("robots.") + kRobotNames[i];
      const YAML::Node rn = n[kRobotNames[i]];
      if (!rn) continue;
      robot_nodes[i] = rn;
      r.RequireMap(rn, field,
                   {"urdf", "pose", "joints_deg", "joints_offset_deg", "balance", "get_up",
                    "recovery_step"});
      RobotSpec& spec = s.robots[i];
      if (rn["urdf"]) {
        spec.urdf_field = r.String(rn["urdf"], field + ".urdf");
        spec.urdf = ResolveUrdf(r, rn["urdf"], field + ".urdf", spec.urdf_field, file);
      }
      if (rn["pose"]) spec.pose = r.Choice(rn["pose"], field + ".pose", "pose", robots::PoseNames());
      if (rn["balance"]) spec.balance = r.Bool(rn["balance"], field + ".balance");
      if (rn["get_up"]) spec.get_up = r.Bool(rn["get_up"], field + ".get_up");
      if (rn["recovery_step"]) {
        spec.recovery_step = r.Bool(rn["recovery_step"], field + ".recovery_step");
        // The balance takes the legs back after a step: the step turns it
        // on, and cannot go with it turned off.
        if (spec.recovery_step && rn["balance"] && !spec.balance) {
          r.Fail(rn["recovery_step"], field + ".recovery_step",
                 "needs " + field + ".balance: true (or no balance field: the step turns it on)");
        }
        spec.balance = spec.balance || spec.recovery_step;
      }
    }
  }
  for (int i = 0; i < 2; ++i) {
    // One parse per file: both robots share a model from the same URDF.
    if (i == 1 && s.robots[1].urdf == s.robots[0].urdf) {
      s.robots[1].model = s.robots[0].model;
    } else {
      // A broken model is reported at both places: the scenario's field, then the URDF's own.
      try {
        s.robots[i].model = std::make_shared<const robots::RobotModel>(robots::RobotModel::LoadFile(s.robots[i].urdf));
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
    }
    if (robot_nodes[i] && robot_nodes[i]["joints_deg"]) {
      ReadJointsDeg(r, robot_nodes[i]["joints_deg"], std::string("robots.") + kRobotNames[i] + ".joints_deg",
                    *s.robots[i].model, &s.robots[i].joints_deg);
    }
    if (robot_nodes[i] && robot_nodes[i]["joints_offset_deg"]) {
      const std::string field = std::string("robots.") + kRobotNames[i] + ".joints_offset_deg";
      Eigen::VectorXd base;
      robots::NamedPose(*s.robots[i].model, s.robots[i].pose, &base);
      RefuseBoth(r, robot_nodes[i]["joints_offset_deg"], field, s.robots[i].joints_deg);
      ReadJointsDeg(r, robot_nodes[i]["joints_offset_deg"], field, *s.robots[i].model, &s.robots[i].joints_offset_deg,
                    &base, s.robots[i].pose);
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
      r.Record(field, an);
      r.RequireMap(an, field, ActionKeys({"at_s", "robot"}));
      Action a;
      a.index = static_cast<int>(i);
      if (!an["at_s"]) r.Fail(an, field + ".at_s", "required: when the action starts, in s");
      a.at_s = r.Number(an["at_s"], field + ".at_s", 0.0, s.duration_s, "s");
      if (a.at_s >= s.duration_s) {
        r.Fail(an["at_s"], field + ".at_s", "at " + an["at_s"].Scalar() + " s is past the end (duration_s = " +
                                                input::FormatNumber(s.duration_s) + ")");
      }
      if (a.at_s < previous_at) {
        r.Fail(an["at_s"], field + ".at_s", "actions must be in time order (" + an["at_s"].Scalar() +
                                                " s comes after " + input::FormatNumber(previous_at) + " s)");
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
      if (s.fight && s.fight->boxers[a.robot]) {
        r.Fail(an["robot"], field + ".robot",
               std::string(kRobotNames[a.robot]) + " is fight." + kRobotNames[a.robot] +
                   "'s boxer, which decides for itself: give actions to a robot the fight leaves out");
      }
      const robots::RobotModel& model = *s.robots[a.robot].model;

      ReadActionBody(r, an, field, model, &a);
      s.actions.push_back(a);
    }
  }

  if (const YAML::Node n = root["output"]) {
    r.RequireMap(n, "output", {"frames", "fps", "width", "height", "camera", "timeseries"});
    OutputSpec& o = s.output;
    if (n["frames"]) o.frames = r.Bool(n["frames"], "output.frames");
    if (n["fps"]) o.fps = static_cast<int>(r.Integer(n["fps"], "output.fps", render::kMinFps, render::kMaxFps));
    auto side = [&](const char* key) {
      return static_cast<int>(r.Integer(n[key], std::string("output.") + key, render::kMinImageSide,
                                        render::kMaxImageSide));
    };
    if (n["width"]) o.width = side("width");
    if (n["height"]) o.height = side("height");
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

}  // namespace

std::string WhyNotDuration(double duration_s, double step_s) {
  if (std::string why = input::OutOfRange(duration_s, kDurationRange); !why.empty()) return why;
  if (std::llround(duration_s / step_s) < 1) {
    return "is shorter than one physics step (" + input::FormatNumber(step_s) + " s): the run would simulate nothing";
  }
  return "";
}

Action ParseCommand(const Scenario& scenario, int robot, double at_s, const std::string& yaml) {
  if (robot != 0 && robot != 1) throw std::invalid_argument("command: robot must be 0 (red) or 1 (blue)");
  std::map<std::string, input::Location> locations;
  const Reader r("<command>", &locations);
  YAML::Node node;
  try {
    node = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    r.Fail(e.mark, "", "YAML syntax: " + e.msg);
  }
  r.RequireMap(node, "command", ActionKeys({}));
  const RobotSpec& spec = scenario.robots[robot];
  const std::shared_ptr<const robots::RobotModel> model =
      spec.model ? spec.model : std::make_shared<const robots::RobotModel>(robots::RobotModel::LoadFile(spec.urdf));
  Action a;
  a.at_s = at_s;
  a.robot = robot;
  a.index = -1;
  ReadActionBody(r, node, "command", *model, &a);
  return a;
}

ScenarioError Locate(const Scenario& scenario, const input::InputError& error) {
  if (error.located()) return ScenarioError(error);
  const std::vector<std::string>& fields = error.fields();
  for (const std::string& f : fields) {
    if (const auto it = scenario.locations.find(f); it != scenario.locations.end()) {
      return ScenarioError(error.At(it->second, f));
    }
  }
  // None is set in the file (a default is to blame): the enclosing mapping.
  const std::string blamed = error.field();
  std::string parent = blamed;
  while (!parent.empty()) {
    const size_t cut = parent.find_last_of(".[");
    parent.resize(cut == std::string::npos ? 0 : cut);
    if (const auto it = scenario.locations.find(parent); it != scenario.locations.end()) {
      return ScenarioError(error.At(it->second, blamed));
    }
  }
  return ScenarioError(error.At({scenario.file.string(), 0, 0}, blamed));
}

}  // namespace naobox::scenarios
