// Every malformed scenario ends with one located message naming the field,
// exit status 2, and nothing written to the output folder.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "../label_name.h"
#include "../robots/bad_urdf_cases.h"
#include "naobox/input/diagnostic.h"
#include "naobox/scenarios/commands.h"
#include "naobox/scenarios/scenario.h"

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

struct BadScenario {
  const char* label;
  std::string yaml;
  int line;           // expected line of the error (0: not checked)
  const char* field;  // expected in the message
};

// A valid base the cases break in one place each.
constexpr const char* kBase = R"(name: base
duration_s: 1.0
robots:
  red: {pose: guard}
  blue: {pose: guard}
)";

// "actions: [first, rest, rest, ...]", `count` actions in all.
std::string ManyActions(int count, const std::string& first, const std::string& rest) {
  std::string yaml = "name: x\nduration_s: 60\nactions: [" + first;
  for (int i = 1; i < count; ++i) yaml += ", " + rest;
  return yaml + "]\n";
}

std::vector<BadScenario> Cases() {
  std::string thousand_and_one = "name: x\nduration_s: 60\nactions:\n";
  for (int i = 0; i < 1001; ++i) {
    thousand_and_one += "  - {at_s: " + std::to_string(i * 0.05) + ", robot: red, pose: guard}\n";
  }
  return {
      {"yaml syntax", "name: x\nrobots: {red: [\n", 3, "YAML syntax"},
      // Found by the scenario fuzzer: yaml-cpp quotes the bad byte, which broke the message in two.
      {"unknown escape of a control byte", "name: \"\\\x01\"\n", 1,
       "YAML syntax: unknown escape character: \\x01"},
      {"unknown escape of a newline", "name: x\ndescription: \"\\\r\"\n", 2,
       "YAML syntax: unknown escape character: \\x0d"},
      {"not a mapping", "- name: x\n", 1, "a scenario is a mapping"},
      {"missing name", "duration_s: 1.0\n", 1, "name: required"},
      {"name with a slash", "name: a/b\n", 1, "name: 'a/b' must be"},
      {"unknown key", "name: x\nduraton_s: 2\n", 2,
       "duraton_s: unknown key (did you mean 'duration_s'?)"},
      {"duplicate key", "name: x\nduration_s: 2\nduration_s: 3\n", 3, "duration_s: given twice"},
      {"duration not a number", "name: x\nduration_s: abc\n", 2, "duration_s: expected a number"},
      {"negative duration", "name: x\nduration_s: -1\n", 2, "duration_s: must be in (0, 600] s"},
      {"nan duration", "name: x\nduration_s: .nan\n", 2, "duration_s: must be a finite number"},
      {"infinite duration", "name: x\nduration_s: .inf\n", 2,
       "duration_s: must be a finite number"},
      {"duration as a list", "name: x\nduration_s: [1]\n", 2, "duration_s: expected a number"},
      {"fractional seed", "name: x\nseed: 1.5\n", 2, "seed: expected an integer"},
      {"start jitter as a number", "name: x\nstart_jitter: 0.01\n", 2, "start_jitter: expected a mapping"},
      {"unknown start jitter key", "name: x\nstart_jitter: {pose_deg: 1}\n", 2,
       "start_jitter.pose_deg: unknown key"},
      {"start jitter distance too large", "name: x\nstart_jitter:\n  distance_m: 0.06\n", 3,
       "start_jitter.distance_m: must be in [0, 0.05] m, got 0.06"},
      {"negative start jitter", "name: x\nstart_jitter: {joints_deg: -1}\n", 2,
       "start_jitter.joints_deg: must be in [0, 10] deg, got -1"},
      {"start jitter joints too large", "name: x\nstart_jitter: {joints_deg: 11}\n", 2,
       "start_jitter.joints_deg: must be in [0, 10] deg, got 11"},
      {"start jitter as text", "name: x\nstart_jitter: {distance_m: some}\n", 2,
       "start_jitter.distance_m: expected a number, got 'some'"},
      {"start jitter past the closest distance",
       "name: x\nrobots: {distance_m: 0.27}\nstart_jitter: {distance_m: 0.02}\n", 3,
       "start_jitter.distance_m: robots.distance_m +- start_jitter.distance_m (0.27 +- 0.02 m) must stay in "
       "[0.26, 5] m"},
      {"step too large", "name: x\nphysics: {step_s: 0.5}\n", 2, "physics.step_s: must be in"},
      {"unknown physics key", "name: x\nphysics:\n  stepsize: 0.001\n", 3,
       "physics.stepsize: unknown key"},
      {"zero solver iterations", "name: x\nphysics: {solver_iterations: 0}\n", 2,
       "physics.solver_iterations"},
      {"nan friction", "name: x\nphysics: {friction: .nan}\n", 2,
       "physics.friction: must be a finite"},
      {"tick not a multiple of the step", "name: x\nservo: {tick_s: 0.0205}\n", 2,
       "servo.tick_s: the servo tick (0.0205 s) must be a whole number of physics steps"},
      {"zero servo step", "name: x\nservo: {max_step_deg: 0}\n", 2,
       "servo.max_step_deg: must be in (0, 90]"},
      {"bool that is not", "name: x\nservo: {use_urdf_velocity_limits: maybe}\n", 2,
       "servo.use_urdf_velocity_limits: expected true or false"},
      {"robots too close", "name: x\nrobots: {distance_m: 0.1}\n", 2,
       "robots.distance_m: must be in [0.26, 5] m"},
      {"unknown robot", "name: x\nrobots:\n  green: {pose: guard}\n", 3,
       "robots.green: unknown key"},
      {"misspelt pose", "name: x\nrobots:\n  red: {pose: gaurd}\n", 3,
       "robots.red.pose: unknown pose 'gaurd' (did you mean 'guard'?)"},
      {"missing urdf", "name: x\nrobots:\n  blue: {urdf: no/such.urdf}\n", 3,
       "robots.blue.urdf: URDF file 'no/such.urdf' not found"},
      {"unknown joint", "name: x\nrobots:\n  red:\n    joints_deg: {LElbowRol: -10}\n", 4,
       "robots.red.joints_deg.LElbowRol: unknown joint 'LElbowRol' (did you mean 'LElbowRoll'?)"},
      {"joint outside its range", "name: x\nrobots:\n  red:\n    joints_deg: {LElbowRoll: 30}\n", 4,
       "robots.red.joints_deg.LElbowRoll: must be in"},
      {"actions not a list", "name: x\nactions: {at_s: 1}\n", 2, "actions: expected a list"},
      {"action without time", "name: x\nactions:\n  - {robot: red, pose: guard}\n", 3,
       "actions[0].at_s: required"},
      {"action past the end",
       "name: x\nduration_s: 1\nactions:\n  - {at_s: 1.5, robot: red, pose: guard}\n", 4,
       "actions[0].at_s: must be in [0, 1] s"},
      {"action at the end",
       "name: x\nduration_s: 1\nactions:\n  - {at_s: 1, robot: red, pose: guard}\n", 4,
       "actions[0].at_s: at 1 s is past the end"},
      {"actions out of order",
       "name: x\nactions:\n  - {at_s: 0.5, robot: red, pose: guard}\n  - {at_s: 0.2, robot: red, "
       "pose: stand}\n",
       4, "actions[1].at_s: actions must be in time order"},
      {"unknown robot in action", "name: x\nactions:\n  - {at_s: 0.1, robot: green, pose: guard}\n",
       3, "actions[0].robot: unknown robot 'green'"},
      {"action without a kind", "name: x\nactions:\n  - {at_s: 0.1, robot: red}\n", 3,
       "actions[0]: needs exactly one of"},
      {"action with two kinds",
       "name: x\nactions:\n  - {at_s: 0.1, robot: red, pose: guard, punch: {}}\n", 3,
       "actions[0]: needs exactly one of"},
      {"unknown action key", "name: x\nactions:\n  - {at_s: 0.1, robot: red, wave: {}}\n", 3,
       "actions[0].wave: unknown key"},
      {"misspelt limb",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    punch: {limb: LArmm}\n", 5,
       "actions[0].punch.limb: unknown limb 'LArmm' (did you mean 'LArm'?)"},
      {"unknown target",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    punch: {target: knee}\n", 5,
       "actions[0].punch.target: unknown target 'knee'"},
      {"unknown planner",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    punch: {planner: rrt}\n", 5,
       "actions[0].punch.planner: unknown planner 'rrt'"},
      {"unknown timing",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    punch: {timing: fast}\n", 5,
       "actions[0].punch.timing: unknown timing 'fast'"},
      {"unknown referee key", "name: x\nreferee: {round: 2}\n", 2, "referee.round: unknown key"},
      {"zero referee rounds", "name: x\nreferee: {rounds: 0}\n", 2, "referee.rounds: must be in [1, 15]"},
      {"rests filling the run", "name: x\nduration_s: 20\nreferee: {rounds: 3, rest_s: 10}\n", 3,
       "referee.round_s: left out, it fills duration_s"},
      {"a rest shorter than the count", "name: x\nreferee: {rounds: 2, rest_s: 1}\n", 2,
       "referee.rest_s: must be at least the count (10 s)"},
      {"a fight's rest shorter than the count", "name: x\nfight: {rounds: 2, rest_s: 0, red: swarmer}\n", 2,
       "fight.rest_s: must be at least the count (10 s)"},
      {"a zero clean impulse", "name: x\nreferee: {clean_impulse_n_s: 0}\n", 2,
       "referee.clean_impulse_n_s: must be in (0, 10] N s"},
      {"nan clean impulse", "name: x\nreferee: {clean_impulse_n_s: .nan}\n", 2,
       "referee.clean_impulse_n_s: must be a finite number"},
      {"unknown boxer style", "name: x\nfight: {red: slugger}\n", 2, "fight.red: unknown style 'slugger'"},
      {"fight without boxers", "name: x\nfight: {rounds: 1}\n", 2, "fight: needs a boxer"},
      {"fight and referee", "name: x\nreferee: {}\nfight: {red: swarmer}\n", 2,
       "referee: goes without fight"},
      {"boxer keeps an impossible distance", "name: x\nfight:\n  red: {style: swarmer, keep_min_m: 0.4}\n", 3,
       "fight.red.keep_min_m: must not exceed keep_max_m"},
      {"boxer aggression above one", "name: x\nfight:\n  red: {style: swarmer, aggression: 1.5}\n", 3,
       "fight.red.aggression: must be in [0, 1]"},
      {"boxer with an unknown kind", "name: x\nfight:\n  red: {style: swarmer, kinds: [jab, haymaker]}\n", 3,
       "fight.red.kinds[1]: unknown kind 'haymaker'"},
      {"actions for a boxer",
       "name: x\nfight: {red: swarmer}\nactions:\n  - {at_s: 0.1, robot: red, pose: guard}\n", 4,
       "actions[0].robot: red is fight.red's boxer"},
      {"a bout longer than a run", "name: x\nfight: {rounds: 15, round_s: 60, red: swarmer}\n", 2,
       "fight: the bout and a last count"},
      {"unknown punch kind",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    punch: {kind: haymaker}\n", 5,
       "actions[0].punch.kind: unknown kind 'haymaker'"},
      {"hook with the potential field",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    punch: {kind: hook, planner: potential_field}\n", 5,
       "actions[0].punch.planner: must be straight (or left out) for kind hook"},
      {"arc angle for a jab",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    punch: {kind: jab, arc_angle_deg: 20}\n", 5,
       "actions[0].punch.arc_angle_deg: shapes a hook or an uppercut only"},
      {"arc angle out of range",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    punch: {kind: uppercut, arc_angle_deg: 95}\n", 5,
       "actions[0].punch.arc_angle_deg: must be in (0, 90] deg"},
      {"adaptive step too long",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    punch: {adaptive_step_m: 0.1}\n", 5,
       "actions[0].punch.adaptive_step_m: must be in [0, 0.05] m"},
      {"adaptive step for a hook",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    punch: {kind: hook, adaptive_step_m: 0.004}\n", 5,
       "actions[0].punch.adaptive_step_m: adapts the IK steps of the straight and potential-field paths only"},
      {"time-optimal kick",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    kick: {timing: topp}\n", 5,
       "actions[0].kick.timing: unknown timing 'topp'"},
      {"unknown punch key",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    punch: {speed: 3}\n", 5,
       "actions[0].punch.speed: unknown key"},
      {"pose joint in an action",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: blue\n    joints_deg: {RShoulderPitch: 500}\n",
       5, "actions[0].joints_deg.RShoulderPitch: must be in"},
      {"step too long in a step_strike",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    step_strike: {step_m: 0.5}\n", 5,
       "actions[0].step_strike.step_m: must be in [0, 0.1] m"},
      {"kick with an arm",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    kick: {limb: RArm}\n", 5,
       "actions[0].kick.limb: unknown limb 'RArm'"},
      {"step not dividing the default tick", "name: x\nphysics: {step_s: 0.003}\n", 2,
       "physics.step_s: the servo tick (0.02 s) must be a whole number of physics steps "
       "(0.003 s)"},
      {"mimic joint set directly",
       "name: x\nrobots:\n  red:\n    joints_deg: {RHipYawPitch: -10}\n", 4,
       "robots.red.joints_deg.RHipYawPitch: follows LHipYawPitch"},
      {"joint given twice",
       "name: x\nactions:\n  - at_s: 0.1\n    robot: red\n    joints_deg: {HeadYaw: 10, HeadYaw: "
       "20}\n",
       5, "actions[0].joints_deg.HeadYaw: given twice"},
      {"unreachable punch",
       "name: x\nrobots: {distance_m: 2.0}\nactions:\n  - {at_s: 0.1, robot: red, punch: {}}\n", 4,
       "actions[0].punch: target head is"},
      {"zero fps", "name: x\noutput: {fps: 0}\n", 2, "output.fps: must be in [1, 240]"},
      {"unknown camera", "name: x\noutput: {camera: top}\n", 2,
       "output.camera: unknown camera 'top'"},
      {"tiny frames", "name: x\noutput: {width: 10}\n", 2, "output.width: must be in [16, 4096]"},
      {"frames as text", "name: x\noutput: {frames: yes please}\n", 2,
       "output.frames: expected true or false"},
      // Files that are not quite scenarios.
      {"empty file", "", 1, "a scenario is a mapping"},
      {"a plain word", "hello\n", 1, "a scenario is a mapping"},
      {"stray flow end", "name: x\nrobots: {red: }}\n", 2, "YAML syntax: illegal flow end"},
      {"tab indentation", "name: x\nrobots:\n\tred: {pose: guard}\n", 3, "YAML syntax"},
      {"nested 50000 deep",
       "name: x\ndescription: " + std::string(50000, '[') + std::string(50000, ']') + "\n", 2,
       "YAML syntax"},
      {"key not a plain name", "name: x\n[a]: 1\n", 2, "keys must be plain names"},
      // The name, which names a folder.
      {"name of 101 characters", "name: " + std::string(101, 'a') + "\n", 1,
       "name: is 101 characters long, more than 100"},
      {"name of 50000 characters", "name: " + std::string(50000, 'a') + "\n", 1,
       "name: is 50000 characters long"},
      {"name with a newline", "name: \"a\\nb\"\n", 1, "name: 'a\\x0ab' must be letters"},
      {"name starting with a dot", "name: .hidden\n", 1, "name: '.hidden' must be"},
      {"empty name", "name: \"\"\n", 1, "name: '' must be"},
      {"name as a list", "name: [a]\n", 1, "name: expected a string"},
      {"name .. (the parent folder)", "name: ..\n", 1, "name: '..' must be"},
      // Text that is not UTF-8 where it would reach report.json.
      {"raw byte 0xff in the name", "name: a\xff\n", 1,
       "name: not valid UTF-8 (byte 0xff at offset 1)"},
      {"surrogate escape in a URDF path", "name: x\nrobots:\n  red: {urdf: \"\\ud800.urdf\"}\n", 3,
       "YAML syntax: invalid unicode"},
      {"raw byte in a URDF path", "name: x\nrobots:\n  red: {urdf: \"a\xc3.urdf\"}\n", 3,
       "robots.red.urdf: not valid UTF-8"},
      {"raw byte in the description", "name: x\ndescription: caf\xe9\n", 2,
       "description: not valid UTF-8"},
      {"raw byte in a joint name",
       "name: x\nrobots:\n  red:\n    joints_deg: {\"Head\xffYaw\": 1}\n", 4,
       "robots.red.joints_deg.Head\\xffYaw: unknown joint 'Head\\xffYaw'"},
      // Durations and steps.
      {"duration of 1e-9 s", "name: x\nduration_s: 1e-9\n", 2,
       "duration_s: is shorter than one physics step (0.001 s)"},
      {"duration under a coarse step",
       "name: x\nduration_s: 0.004\nphysics: {step_s: 0.01}\nservo: {tick_s: 0.02}\n", 2,
       "duration_s: is shorter than one physics step (0.01 s)"},
      {"duration past 600 s", "name: x\nduration_s: 601\n", 2, "duration_s: must be in (0, 600] s"},
      {"duration as text", "name: x\nduration_s: \"3 s\"\n", 2,
       "duration_s: expected a number, got '3 s'"},
      {"seed negative", "name: x\nseed: -1\n", 2, "seed: must be in [0, 4294967295]"},
      {"seed past 2^32", "name: x\nseed: 4294967296\n", 2, "seed: must be in [0, 4294967295]"},
      {"seed past 2^64", "name: x\nseed: 99999999999999999999\n", 2, "seed: expected an integer"},
      {"step too small", "name: x\nphysics: {step_s: 1e-5}\n", 2,
       "physics.step_s: must be in [0.0001, 0.01] s"},
      {"fractional solver iterations", "name: x\nphysics: {solver_iterations: 10.5}\n", 2,
       "physics.solver_iterations: expected an integer"},
      {"negative gravity", "name: x\nphysics: {gravity_m_s2: -9.81}\n", 2,
       "physics.gravity_m_s2: must be in [0, 30]"},
      {"restitution above 1", "name: x\nphysics: {restitution: 1.5}\n", 2,
       "physics.restitution: must be in [0, 1]"},
      {"zero link speed bound", "name: x\nphysics: {max_link_speed_m_s: 0}\n", 2,
       "physics.max_link_speed_m_s: must be in (0, 1000]"},
      {"joint speed bound as a list", "name: x\nphysics: {max_joint_speed_rad_s: [60]}\n", 2,
       "physics.max_joint_speed_rad_s: expected a number"},
      {"physics as a list", "name: x\nphysics: [0.001]\n", 2, "physics: expected a mapping"},
      {"tick too long", "name: x\nservo: {tick_s: 0.2}\n", 2,
       "servo.tick_s: must be in [0.001, 0.1] s"},
      {"offset past the joint's limit", "name: x\nrobots:\n  red: {pose: guard, joints_offset_deg: {RElbowRoll: 200}}\n", 3,
       "robots.red.joints_offset_deg.RElbowRoll: guard's "},
      {"offset and angle for one joint",
       "name: x\nrobots:\n  red: {joints_deg: {RElbowRoll: 30}, joints_offset_deg: {RElbowRoll: 5}}\n", 3,
       "robots.red.joints_offset_deg.RElbowRoll: is in joints_deg too"},
      {"offsets as a list", "name: x\nrobots:\n  red: {joints_deg: {RElbowRoll: 30}, joints_offset_deg: [5]}\n", 3,
       "robots.red.joints_offset_deg: expected a mapping of joint name"},
      {"offset without a pose", "name: x\nactions:\n  - {at_s: 0.1, robot: red, joints_offset_deg: {RElbowRoll: 5}}\n",
       3, "actions[0].joints_offset_deg: needs a pose"},
      {"negative effort scale", "name: x\nservo: {effort_scale: -1}\n", 2,
       "servo.effort_scale: must be in [0, 10]"},
      {"zero tracking time constant", "name: x\nservo: {tracking_time_constant_s: 0}\n", 2,
       "servo.tracking_time_constant_s: must be in [0.001, 1] s"},
      {"unknown servo key", "name: x\nservo: {gain: 3}\n", 2, "servo.gain: unknown key"},
      // Robots.
      {"robots as a list", "name: x\nrobots: [red, blue]\n", 2, "robots: expected a mapping"},
      {"robot as a word", "name: x\nrobots: {red: guard}\n", 2, "robots.red: expected a mapping"},
      {"robots too far apart", "name: x\nrobots: {distance_m: 6}\n", 2,
       "robots.distance_m: must be in [0.26, 5] m"},
      {"urdf as a list", "name: x\nrobots:\n  red: {urdf: [a.urdf]}\n", 3,
       "robots.red.urdf: expected a string"},
      {"urdf is a folder", "name: x\nrobots:\n  red: {urdf: /tmp}\n", 3,
       "robots.red.urdf: the model cannot be used: /tmp: URDF file: is a folder, not a file"},
      {"urdf is /dev/zero", "name: x\nrobots:\n  blue: {urdf: /dev/zero}\n", 3,
       "robots.blue.urdf: the model cannot be used: /dev/zero: URDF file: is not a regular file"},
      {"joints_deg as a number", "name: x\nrobots:\n  red: {joints_deg: 10}\n", 3,
       "robots.red.joints_deg: expected a mapping"},
      {"joint angle as text", "name: x\nrobots:\n  red:\n    joints_deg: {HeadYaw: left}\n", 4,
       "robots.red.joints_deg.HeadYaw: expected a number, got 'left'"},
      {"joint angle NaN", "name: x\nrobots:\n  red:\n    joints_deg: {HeadYaw: .nan}\n", 4,
       "robots.red.joints_deg.HeadYaw: must be a finite number"},
      {"unknown robot key", "name: x\nrobots:\n  red: {colour: red}\n", 3,
       "robots.red.colour: unknown key"},
      // Actions.
      {"action as a number", "name: x\nactions: [1]\n", 2, "actions[0]: expected a mapping"},
      {"at_s as text", "name: x\nactions:\n  - {at_s: soon, robot: red, pose: guard}\n", 3,
       "actions[0].at_s: expected a number, got 'soon'"},
      {"negative at_s", "name: x\nactions:\n  - {at_s: -0.1, robot: red, pose: guard}\n", 3,
       "actions[0].at_s: must be in [0, 3] s"},
      {"robot missing", "name: x\nactions:\n  - {at_s: 0.1, pose: guard}\n", 3,
       "actions[0].robot: required"},
      {"two actions of one robot at once",
       "name: x\nactions:\n  - {at_s: 0.5, robot: red, pose: stand}\n  - {at_s: 0.5, robot: red, "
       "pose: guard}\n",
       4, "actions[1].at_s: red already has an action at this time (actions[0])"},
      {"two actions of one robot in one step",
       "name: x\nactions:\n  - {at_s: 0.5, robot: blue, pose: stand}\n  - {at_s: 0.5004, robot: "
       "blue, pose: guard}\n",
       4, "actions[1].at_s: blue already has an action at this time"},
      {"joints_deg beside a punch",
       "name: x\nactions:\n  - {at_s: 0.1, robot: red, punch: {}, joints_deg: {HeadYaw: 1}}\n", 3,
       "actions[0].joints_deg: goes with a pose action only"},
      {"punch as a word", "name: x\nactions:\n  - {at_s: 0.1, robot: red, punch: straight}\n", 3,
       "actions[0].punch: expected a mapping"},
      {"unknown lead",
       "name: x\nactions:\n  - {at_s: 0.1, robot: red, step_strike: {lead: left}}\n", 3,
       "actions[0].step_strike.lead: unknown lead 'left'"},
      {"negative step",
       "name: x\nactions:\n  - {at_s: 0.1, robot: red, step_strike: {step_m: -0.01}}\n", 3,
       "actions[0].step_strike.step_m: must be in [0, 0.1] m"},
      {"kick at an unknown target",
       "name: x\nactions:\n  - {at_s: 0.1, robot: red, kick: {target: knee}}\n", 3,
       "actions[0].kick.target: unknown target 'knee'"},
      {"low kick misspelt",
       "name: x\nactions:\n  - {at_s: 0.1, robot: red, kick: {target: thigt}}\n", 3,
       "actions[0].kick.target: unknown target 'thigt' (did you mean 'thigh'?)"},
      {"punch at the thigh (a kick's target only)",
       "name: x\nactions:\n  - {at_s: 0.1, robot: red, punch: {target: thigh}}\n", 3,
       "actions[0].punch.target: unknown target 'thigh'"},
      {"kick with an unknown timing",
       "name: x\nactions:\n  - {at_s: 0.1, robot: red, kick: {timing: slow}}\n", 3,
       "actions[0].kick.timing: unknown timing 'slow'"},
      {"unknown pose in an action",
       "name: x\nactions:\n  - {at_s: 0.1, robot: red, pose: crouch}\n", 3,
       "actions[0].pose: unknown pose 'crouch'"},
      {"1001 actions", thousand_and_one, 4, "actions: 1001 actions, more than the limit of 1000"},
      {"1001 aliased actions", ManyActions(1001, "&p {at_s: 0.1, robot: red, pose: guard}", "*p"),
       3, "actions: 1001 actions, more than the limit of 1000"},
      {"aliased actions at one time",
       ManyActions(2, "&p {at_s: 0.1, robot: red, pose: guard}", "*p"), 3,
       "actions[1].at_s: red already has an action at this time"},
      // Output.
      {"negative fps", "name: x\noutput: {fps: -1000000}\n", 2, "output.fps: must be in [1, 240]"},
      {"fps as text", "name: x\noutput: {fps: fast}\n", 2,
       "output.fps: expected an integer, got 'fast'"},
      {"width too large", "name: x\noutput: {width: 100000}\n", 2,
       "output.width: must be in [16, 4096]"},
      {"height too small", "name: x\noutput: {height: 8}\n", 2,
       "output.height: must be in [16, 4096]"},
      {"timeseries as text", "name: x\noutput: {timeseries: sometimes}\n", 2,
       "output.timeseries: expected true, false, summary or full"},
      {"camera as a list", "name: x\noutput: {camera: [side]}\n", 2,
       "output.camera: expected a string"},
      {"unknown output key", "name: x\noutput: {format: mp4}\n", 2, "output.format: unknown key"},
      {"output of 130 GB",
       "name: x\nduration_s: 600\noutput: {fps: 240, width: 4096, height: 4096}\n", 3,
       "output: the run would write about"},
      {"output as a word", "name: x\noutput: none\n", 2, "output: expected a mapping"},
  };
}

