// A fight scenario: what the YAML file says, validated, with every default
// filled in. docs/scenarios.md documents each field, its unit, default and range.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "naobox/arena/arena.h"
#include "naobox/input/diagnostic.h"
#include "naobox/planner/punch.h"
#include "naobox/planner/gait.h"
#include "naobox/planner/whole_body.h"
#include "naobox/referee/referee.h"
#include "naobox/robots/robot_model.h"

namespace naobox::scenarios {

// Bad scenario input, located. what() reads "<file>:<line>:<column>: error: <field>: <reason>".
class ScenarioError : public input::InputError {
 public:
  using input::InputError::InputError;
  explicit ScenarioError(const input::InputError& e) : input::InputError(e) {}
};

struct RobotSpec {
  std::filesystem::path urdf;  // resolved, absolute
  std::string urdf_field;      // as written, for messages
  std::string pose = "guard";  // start pose name
  std::map<std::string, double> joints_deg;  // start overrides by joint name, degrees
  std::map<std::string, double> joints_offset_deg;  // added to the pose's angles, degrees
  // The closed-loop standing balance (scenarios/src/balance.h) corrects the
  // legs' setpoints at every servo tick while no leg action runs.
  bool balance = false;
  // A push past the balance's reach is caught by a step (scenarios/src/
  // recovery_step.h). Turns the balance on, which takes the legs back after it.
  bool recovery_step = false;
  // After a fall, lying still, the robot gets up by itself (a get_up of the
  // side it lies on), at most kMaxAutoGetUps times in a run.
  bool get_up = false;
  // Loaded once by the reader, shared by both robots when their URDF is the
  // same file; null in a hand-made Scenario (the Simulation loads it then).
  std::shared_ptr<const robots::RobotModel> model;
};

struct PoseAction {
  std::string pose;                          // empty: only joints_deg
  std::map<std::string, double> joints_deg;  // degrees
  std::map<std::string, double> joints_offset_deg;  // added to the pose's angles, degrees (needs a pose)
};

// The strike actions hold the planners' own definitions, filled by the
// reader (names parsed once, the planners' defaults kept); what depends on
// the arena (the servo's tick and limits, the poses) is filled in when the
// action starts.
struct PunchAction {
  planner::PunchRequest request;  // limb, target, planner, timing, retract
};

struct StepStrikeAction {
  planner::StepDef step;          // the stepping foot follows from the limb and the lead
  planner::PunchRequest punch;    // limb, target, planner, timing, retract
  bool lead_same = false;         // lead hand on the stepping foot's side (false: opposite, a cross)
};

// One foot steps forward or back (step.step_m < 0) and the robot stands
// where it lands: the step of step_strike without the punch.
struct StepAction {
  planner::StepDef step;  // the stepping foot and step_m
  // step_m's range: forward to step_strike's longest, back to where the
  // quasi-static step still plans with the margin (tests/planner).
  static constexpr input::Range kForwardRange{-0.05, 0.1, false, "m"};
};

// A walk: single steps (StepAction's) one after the other, each planned
// from the measured state when the last one ends (planner::PlanWalk: the
// feet pass walking straight, part and close sideways or turning). The
// robot's place ends forward_m and left_m from where it started, in its
// start heading, turned turn_rad.
struct MoveAction {
  planner::WalkDef walk;  // forward_m, left_m, turn_rad, stride_m, lead
  // zmp: the whole walk planned at its start by ZMP preview control
  // (planner::PlanGait), open loop, a step every step_s; static: the step
  // action's quasi-static steps, each planned when the last one ends.
  bool zmp_gait = true;
  planner::GaitDef gait;
  static constexpr input::Range kStepRange{0.2, 2.0, false, "s"};
  static constexpr input::Range kForwardRange{-1.0, 1.0, false, "m"};
  static constexpr input::Range kLeftRange{-0.3, 0.3, false, "m"};
  static constexpr input::Range kTurnRange{-180.0, 180.0, false, "deg"};
  static constexpr input::Range kStrideRange{0.0, 0.1, true, "m"};
  // A zmp step's share of single support (the rest: both feet down).
  static constexpr double kSingleSupportShare = 0.75;
};

struct KickAction {
  planner::KickDef kick;          // kicking side, timing (fast_end)
  planner::Target target = planner::Target::kTorso;
  // target: thigh, the low kick: at the opponent's thigh in line with the
  // kicking leg, the leg lower (`target` is then unused).
  bool thigh = false;
  bool retract = true;            // the leg back from the target as soon as the blow has landed
};

// A shove: an impulse on one link over one physics step, in the robot's
// start heading (x forward, y left, z up), at the link's centre of mass. A
// test of balance, or how a knockdown is staged.
struct PushAction {
  Eigen::Vector3d impulse_n_s = Eigen::Vector3d::Zero();
  std::string link = "torso";  // a link of the robot's URDF
  static constexpr input::Range kImpulseRange{-20.0, 20.0, false, "N s"};
};
// Getting up after a fall (scenarios/src/get_up.h): the keyframed motion of
// the side the robot lies on, measured from its torso when `side` is not
// given ("front": face down, "back").
struct GetUpAction {
  std::optional<bool> front;  // none: measured
};
inline constexpr int kMaxAutoGetUps = 3;
struct Action {
  enum class Kind { kPose, kPunch, kStepStrike, kKick, kStep, kMove, kPush, kGetUp };
  double at_s = 0.0;
  int robot = 0;  // 0 red, 1 blue
  Kind kind = Kind::kPose;
  PoseAction pose;
  PunchAction punch;
  StepStrikeAction step_strike;
  KickAction kick;
  StepAction step;
  MoveAction move;
  PushAction push;
  GetUpAction get_up;
  int index = 0;  // position in the actions list, for messages ("actions[3]"); -1 commanded (ParseCommand)
};

// An autonomous boxer's style (fight mode, docs/fight.md): what its
// controller prefers, as parameters. The named styles are BoxerStyles().
struct BoxerStyle {
  std::string name = "boxer";
  // Chance, at each decision with a strike open, that it throws it.
  double aggression = 0.5;
  double decide_every_s = 0.1;  // the controller's period
  double recover_s = 0.3;       // after its own motion ends, before it throws again
  // The punches it chooses among (either hand, head or torso each).
  std::vector<planner::PunchKind> kinds{planner::PunchKind::kJab, planner::PunchKind::kCross,
                                        planner::PunchKind::kHook, planner::PunchKind::kUppercut};
  // Blocks: an opponent's fist closing faster than block_speed_m_s within
  // block_distance_m of its head or torso makes it raise that side's guard.
  bool blocks = true;
  double block_speed_m_s = 0.8;
  double block_distance_m = 0.15;
  // Distance kept, torso to torso (m): it steps back when closer than
  // keep_min_m and in when further than keep_max_m.
  double keep_min_m = 0.0;
  double keep_max_m = 0.34;
  // Guard height: added to both ShoulderPitch angles of the guard (deg;
  // negative raises the fists).
  double guard_pitch_deg = 0.0;
  // Of its steps in, the share that carry a punch (a step-and-strike: the
  // punching side's foot steps, the fist lands in the weight transfer),
  // when one is open from there.
  double step_strike_share = 0.0;
  // How it changes distance: false, one 4 cm step at a time (the step
  // action's); true, further than one step outside its band it walks
  // (a ZMP move) half the way to the band's middle, since the opponent may
  // be closing or backing off too; within a step of the band it steps.
  bool walks = false;
};
// The named styles: "swarmer" (presses, throws hooks and uppercuts often,
// never blocks) and "counterpuncher" (keeps its distance, blocks, throws
// jabs and crosses, mostly after a block).
const std::vector<BoxerStyle>& BoxerStyles();

// fight: a bout between autonomous boxers (or one and a scripted robot),
// scored by the referee over its rounds.
struct FightSpec {
  referee::RefereeRules rules;  // rounds, round_s, rest_s (the rest: the referee's defaults)
  std::optional<BoxerStyle> boxers[2];  // none: that robot follows the actions list
};

struct OutputSpec {
  bool frames = true;
  int fps = 30;
  int width = 640;
  int height = 480;
  std::string camera = "side";
  bool timeseries = true;
  // Also each joint's position, speed, commanded speed and drive torque, each
  // robot's momentum and centre of pressure, and the contact force between
  // the robots, per step (timeseries: full).
  bool timeseries_full = false;
};

// Randomised starts (the scenario's start_jitter): the start distance and
// every joint angle of each start pose drawn uniformly within +- these from
// the scenario's seed, so that a sweep over seeds shows how much a result
// depends on the exact start. The same seed gives the same start, bit for bit.
struct StartJitter {
  double distance_m = 0.0;  // +- on robots.distance_m, m
  double joints_deg = 0.0;  // +- on each joint of both start poses, degrees (then clamped to its limits)
  // A few centimetres and degrees are what "the same fight, started a little
  // differently" means; more is a different fight.
  static constexpr input::Range kDistanceRange{0.0, 0.05, false, "m"};
  static constexpr input::Range kJointsRange{0.0, 10.0, false, "deg"};
};

// The most actions a scenario may hold: both robots acting every 1.2 s for the
// longest duration (600 s). Each action is checked, and each punch planned,
// when the scenario is validated.
inline constexpr std::size_t kMaxActions = 1000;

struct Scenario {
  std::filesystem::path file;
  std::string name;
  std::string description;
  double duration_s = 3.0;
  long long seed = 1;  // draws start_jitter's offsets; recorded in the report
  std::optional<StartJitter> start_jitter;  // none: the start is as written
  arena::PhysicsDef physics;
  arena::ServoDef servo;
  double distance_m = 0.32;
  RobotSpec robots[2];
  std::vector<Action> actions;
  OutputSpec output;
  // `referee:` given: a referee scores the run (docs/referee.md): its rounds,
  // clean hits, knockdowns and result go into the report's "match".
  std::optional<referee::RefereeRules> referee;
  // `fight:` given: autonomous boxers and a referee (referee holds its rules);
  // the run ends when the bout does.
  std::optional<FightSpec> fight;
  // Where each field was set in the file, by its path ("robots.distance_m",
  // "actions[2].punch"; "" the document): for errors found after reading.
  std::map<std::string, input::Location> locations;
};

// One action, given while a fight runs (Simulation::Command, the Python
// module): a mapping with the keys of an action in the file but at_s and
// robot ("{punch: {limb: RArm, planner: potential_field}}", or JSON), read
// and checked as the file's are; errors name the file "<command>" and the
// fields "command.punch.limb" and so on.
Action ParseCommand(const Scenario& scenario, int robot, double at_s, const std::string& yaml);

// `error` (from a library that knows fields, not files) placed in the
// scenario's file: at the first of its fields the file sets, else at the
// nearest enclosing field it sets, else at the file.
ScenarioError Locate(const Scenario& scenario, const input::InputError& error);

// How long a scenario may run, s.
inline constexpr input::Range kDurationRange{0.0, 600.0, true, "s"};
// Why `duration_s` cannot be a scenario's with this physics step (out of
// kDurationRange, or not one step long), or "".
std::string WhyNotDuration(double duration_s, double step_s);

// The names used in scenario files.
inline constexpr const char* kRobotNames[2] = {"red", "blue"};

// Reads and validates a scenario file: syntax, keys, types, ranges, names of
// limbs, targets, joints, poses, planners and cameras, action order, limits
// (kMaxActions, kMaxOutputBytes). Robot models are loaded to check joint
// names. Throws ScenarioError with the location; a broken URDF's message
// names the scenario's field, then the URDF's own place.
Scenario LoadScenario(const std::filesystem::path& file);

// Same, from text; `file` names it in messages and anchors relative paths.
Scenario ParseScenario(const std::string& yaml, const std::filesystem::path& file);

// A field of the scenario given on the command line (naobox run --set, --seed):
// put into the document before it is read, so that it is checked exactly as
// the file's own fields are; its errors are placed at `option` instead of a
// line of the file ("--set physics.step_s=abc: error: physics.step_s: ...").
struct ScenarioOverride {
  std::string option;             // as written: "--set physics.step_s=abc", "--seed 7"
  std::vector<std::string> path;  // mapping keys and list indices: {"actions", "0", "at_s"}
  std::string value;              // YAML: "0.0005", "false", "[1, 2]", "{pose: stand}"
};

// "PATH=VALUE" as --set takes it: PATH is keys joined by '.', a list's index
// as a key ("actions.0.at_s") or in brackets ("actions[0].at_s"); VALUE is
// YAML, possibly empty (null). Returns false with *why set when `text` is not
// of that form.
bool ParseOverride(const std::string& text, ScenarioOverride* out, std::string* why);

// LoadScenario and ParseScenario with `overrides` applied in order (a later
// one wins). Each walks its path from the document's top: a missing mapping
// key is added (so that an optional field can be set); a path through a
// value that is not a mapping or list, or an index past a list's end, is a
// ScenarioError at the option.
Scenario LoadScenarioWithOverrides(const std::filesystem::path& file,
                                   const std::vector<ScenarioOverride>& overrides);
Scenario ParseScenarioWithOverrides(const std::string& yaml, const std::filesystem::path& file,
                                    const std::vector<ScenarioOverride>& overrides);

// Where the bundled models and scenarios are (robots/nao/nao.urdf,
// scenarios/*.yaml, scenarios/table1/*.yaml): the first of
//   1. $NAOBOX_DATA_DIR, when set and not empty (taken as it is);
//   2. <this program's folder>/../share/naobox, the installed layout (the
//      program, or the shared object naobox is linked into, such as the
//      Python module);
//   3. for a program (or that shared object) inside the build tree, the
//      source folder;
//   4. <the install prefix naobox was built for>/share/naobox;
// 2-4 only when they hold robots/nao/nao.urdf. Found nowhere: 4's folder.
std::filesystem::path ProjectDir();

}  // namespace naobox::scenarios
