// naobox._naobox: the C++ side of the Python module (docs/python.md).
// Scenarios are read from YAML (files or text) and fights run in the arena;
// the Python package naobox wraps this in its public API. Actions are not
// bound field by field: fights are configured through the scenario YAML.
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "naobox/arena/arena.h"
#include "naobox/input/diagnostic.h"
#include "naobox/scenarios/scenario.h"
#include "naobox/scenarios/simulation.h"

namespace py = pybind11;
using namespace pybind11::literals;

namespace naobox::python {
namespace {

using scenarios::Scenario;
using scenarios::Simulation;
using scenarios::SimulationState;

// A snapshot, with the failure (if any) that had stopped the run then.
struct PyState {
  SimulationState state;
  std::string error;
};

// naobox.InputError, created at import (a ValueError).
PyObject* g_input_error = nullptr;

// Raises naobox.InputError with its attributes set.
void SetInputError(const input::InputError& e) {
  const input::Location& where = e.location();
  py::object type = py::reinterpret_borrow<py::object>(g_input_error);
  py::object error = type(std::string(e.what()));
  error.attr("file") = where.file.empty() ? py::object(py::none()) : py::object(py::str(where.file));
  error.attr("line") = where.line;
  error.attr("column") = where.column;
  error.attr("field") = e.field().empty() ? py::object(py::none()) : py::object(py::str(e.field()));
  error.attr("reason") = e.reason();
  PyErr_SetObject(g_input_error, error.ptr());
}

// The C++ exceptions as Python ones: bad input (input::InputError, which
// scenarios::ScenarioError, robots::ModelError and arena::ArenaError are) is
// naobox.InputError; a caller's misuse is ValueError; anything else RuntimeError.
void TranslateException(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const input::InputError& e) {
    SetInputError(e);
  }
  // Others reach pybind11's own translator: std::invalid_argument (a
  // caller's misuse, such as a state from another simulation) is
  // ValueError, the rest RuntimeError.
}

int RobotIndex(const py::object& robot) {
  if (py::isinstance<py::str>(robot)) {
    const std::string name = robot.cast<std::string>();
    for (int r = 0; r < 2; ++r) {
      if (name == scenarios::kRobotNames[r]) return r;
    }
    throw py::value_error("robot: '" + name + "' is not one of 'red', 'blue'");
  }
  if (py::isinstance<py::int_>(robot)) {
    const int r = robot.cast<int>();
    if (r == 0 || r == 1) return r;
    throw py::index_error("robot: " + std::to_string(r) + " is not 0 (red) or 1 (blue)");
  }
  throw py::type_error("robot: 0, 1, 'red' or 'blue'");
}

// A running fight, with the failure that stopped it (if any) kept for its report.
class PySimulation {
 public:
  explicit PySimulation(const Scenario& scenario) : sim_(std::make_unique<Simulation>(scenario)) {}

  // Up to `n` steps, never past the end; returns the steps taken. A physics
  // blow-up stops the run: it raises, and the report says "failed".
  long long StepN(long long n) {
    if (n < 0) throw py::value_error("step: n must be >= 0");
    long long taken = 0;
    {
      py::gil_scoped_release release;
      while (taken < n && error_.empty() && !sim_->done()) {
        const arena::StepStatus status = sim_->Step();
        ++taken;
        if (!status.ok) error_ = status.error;
      }
    }
    if (!error_.empty()) RaiseFailure();
    return taken;
  }

  // Steps until the time reaches t (within half a step) or the end.
  long long RunUntil(double t) {
    const double half_step = 0.5 * sim_->scenario().physics.step_s;
    long long taken = 0;
    {
      py::gil_scoped_release release;
      while (error_.empty() && !sim_->done() && sim_->arena().time_s() + half_step < t) {
        const arena::StepStatus status = sim_->Step();
        ++taken;
        if (!status.ok) error_ = status.error;
      }
    }
    if (!error_.empty()) RaiseFailure();
    return taken;
  }