// gtest prints the parameter in test names and failures: show the label.
void PrintTo(const BadScenario& c, std::ostream* os) { *os << c.label; }

// Each test in a fresh temporary folder.
class TempFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("naobox_bad_" + std::to_string(::getpid()) + "_" +
                                        std::to_string(counter_++));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  static int counter_;
};
int TempFolderTest::counter_ = 0;

class BadScenarioTest : public TempFolderTest, public ::testing::WithParamInterface<BadScenario> {};

TEST_P(BadScenarioTest, ExitsTwoWithALocatedMessageAndWritesNothing) {
  const BadScenario& c = GetParam();
  const fs::path file = dir_ / "case.yaml";
  std::ofstream(file) << c.yaml;
  const fs::path out = dir_ / "out";
  std::ostringstream stdout_text, stderr_text;
  RunCommandOptions options;
  options.scenario_path = file.string();
  options.out_dir = out.string();
  options.no_frames = true;
  const int status = RunRunCommand(options, stdout_text, stderr_text);
  const std::string message = stderr_text.str();
  EXPECT_EQ(status, kExitBadInput) << c.label << ": " << message;
  const std::string where = file.string() + ":" + std::to_string(c.line) + ":";
  EXPECT_EQ(message.rfind(where, 0), 0u) << c.label << ": expected it to start with " << where << "\n" << message;
  EXPECT_NE(message.find(c.field), std::string::npos) << c.label << ": expected '" << c.field << "' in\n" << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << c.label << ": one message\n" << message;
  EXPECT_FALSE(fs::exists(out)) << c.label << ": the output folder was created";

  // validate reports the same.
  std::ostringstream v_out, v_err;
  EXPECT_EQ(RunValidateCommand({{file.string()}, false}, v_out, v_err), kExitBadInput) << c.label;
  EXPECT_EQ(v_err.str(), message) << c.label;
}

