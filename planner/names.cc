#include <array>
#include <utility>

#include "naobox/planner/punch.h"

namespace naobox::planner {
namespace {

template <typename E, size_t N>
bool Parse(const std::array<std::pair<std::string_view, E>, N>& table, std::string_view name,
           E* out) {
  for (const auto& [n, e] : table) {
    if (n == name) {
      *out = e;
      return true;
    }
  }
  return false;
}

template <typename E, size_t N>
std::string_view Name(const std::array<std::pair<std::string_view, E>, N>& table, E e) {
  for (const auto& [n, v] : table) {
    if (v == e) return n;
  }
  return "?";
}

template <typename E, size_t N>
std::vector<std::string> Names(const std::array<std::pair<std::string_view, E>, N>& table) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.emplace_back(entry.first);
  return out;
}

constexpr std::array<std::pair<std::string_view, Target>, 2> kTargets{
    {{"head", Target::kHead}, {"torso", Target::kTorso}}};
constexpr std::array<std::pair<std::string_view, PathPlanner>, 4> kPlanners{
    {{"straight", PathPlanner::kStraight},
     {"potential_field", PathPlanner::kPotentialField},
     {"swing", PathPlanner::kSwing},
     {"rrt_connect", PathPlanner::kRrtConnect}}};
constexpr std::array<std::pair<std::string_view, PunchKind>, 4> kKinds{
    {{"jab", PunchKind::kJab},
     {"cross", PunchKind::kCross},
     {"hook", PunchKind::kHook},
     {"uppercut", PunchKind::kUppercut}}};
constexpr std::array<std::pair<std::string_view, Timing>, 3> kTimings{
    {{"none", Timing::kNone}, {"bezier", Timing::kBezier}, {"topp", Timing::kTimeOptimal}}};
constexpr std::array<std::pair<std::string_view, CurveType>, 2> kCurves{
    {{"A", CurveType::kA}, {"B", CurveType::kB}}};
constexpr std::array<std::pair<std::string_view, PlanStatus>, 6> kStatuses{
    {{"reached_target", PlanStatus::kReachedTarget},
     {"blocked", PlanStatus::kBlocked},
     {"iteration_cap", PlanStatus::kIterationCap},
     {"ik_stuck", PlanStatus::kIkStuck},
     {"unreachable", PlanStatus::kUnreachable},
     {"invalid_request", PlanStatus::kInvalidRequest}}};

}  // namespace

std::string_view TargetName(Target target) { return Name(kTargets, target); }
std::string_view PathPlannerName(PathPlanner planner) { return Name(kPlanners, planner); }
std::string_view TimingName(Timing timing) { return Name(kTimings, timing); }
std::string_view PunchKindName(PunchKind kind) { return Name(kKinds, kind); }
std::string_view PlanStatusName(PlanStatus status) { return Name(kStatuses, status); }

bool ParseTarget(std::string_view name, Target* target) { return Parse(kTargets, name, target); }
bool ParsePlanner(std::string_view name, PathPlanner* planner) {
  return Parse(kPlanners, name, planner);
}
bool ParseTiming(std::string_view name, Timing* timing) { return Parse(kTimings, name, timing); }
bool ParsePunchKind(std::string_view name, PunchKind* kind) { return Parse(kKinds, name, kind); }
bool ParseCurveType(std::string_view name, CurveType* type) { return Parse(kCurves, name, type); }

const std::vector<std::string>& TargetNames() {
  static const std::vector<std::string> names = Names(kTargets);
  return names;
}
const std::vector<std::string>& PlannerNames() {
  static const std::vector<std::string> names = Names(kPlanners);
  return names;
}
const std::vector<std::string>& TimingNames() {
  static const std::vector<std::string> names = Names(kTimings);
  return names;
}
const std::vector<std::string>& PunchKindNames() {
  static const std::vector<std::string> names = Names(kKinds);
  return names;
}
const std::vector<std::string>& CurveTypeNames() {
  static const std::vector<std::string> names = Names(kCurves);
  return names;
}

}  // namespace naobox::planner