  // To the end; a blow-up ends the run without raising (the report says it).
  bool RunToEnd() {
    py::gil_scoped_release release;
    if (!error_.empty()) return false;  // a failed run does not go on
    if (const arena::StepStatus status = sim_->RunToEnd(); !status.ok) error_ = status.error;
    return error_.empty();
  }

  double time() const { return sim_->arena().time_s(); }
  long long steps() const { return sim_->arena().steps(); }
  bool done() const { return sim_->done(); }
  std::optional<std::string> error() const {
    return error_.empty() ? std::nullopt : std::optional<std::string>(error_);
  }
  const Scenario& scenario() const { return sim_->scenario(); }

  py::dict RobotState(const py::object& robot) const {
    const int r = RobotIndex(robot);
    const arena::RobotState& s = sim_->arena().state(r);
    const arena::RobotStats& st = sim_->arena().stats(r);
    const Eigen::Quaterniond quat(s.X_WB.rotation());
    py::dict d;
    d["name"] = scenarios::kRobotNames[r];
    d["q"] = Eigen::VectorXd(s.q);
    d["qdot"] = Eigen::VectorXd(s.qdot);
    d["qdot_command"] = Eigen::VectorXd(s.qdot_command);
    d["tau_drive"] = Eigen::VectorXd(s.tau_drive);
    d["base_position"] = Eigen::Vector3d(s.X_WB.translation());
    d["base_rotation"] = Eigen::Matrix3d(s.X_WB.rotation());
    d["base_quaternion_wxyz"] = Eigen::Vector4d(quat.w(), quat.x(), quat.y(), quat.z());
    d["base_velocity"] = Eigen::Vector3d(s.v_WB);
    d["base_angular_velocity"] = Eigen::Vector3d(s.w_WB);
    Eigen::MatrixX3d links(static_cast<Eigen::Index>(s.kin.X_WL.size()), 3);
    for (size_t i = 0; i < s.kin.X_WL.size(); ++i) {
      links.row(static_cast<Eigen::Index>(i)) = s.kin.X_WL[i].translation().transpose();
    }
    d["link_positions"] = links;
    d["fell"] = st.fell;
    d["fell_at_s"] = st.fell_at_s ? py::object(py::float_(*st.fell_at_s)) : py::object(py::none());
    return d;
  }

  std::vector<std::string> JointNames(const py::object& robot) const {
    const robots::RobotModel& model = sim_->arena().model(RobotIndex(robot));
    std::vector<std::string> names;
    for (int d = 0; d < model.num_dofs(); ++d) names.push_back(model.dof_name(d));
    return names;
  }

  std::vector<std::string> LinkNames(const py::object& robot) const {
    const robots::RobotModel& model = sim_->arena().model(RobotIndex(robot));
    std::vector<std::string> names;
    for (const robots::Link& link : model.links()) names.push_back(link.name);
    return names;
  }

  // The contacts of the last step: robot-robot (and robot-prop), and with
  // floor=True those with the floor too.
  py::list Contacts(bool floor) const {
    const arena::Arena& a = sim_->arena();
    py::list out;
    auto add = [&](const arena::ContactPoint& c) {
      py::dict d;
      d["a"] = a.BodyName(c.a);
      d["b"] = a.BodyName(c.b);
      d["point"] = Eigen::Vector3d(c.p_W);
      d["normal"] = Eigen::Vector3d(c.n_W);
      d["distance_m"] = c.distance_m;
      d["normal_impulse_n_s"] = c.normal_impulse_n_s;
      d["impulse_on_a"] = Eigen::Vector3d(c.impulse_on_a_W);
      out.append(d);
    };
    for (const arena::ContactPoint& c : a.ledger().robot_contacts) add(c);
    if (floor) {
      for (const arena::ContactPoint& c : a.ledger().floor_contacts) add(c);
    }
    return out;
  }

  double StepContactImpulse() const { return sim_->arena().step_contact_impulse_n_s(); }

