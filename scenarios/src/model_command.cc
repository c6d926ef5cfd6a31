#include <cmath>
#include <iomanip>
#include <numbers>
#include <ostream>

#include <nlohmann/json.hpp>

#include "naobox/input/utf8.h"
#include "naobox/robots/kinematics.h"
#include "naobox/robots/robot_model.h"
#include "naobox/robots/summary.h"
#include "naobox/scenarios/commands.h"

namespace naobox::scenarios {
namespace {

using robots::JointType;
using robots::LimbId;
using robots::RobotModel;

double Deg(double rad) { return rad * 180.0 / std::numbers::pi; }

nlohmann::ordered_json Vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::ordered_json ModelJson(const RobotModel& model) {
  const robots::Kinematics kin = robots::ForwardKinematics(model, Eigen::VectorXd::Zero(model.num_dofs()));
  nlohmann::ordered_json j;
  j["name"] = model.name();
  j["source"] = model.source();
  j["total_mass_kg"] = model.total_mass_kg();
  j["standing_height_m"] = robots::StandingHeight(model);
  j["num_dofs"] = model.num_dofs();
  for (LimbId id : robots::kAllLimbs) {
    const robots::Limb& limb = model.limb(id);
    nlohmann::ordered_json l;
    l["tip"] = model.link(limb.tip_link).name;
    l["reach_m"] = robots::LimbReach(model, id);
    for (int d : limb.dofs) l["joints"].push_back(model.dof_name(d));
    j["limbs"][limb.name] = l;
  }
  for (size_t i = 0; i < model.links().size(); ++i) {
    const robots::Link& link = model.links()[i];
    nlohmann::ordered_json l;
    l["name"] = link.name;
    l["parent"] = link.parent_link < 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(model.link(link.parent_link).name);
    l["mass_kg"] = link.mass_kg;
    l["com_m"] = Vec(link.p_LCom);
    l["zero_pose_position_m"] = Vec(kin.X_WL[i].translation());
    l["collision_shapes"] = link.collisions.size();
    j["links"].push_back(l);
  }
  for (const robots::Joint& joint : model.joints()) {
    nlohmann::ordered_json l;
    l["name"] = joint.name;
    l["type"] = joint.type == JointType::kRevolute ? "revolute" : "fixed";
    l["parent"] = model.link(joint.parent_link).name;
    l["child"] = model.link(joint.child_link).name;
    l["origin_m"] = Vec(joint.X_PJ.translation());
    if (joint.type == JointType::kRevolute) {
      l["axis"] = Vec(joint.axis_J);
      l["lower_rad"] = joint.lower_rad;
      l["upper_rad"] = joint.upper_rad;
      l["velocity_rad_s"] = joint.velocity_rad_s;
      l["effort_n_m"] = joint.effort_n_m;
      if (joint.mimic_dof >= 0) l["mimic"] = model.dof_name(joint.mimic_dof);
    }
    j["joints"].push_back(l);
  }
  return j;
}

void PrintText(const RobotModel& model, std::ostream& out) {
  int revolute = 0;
  int massive = 0;
  for (const auto& joint : model.joints()) revolute += joint.type == JointType::kRevolute;
  for (const auto& link : model.links()) massive += link.mass_kg > 0.0;
  out << std::fixed;
  out << "model '" << model.name() << "' from " << model.source() << "\n";
  out << "  links            " << model.links().size() << " (" << massive << " with mass, "
      << model.links().size() - static_cast<size_t>(massive) << " massless frames)\n";
  out << "  joints           " << model.joints().size() << " (" << revolute << " revolute, "
      << model.joints().size() - static_cast<size_t>(revolute) << " fixed)\n";
  out << std::setprecision(4);
  out << "  total mass       " << model.total_mass_kg() << " kg\n";
  out << "  standing height  " << robots::StandingHeight(model)
      << " m (sole to head top, legs straight)\n";
  for (LimbId id : {LimbId::kLArm, LimbId::kRArm, LimbId::kLLeg, LimbId::kRLeg}) {
    const robots::Limb& limb = model.limb(id);
    out << "  reach " << std::left << std::setw(10) << limb.name << std::right
        << robots::LimbReach(model, id) << " m (first joint to " << model.link(limb.tip_link).name
        << ", zero pose)\n";
  }
  out << "\njoints (limits in degrees)\n";
  out << "  " << std::left << std::setw(16) << "name" << std::setw(28) << "parent -> child"
      << std::right << std::setw(9) << "lower" << std::setw(9) << "upper" << std::setw(11)
      << "vel rad/s" << std::setw(10) << "effort Nm" << "\n";
  for (const auto& joint : model.joints()) {
    out << "  " << std::left << std::setw(16) << joint.name << std::setw(28)
        << (model.link(joint.parent_link).name + " -> " + model.link(joint.child_link).name)
        << std::right;
    if (joint.type == JointType::kRevolute) {
      out << std::setprecision(1) << std::setw(9) << Deg(joint.lower_rad) << std::setw(9)
          << Deg(joint.upper_rad) << std::setprecision(3) << std::setw(11) << joint.velocity_rad_s
          << std::setw(10) << joint.effort_n_m;
      if (joint.mimic_dof >= 0) out << "  mimics " << model.dof_name(joint.mimic_dof);
    } else {
      out << std::setw(9) << "fixed";
    }
    out << "\n";
  }
  out << "\nlinks (zero pose, torso at the origin)\n";
  out << "  " << std::left << std::setw(14) << "name" << std::right << std::setw(10) << "mass kg"
      << std::setw(28) << "origin x y z (m)" << "\n";
  const robots::Kinematics kin = robots::ForwardKinematics(model, Eigen::VectorXd::Zero(model.num_dofs()));
  for (size_t i = 0; i < model.links().size(); ++i) {
    const auto& link = model.links()[i];
    const Eigen::Vector3d p = kin.X_WL[i].translation();
    out << "  " << std::left << std::setw(14) << link.name << std::right << std::setprecision(5)
        << std::setw(10) << link.mass_kg << std::setprecision(4) << std::setw(10) << p.x()
        << std::setw(9) << p.y() << std::setw(9) << p.z() << "\n";
  }
}

}  // namespace

int RunModelCommand(const ModelCommandOptions& options, std::ostream& out, std::ostream& err) {
  // The path is written into the JSON ("source"), which must be valid UTF-8.
  if (const auto bad = input::FindInvalidUtf8(options.urdf_path); bad && options.json) {
    err << "naobox model: error: URDF: the path is "
        << input::InvalidUtf8Reason(options.urdf_path, *bad) << "; --json needs a UTF-8 path\n";
    return kExitBadInput;
  }
  try {
    const RobotModel model = RobotModel::LoadFile(options.urdf_path);
    if (options.json) {
      out << ModelJson(model).dump(2) << "\n";
    } else {
      PrintText(model, out);
    }
    return kExitOk;
  } catch (const robots::ModelError& e) {
    err << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace naobox::scenarios
