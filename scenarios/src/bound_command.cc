// naobox bound: the limb-momentum bound under the joint-speed limits,
// maximised over the limb's configurations (planner/momentum_bound.h).
#include <cmath>
#include <iomanip>
#include <numbers>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "naobox/arena/servo.h"
#include "naobox/input/diagnostic.h"
#include "naobox/input/utf8.h"
#include "naobox/planner/momentum_bound.h"
#include "naobox/robots/kinematics.h"
#include "naobox/robots/poses.h"
#include "naobox/robots/robot_model.h"
#include "naobox/scenarios/commands.h"

namespace naobox::scenarios {
namespace {

double Deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// "x", "-y", ... or "a,b,c" (any non-zero vector, normalised).
bool ParseDirection(const std::string& text, Eigen::Vector3d* d) {
  const std::string axes = "xyz";
  const bool negative = !text.empty() && text[0] == '-';
  const std::string axis = negative ? text.substr(1) : (!text.empty() && text[0] == '+' ? text.substr(1) : text);
  if (axis.size() == 1 && axes.find(axis[0]) != std::string::npos) {
    *d = Eigen::Vector3d::Zero();
    (*d)[static_cast<Eigen::Index>(axes.find(axis[0]))] = negative ? -1.0 : 1.0;
    return true;
  }
  std::istringstream in(text);
  char comma1 = 0, comma2 = 0;
  double x = 0, y = 0, z = 0;
  if (!(in >> x >> comma1 >> y >> comma2 >> z) || comma1 != ',' || comma2 != ',' || !(in >> std::ws).eof()) return false;
  *d = Eigen::Vector3d(x, y, z);
  return d->allFinite() && d->norm() > 0.0;
}

}  // namespace

int RunBoundCommand(const BoundCommandOptions& options, std::ostream& out, std::ostream& err) {
  const std::string prefix = "naobox bound: error: ";
  if (const auto bad = input::FindInvalidUtf8(options.urdf_path); bad && options.json) {
    err << prefix << "URDF: the path is " << input::InvalidUtf8Reason(options.urdf_path, *bad)
        << "; --json needs a UTF-8 path\n";
    return kExitBadInput;
  }
  robots::LimbId limb = robots::LimbId::kRArm;
  if (!robots::ParseLimbName(options.limb, &limb)) {
    const std::vector<std::string> limbs = {"LArm", "RArm", "LLeg", "RLeg"};
    err << prefix << "--limb: unknown limb '" << input::Printable(options.limb) << "'"
        << input::DidYouMean(options.limb, limbs) << " (expected one of " << input::JoinNames(limbs) << ")\n";
    return kExitBadInput;
  }
  Eigen::Vector3d d;
  if (!ParseDirection(options.direction, &d)) {
    err << prefix << "--direction: expected x, y, z, -x, -y, -z or a non-zero vector 'a,b,c' (the root frame: "
        << "x forward, y left, z up)\n";
    return kExitBadInput;
  }
  d.normalize();
  if (options.samples < 1 || options.samples > 1000000) {
    err << prefix << "--samples: must be in [1, 1000000]\n";
    return kExitBadInput;
  }
  try {
    const robots::RobotModel model = robots::RobotModel::LoadFile(options.urdf_path);
    const arena::ServoDef servo;  // the arena's default limits
    const Eigen::VectorXd limits =
        robots::JointSpeedLimits(model, servo.LimitRadPerS(), servo.use_urdf_velocity_limits);
    Eigen::VectorXd q_rest;
    robots::NamedPose(model, "guard", &q_rest);
    planner::BoundSearchOptions search;
    search.samples = options.samples;
    search.seed = options.seed;
    const planner::BoundSearchResult best = planner::MaximizeLimbMomentumBound(model, limb, d, limits, q_rest, search);
    if (!best.found) {
      err << prefix << "no configuration of " << robots::LimbName(limb) << " puts its striking point ahead of its "
          << "first joint along the direction (" << best.evaluated << " sampled)\n";
      return kExitBadInput;
    }
    const robots::Limb& l = model.limb(limb);
    if (options.json) {
      nlohmann::ordered_json j;
      j["urdf"] = options.urdf_path;
      j["limb"] = std::string(robots::LimbName(limb));
      j["direction"] = {d.x(), d.y(), d.z()};
      j["bound_kg_m_s"] = best.bound_kg_m_s;
      for (int dof : l.dofs) {
        j["configuration_deg"][model.dof_name(dof)] = Deg(best.q[dof]);
        j["speed_limit_rad_s"][model.dof_name(dof)] = limits[dof];
      }
      j["striking_point"] = model.link(l.tip_link).name;
      j["striking_point_m"] = {best.p_tip_B.x(), best.p_tip_B.y(), best.p_tip_B.z()};
      j["samples"] = options.samples;
      j["seed"] = options.seed;
      j["evaluated"] = best.evaluated;
      out << j.dump(2) << "\n";
      return kExitOk;
    }
    out << std::fixed << std::setprecision(3) << robots::LimbName(limb) << " of " << options.urdf_path
        << " along (" << d.x() << ", " << d.y() << ", " << d.z() << ") in the root frame:\n"
        << "  bound " << best.bound_kg_m_s << " kg m/s (sum of speed limit x |d . dp/dqdot| over the limb's joints)\n"
        << "  at\n";
    for (int dof : l.dofs) {
      out << "    " << std::left << std::setw(16) << model.dof_name(dof) << std::right << std::setprecision(1)
          << std::setw(7) << Deg(best.q[dof]) << " deg   limit " << std::setprecision(2) << limits[dof]
          << " rad/s\n";
    }
    out << std::setprecision(3) << "  striking point " << model.link(l.tip_link).name << " at (" << best.p_tip_B.x()
        << ", " << best.p_tip_B.y() << ", " << best.p_tip_B.z() << ") m; " << best.evaluated
        << " configurations evaluated (" << options.samples << " random, seed " << options.seed
        << ", then a coordinate search)\n";
    return kExitOk;
  } catch (const robots::ModelError& e) {
    err << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace naobox::scenarios