  // An action now, from its text (an action's mapping without at_s and robot).
  void Command(const py::object& robot, const std::string& action_yaml) {
    const int r = RobotIndex(robot);
    const scenarios::Action action = scenarios::ParseCommand(sim_->scenario(), r, sim_->arena().time_s(), action_yaml);
    py::gil_scoped_release release;  // a strike is planned here
    sim_->Command(action);
  }

  PyState Snapshot() {
    py::gil_scoped_release release;
    return PyState{sim_->Snapshot(), error_};
  }

  void Restore(const PyState& state) {
    {
      py::gil_scoped_release release;
      sim_->Restore(state.state);
    }
    error_ = state.error;
  }

  std::string ReportJson() const { return sim_->ReportJson(error_); }

 private:
  [[noreturn]] void RaiseFailure() const { throw std::runtime_error(error_); }

  std::unique_ptr<Simulation> sim_;
  std::string error_;
};

// A whole fight, as `naobox run --no-frames` would report it.
std::string RunJson(const Scenario& scenario) {
  std::unique_ptr<Simulation> sim;
  std::string error;
  {
    py::gil_scoped_release release;
    sim = std::make_unique<Simulation>(scenario);
    if (const arena::StepStatus status = sim->RunToEnd(); !status.ok) error = status.error;
  }
  return sim->ReportJson(error);
}

void SetDuration(Scenario& s, double duration_s) {
  if (const std::string why = scenarios::WhyNotDuration(duration_s, s.physics.step_s); !why.empty()) {
    throw input::InputError(input::Location{s.file.string(), 0, 0}, "duration_s", why);
  }
  s.duration_s = duration_s;
}

const char* ActionKind(const scenarios::Action& a) {
  switch (a.kind) {
    case scenarios::Action::Kind::kPose: return "pose";
    case scenarios::Action::Kind::kPunch: return "punch";
    case scenarios::Action::Kind::kStepStrike: return "step_strike";
    case scenarios::Action::Kind::kKick: return "kick";
    case scenarios::Action::Kind::kStep: return "step";
    case scenarios::Action::Kind::kMove: return "move";
    case scenarios::Action::Kind::kPush: return "push";
    case scenarios::Action::Kind::kGetUp: return "get_up";
  }
  return "?";
}

}  // namespace
}  // namespace naobox::python