INSTANTIATE_TEST_SUITE_P(All, BadScenarioTest, ::testing::ValuesIn(Cases()),
                         naobox::testing::LabelName());

class BadInputTest : public TempFolderTest {};

TEST_F(BadInputTest, MissingScenarioFile) {
  std::ostringstream o, e;
  RunCommandOptions options;
  options.scenario_path = (dir_ / "nope.yaml").string();
  EXPECT_EQ(RunRunCommand(options, o, e), kExitBadInput);
  EXPECT_NE(e.str().find("nope.yaml: error: scenario file: not found"), std::string::npos)
      << e.str();
}

TEST_F(BadInputTest, MalformedUrdfNamesTheUrdf) {
  std::ofstream(dir_ / "broken.urdf") << "<robot name='x'><link name='a'>\n</robot>";
  std::ofstream(dir_ / "case.yaml") << "name: x\nrobots:\n  red: {urdf: broken.urdf}\n";
  std::ostringstream o, e;
  RunCommandOptions options;
  options.scenario_path = (dir_ / "case.yaml").string();
  options.out_dir = (dir_ / "out").string();
  EXPECT_EQ(RunRunCommand(options, o, e), kExitBadInput);
  EXPECT_NE(e.str().find("broken.urdf:"), std::string::npos) << e.str();
  EXPECT_NE(e.str().find("malformed XML"), std::string::npos) << e.str();
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(BadInputTest, OverlappingStartPosesAreBadInput) {
  // Arms straight forward at the closest distance allowed: the fists overlap.
  std::ofstream(dir_ / "case.yaml") << "name: x\nrobots:\n  distance_m: 0.3\n  red: {pose: zero}\n  blue: {pose: zero}\n";
  std::ostringstream o, e;
  RunCommandOptions options;
  options.scenario_path = (dir_ / "case.yaml").string();
  options.out_dir = (dir_ / "out").string();
  EXPECT_EQ(RunRunCommand(options, o, e), kExitBadInput);
  // The arena knows the fields to blame; the message places them in the file.
  EXPECT_NE(e.str().find("case.yaml:3:15: error: robots.distance_m: the robots overlap at the start"),
            std::string::npos)
      << e.str();
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(BadInputTest, ValidateChecksEveryFileAndExitsWithTheWorst) {
  std::ofstream(dir_ / "good.yaml") << "name: good\n";
  std::ofstream(dir_ / "bad.yaml") << "name: bad\nduraton_s: 1\n";
  const std::string good = (dir_ / "good.yaml").string(), bad = (dir_ / "bad.yaml").string();
  std::ostringstream o, e;
  EXPECT_EQ(RunValidateCommand({{bad, good}, false}, o, e), kExitBadInput);
  EXPECT_EQ(o.str(), good + ": ok: 'good', 3 s, 0 actions\n");
  EXPECT_EQ(e.str().rfind(bad + ":2:1: error: duraton_s: unknown key (did you mean 'duration_s'?)", 0), 0u) << e.str();
}

TEST(CommandLineHelp, HelpNamesTheCommandsOptions) {
  const char* argv[] = {"naobox", "help", "run"};
  std::ostringstream o, e;
  EXPECT_EQ(RunCommandLine(3, argv, o, e), kExitOk) << e.str();
  EXPECT_NE(o.str().find("Usage: naobox run [OPTIONS] SCENARIO"), std::string::npos) << o.str();
  EXPECT_NE(o.str().find("--camera"), std::string::npos);
}

TEST_F(BadInputTest, AnArenaErrorIsPlacedAtTheFirstFieldTheFileSets) {
  // The distance is the default: the start pose the file sets is to blame.
  std::ofstream(dir_ / "case.yaml") << "name: x\nrobots:\n  red: {pose: zero}\n";
  const Scenario scenario = LoadScenario(dir_ / "case.yaml");
  const std::string file = (dir_ / "case.yaml").string();
  const input::InputError overlap(std::vector<std::string>{"robots.distance_m", "robots.red.pose"}, "overlap");
  EXPECT_EQ(std::string(Locate(scenario, overlap).what()), file + ":3:15: error: robots.red.pose: overlap");
  // Nothing of it set: the nearest enclosing mapping the file has, else the file.
  const input::InputError tick("robots.blue.pose", "why");
  EXPECT_EQ(std::string(Locate(scenario, tick).what()), file + ":3:3: error: robots.blue.pose: why");
  const input::InputError servo("servo.tick_s", "why");
  EXPECT_EQ(std::string(Locate(scenario, servo).what()), file + ":1:1: error: servo.tick_s: why");
  // Already located: unchanged.
  const input::InputError located(input::Location{"a.urdf", 4, 2}, "joint", "why");
  EXPECT_EQ(std::string(Locate(scenario, located).what()), "a.urdf:4:2: error: joint: why");
}

TEST_F(BadInputTest, UnwritableOutputFolderFailsBeforeTheRun) {
  std::ofstream(dir_ / "case.yaml") << kBase;
  std::ofstream(dir_ / "file") << "a file where a folder should be";
  std::ostringstream o, e;
  RunCommandOptions options;
  options.scenario_path = (dir_ / "case.yaml").string();
  options.out_dir = (dir_ / "file" / "out").string();
  EXPECT_EQ(RunRunCommand(options, o, e), kExitBadInput);
  EXPECT_NE(e.str().find("naobox run: error: --out: " + options.out_dir + ": cannot be created"),
            std::string::npos)
      << e.str();
}

TEST_F(BadInputTest, BadCommandLineValues) {
  std::ofstream(dir_ / "case.yaml") << kBase;
  for (auto [field, value] : std::vector<std::pair<std::string, std::string>>{
           {"--size", "640by480"}, {"--camera", "top"}, {"--fps", "0"}}) {
    RunCommandOptions options;
    options.scenario_path = (dir_ / "case.yaml").string();
    options.out_dir = (dir_ / "out").string();
    if (field == "--size") options.size = value;
    if (field == "--camera") options.camera = value;
    if (field == "--fps") options.fps = 0;
    std::ostringstream o, e;
    EXPECT_EQ(RunRunCommand(options, o, e), kExitBadInput) << field;
    EXPECT_NE(e.str().find(field), std::string::npos) << e.str();
    EXPECT_FALSE(fs::exists(dir_ / "out")) << field;
  }
}

// Every broken URDF of the robot model tests, reached through a scenario:
// the scenario's place and field first, then the URDF's own place. And the
// same file given to `naobox model`.
class BadUrdfThroughScenario : public TempFolderTest,
                               public ::testing::WithParamInterface<robots::testing::BadUrdfCase> {
};

TEST_P(BadUrdfThroughScenario, NamesBothPlacesAndWritesNothing) {
  const robots::testing::BadUrdfCase& c = GetParam();
  const fs::path urdf = dir_ / "robot.urdf";
  std::ofstream(urdf, std::ios::binary) << c.xml;
  const fs::path file = dir_ / "case.yaml";
  std::ofstream(file) << "name: x\nrobots:\n  red: {urdf: robot.urdf}\n";
  RunCommandOptions options;
  options.scenario_path = file.string();
  options.out_dir = (dir_ / "out").string();
  std::ostringstream o, e;
  EXPECT_EQ(RunRunCommand(options, o, e), kExitBadInput) << c.label;
  const std::string message = e.str();
  const std::string prefix =
      file.string() + ":3:15: error: robots.red.urdf: the model cannot be used: " + urdf.string() +
      (c.located ? ":" : ": ");
  EXPECT_EQ(message.rfind(prefix, 0), 0u) << c.label << ": expected the start\n"
                                          << prefix << "\n"
                                          << message;
  const std::string rest = message.substr(std::min(prefix.size(), message.size()));
  const std::string expected = std::string(c.located ? R"(^\d+:\d+: )" : "^") + c.reason;
  EXPECT_TRUE(std::regex_search(rest, std::regex(expected))) << c.label << ": " << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  EXPECT_FALSE(fs::exists(dir_ / "out")) << c.label;

  std::ostringstream model_out, model_err;
  EXPECT_EQ(RunModelCommand({urdf.string(), true}, model_out, model_err), kExitBadInput) << c.label;
  EXPECT_EQ(model_out.str(), "") << c.label;
  EXPECT_EQ(model_err.str().rfind(urdf.string() + (c.located ? ":" : ": error: "), 0), 0u)
      << model_err.str();
}

INSTANTIATE_TEST_SUITE_P(All, BadUrdfThroughScenario,
                         ::testing::ValuesIn(robots::testing::BadUrdfCases()),
                         naobox::testing::LabelName());

// Command lines that are bad input: exit 2, one line naming the option, and
// no output folder. {"run", "SCENARIO", ...}: SCENARIO stands for a valid file.
struct BadCommandLine {
  const char* label;
  std::vector<std::string> args;
  const char* message;  // the message's start
};

void PrintTo(const BadCommandLine& c, std::ostream* os) { *os << c.label; }

std::vector<BadCommandLine> BadCommandLines() {
  return {
      {"fps 0", {"run", "SCENARIO", "--fps", "0"}, "naobox run: error: --fps: must be in [1, 240]"},
      {"fps -1000000",
       {"run", "SCENARIO", "--fps", "-1000000"},
       "naobox run: error: --fps: must be in [1, 240]"},
      {"fps 241",
       {"run", "SCENARIO", "--fps", "241"},
       "naobox run: error: --fps: must be in [1, 240]"},
      {"fps as text",
       {"run", "SCENARIO", "--fps", "fast"},
       "naobox: error: command line: Could not convert: --fps = fast"},
      {"size with by",
       {"run", "SCENARIO", "--size", "640by480"},
       "naobox run: error: --size: expected WIDTHxHEIGHT"},
      {"size without height",
       {"run", "SCENARIO", "--size", "640x"},
       "naobox run: error: --size: expected WIDTHxHEIGHT"},
      {"size of 6 digits",
       {"run", "SCENARIO", "--size", "100000x480"},
       "naobox run: error: --size: expected WIDTHxHEIGHT"},
      {"size 0x480",
       {"run", "SCENARIO", "--size", "0x480"},
       "naobox run: error: --size: width and height must be in [16, 4096]"},
      {"size negative",
       {"run", "SCENARIO", "--size", "-640x480"},
       "naobox run: error: --size: width and height must be in"},
      {"size of 4097",
       {"run", "SCENARIO", "--size", "4097x480"},
       "naobox run: error: --size: width and height must be in"},
      {"unknown camera",
       {"run", "SCENARIO", "--camera", "top"},
       "naobox run: error: --camera: unknown camera 'top'"},
      {"camera with a newline",
       {"run", "SCENARIO", "--camera", "a\nb"},
       "naobox run: error: --camera: unknown camera 'a\\x0ab'"},
      {"video without frames",
       {"run", "SCENARIO", "--video", "--no-frames"},
       "naobox run: error: --video: needs frames"},
      {"output too large",
       {"run", "LONG", "--size", "4096x4096", "--fps", "240"},
       "naobox run: error: --fps, --size: the run would write about"},
      {"unknown option",
       {"run", "SCENARIO", "--bogus"},
       "naobox: error: command line: The following argument was not expected: --bogus"},
      {"no scenario", {"run"}, "naobox: error: command line: SCENARIO is required"},
      {"unknown command", {"spar", "SCENARIO"}, "naobox: error: unknown command 'spar' (commands: model, bound, run"},
      {"misspelt command", {"runn", "SCENARIO"}, "naobox: error: unknown command 'runn' (did you mean 'run'?)"},
      {"help for an unknown command", {"help", "rnu"}, "naobox: error: unknown command 'rnu' (did you mean 'run'?)"},
      {"no command", {}, "naobox: error: command line: A subcommand is required"},
      {"scenario is a folder",
       {"run", "/tmp"},
       "/tmp: error: scenario file: is a folder, not a file"},
      {"scenario is /dev/zero",
       {"validate", "/dev/zero"},
       "/dev/zero: error: scenario file: is not a regular file"},
      {"model of a folder", {"model", "/tmp"}, "/tmp: error: URDF file: is a folder, not a file"},
      {"model of a missing file",
       {"model", "/no/such.urdf"},
       "/no/such.urdf: error: URDF file: not found"},
      {"model --json of a path that is not UTF-8",
       {"model", "/tmp/\xff.urdf", "--json"},
       "naobox model: error: URDF: the path is not valid UTF-8"},
      {"model without a file",
       {"model", "--json"},
       "naobox: error: command line: URDF is required"},
      {"out is a file", {"run", "SCENARIO", "--out", "FILE"}, "naobox run: error: --out: "},
      // --set and --seed: a malformed option is the command line's; a bad
      // value the scenario's, placed at the option (set_option_test.cc has more).
      {"set without =", {"run", "SCENARIO", "--set", "duration_s"},
       "naobox run: error: --set: expected PATH=VALUE (e.g. --set physics.step_s=0.0005), got 'duration_s'"},
      {"set without a path", {"validate", "SCENARIO", "--set", "=2"},
       "naobox validate: error: --set: expected PATH=VALUE"},
      {"set with an empty key", {"run", "SCENARIO", "--set", "physics..step_s=0.001"},
       "naobox run: error: --set: PATH 'physics..step_s' must be keys joined by '.'"},
      {"set of a bad number", {"run", "SCENARIO", "--set", "physics.step_s=abc"},
       "--set physics.step_s=abc: error: physics.step_s: expected a number, got 'abc'"},
      {"set through a value", {"run", "SCENARIO", "--set", "duration_s.x=1"},
       "--set duration_s.x=1: error: duration_s: holds a value, not a mapping or list"},
      {"seed as text", {"run", "SCENARIO", "--seed", "lucky"},
       "naobox run: error: --seed: expected a decimal integer, got 'lucky'"},
      // Decimal only: as YAML 0x10 would be 16 (and 010 octal 8).
      {"seed in hex", {"validate", "SCENARIO", "--seed", "0x10"},
       "naobox validate: error: --seed: expected a decimal integer, got '0x10'"},
      {"seed past 2^32", {"validate", "SCENARIO", "--seed", "4294967296"},
       "--seed 4294967296: error: seed: must be in [0, 4294967295], got 4294967296"},
  };
}

class BadCommandLineTest : public TempFolderTest,
                           public ::testing::WithParamInterface<BadCommandLine> {};

TEST_P(BadCommandLineTest, ExitsTwoWithOneLineNamingTheOptionAndWritesNothing) {
  const BadCommandLine& c = GetParam();
  std::ofstream(dir_ / "case.yaml") << kBase;
  std::ofstream(dir_ / "long.yaml") << "name: long\nduration_s: 600\n";
  std::ofstream(dir_ / "file") << "a file where the output folder should be";
  std::vector<std::string> args{"naobox"};
  for (const std::string& a : c.args) {
    args.push_back(a == "SCENARIO" ? (dir_ / "case.yaml").string()
                   : a == "LONG"   ? (dir_ / "long.yaml").string()
                   : a == "FILE"   ? (dir_ / "file").string()
                                   : a);
  }
  const bool runs = !c.args.empty() && c.args[0] == "run";
  if (runs && std::find(c.args.begin(), c.args.end(), "--out") == c.args.end()) {
    args.push_back("--out");
    args.push_back((dir_ / "out").string());
  }
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  EXPECT_EQ(RunCommandLine(static_cast<int>(argv.size()), argv.data(), out, err), kExitBadInput)
      << c.label;
  const std::string message = err.str();
  EXPECT_EQ(message.rfind(c.message, 0), 0u) << c.label << ": expected the start\n"
                                             << c.message << "\n"
                                             << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << c.label << ": " << message;
  EXPECT_EQ(out.str(), "") << c.label;
  EXPECT_FALSE(fs::exists(dir_ / "out")) << c.label << ": the output folder was created";
}

INSTANTIATE_TEST_SUITE_P(All, BadCommandLineTest, ::testing::ValuesIn(BadCommandLines()),
                         naobox::testing::LabelName());

// Files that are not what they claim, given as the scenario.
TEST_F(BadInputTest, ScenarioFilesThatAreNotFiles) {
  const fs::path fifo = dir_ / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const fs::path big = dir_ / "big.yaml";
  std::ofstream(big) << "name: x\ndescription: \"" << std::string(2 << 20, 'a') << "\"\n";
  for (const auto& [path, reason] : std::vector<std::pair<fs::path, std::string>>{
           {fifo, "is not a regular file (a device, FIFO or socket)"},
           {big, "is larger than the limit of 1048576 bytes"},
           {dir_, "is a folder, not a file"}}) {
    std::ostringstream o, e;
    EXPECT_EQ(RunValidateCommand({{path.string()}, false}, o, e), kExitBadInput) << path;
    EXPECT_EQ(e.str(), path.string() + ": error: scenario file: " + reason + "\n");
  }
}

// Each input a fuzzer found (tests/fuzz/regressions/<target>/), run as its
// target runs it: one located line, or success; never anything else.
TEST(FuzzRegressions, EveryFindingGivesOneLocatedMessage) {
  const fs::path root = fs::path(NAOBOX_SOURCE_DIR) / "tests/fuzz/regressions";
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string target = entry.path().parent_path().filename().string();
    const std::string path = entry.path().string();
    std::ostringstream out, err;
    int status = kExitOk;
    if (target == "scenario") {
      status = RunValidateCommand({{path}, true}, out, err);
    } else if (target == "urdf") {
      status = RunModelCommand({path, true}, out, err);
    } else {
      ADD_FAILURE() << "unknown fuzz target folder " << target;
      continue;
    }
    ++checked;
    EXPECT_TRUE(status == kExitOk || status == kExitBadInput) << path << ": " << status;
    if (status == kExitBadInput) {
      const std::string message = err.str();
      EXPECT_EQ(message.rfind(path + ":", 0), 0u) << message;
      EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
    }
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace naobox::scenarios