PYBIND11_MODULE(_naobox, m) {
  using namespace naobox;
  using namespace naobox::python;
  m.doc() = "naobox's C++ core (use the package naobox, not this module)";

  g_input_error = PyErr_NewExceptionWithDoc(
      "naobox.InputError",
      "Bad input (a scenario, a URDF, a setup the physics cannot run).\n\n"
      "str() is the located message \"file:line:col: error: field: reason\";\n"
      "the attributes file, line, column (0 when unknown), field (None when\n"
      "none) and reason hold its parts.",
      PyExc_ValueError, nullptr);
  if (g_input_error == nullptr) throw py::error_already_set();
  m.attr("InputError") = py::handle(g_input_error);
  py::register_exception_translator(&TranslateException);

  m.def("project_dir", [] { return scenarios::ProjectDir(); },
        "Where the bundled models and scenarios live (the source tree this module was built from).");

  py::class_<scenarios::Scenario>(m, "Scenario",
                                  "A validated fight scenario (docs/scenarios.md). Make one with\n"
                                  "naobox.load(path) or naobox.parse(yaml_text).")
      .def_property_readonly("file", [](const Scenario& s) { return s.file.string(); },
                             "The file it was read from (or the name given to parse).")
      .def_property_readonly("name", [](const Scenario& s) { return s.name; })
      .def_property_readonly("description", [](const Scenario& s) { return s.description; })
      .def_property("duration_s", [](const Scenario& s) { return s.duration_s; }, &SetDuration,
                    "Simulated time, s. Settable, e.g. to shorten a run: (0, 600] s and at least\n"
                    "one physics step; actions at or after the new end never start.")
      .def_property_readonly("seed", [](const Scenario& s) { return s.seed; })
      .def_property_readonly("step_s", [](const Scenario& s) { return s.physics.step_s; },
                             "The physics step, s.")
      .def_property_readonly("distance_m", [](const Scenario& s) { return s.distance_m; },
                             "Torso-to-torso start distance, m.")
      .def_property_readonly(
          "robots",
          [](const Scenario& s) {
            py::dict d;
            for (int r = 0; r < 2; ++r) {
              d[scenarios::kRobotNames[r]] =
                  py::dict("urdf"_a = s.robots[r].urdf.string(), "pose"_a = s.robots[r].pose,
                           "joints_deg"_a = s.robots[r].joints_deg);
            }
            return d;
          },
          "Each robot's model (resolved path), start pose and start joint overrides.")
      .def_property_readonly(
          "actions",
          [](const Scenario& s) {
            py::list out;
            for (const scenarios::Action& a : s.actions) {
              out.append(py::dict("at_s"_a = a.at_s, "robot"_a = scenarios::kRobotNames[a.robot],
                                  "kind"_a = ActionKind(a)));
            }
            return out;
          },
          "A summary of the actions: when, who, what kind (configure them in the YAML).")
      .def("copy", [](const Scenario& s) { return Scenario(s); }, "An independent copy.")
      .def("__copy__", [](const Scenario& s) { return Scenario(s); })
      .def("__deepcopy__", [](const Scenario& s, py::dict) { return Scenario(s); })
      .def("__repr__", [](const Scenario& s) {
        return "<naobox.Scenario '" + s.name + "' " + std::to_string(s.duration_s) + " s, " +
               std::to_string(s.actions.size()) + " actions>";
      });

  m.def("load_scenario", &scenarios::LoadScenario, "path"_a, py::call_guard<py::gil_scoped_release>());
  m.def("parse_scenario", &scenarios::ParseScenario, "yaml"_a, "file"_a,
        py::call_guard<py::gil_scoped_release>());
  m.def("run_json", &RunJson, "scenario"_a,
        "Runs the scenario to its end; returns report.json's text (as `naobox run --no-frames`).");

  py::class_<PyState>(m, "SimulationState",
                      "A simulation's state as a value (Simulation.snapshot()); restore it\n"
                      "into the Simulation it was taken from. Immutable; restore it any number of times.")
      .def_property_readonly("time", [](const PyState& s) { return s.state.time_s(); }, "Simulated time, s.")
      .def_property_readonly("hash", [](const PyState& s) { return s.state.Hash(); },
                             "FNV-1a hash of what the next step reads (equal states, equal hashes).")
      .def("__repr__", [](const PyState& s) {
        return "<naobox.SimulationState t=" + std::to_string(s.state.time_s()) + " s>";
      });

  py::class_<PySimulation>(m, "Simulation")
      .def(py::init([](const Scenario& scenario) {
             py::gil_scoped_release release;
             return std::make_unique<PySimulation>(scenario);
           }),
           "scenario"_a)
      .def("step", &PySimulation::StepN, "n"_a = 1)
      .def("run_until", &PySimulation::RunUntil, "t"_a)
      .def("run_to_end", &PySimulation::RunToEnd)
      .def_property_readonly("time", &PySimulation::time)
      .def_property_readonly("steps", &PySimulation::steps)
      .def_property_readonly("done", &PySimulation::done)
      .def_property_readonly("error", &PySimulation::error)
      .def_property_readonly("scenario", &PySimulation::scenario, py::return_value_policy::copy)
      .def("robot_state", &PySimulation::RobotState, "robot"_a)
      .def("joint_names", &PySimulation::JointNames, "robot"_a)
      .def("link_names", &PySimulation::LinkNames, "robot"_a)
      .def("contacts", &PySimulation::Contacts, "floor"_a = false)
      .def_property_readonly("step_contact_impulse", &PySimulation::StepContactImpulse)
      .def("command", &PySimulation::Command, "robot"_a, "action"_a)
      .def("snapshot", &PySimulation::Snapshot)
      .def("restore", &PySimulation::Restore, "state"_a)
      .def("report_json", &PySimulation::ReportJson);
}
