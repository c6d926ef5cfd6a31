// RobotModel: the immutable description of one robot, read from a URDF once
// and shared (by const&) between both boxers, the planner and the physics.
#pragma once

#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "naobox/input/diagnostic.h"

namespace naobox::robots {

// Broken model input (missing file, malformed XML, failed validation). what()
// reads "<file>:<line>:<column>: error: <element>: <reason>", on one line
// (the position omitted when unknown).
class ModelError : public input::InputError {
 public:
  using InputError::InputError;
};

enum class ShapeType { kBox, kSphere, kCylinder };

// A primitive collision or visual shape, placed in its link's frame.
struct Shape {
  ShapeType type = ShapeType::kBox;
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();  // kBox: full extents
  double radius_m = 0.0;                                 // kSphere, kCylinder
  double length_m = 0.0;                                 // kCylinder, along local z
  Eigen::Isometry3d X_LS = Eigen::Isometry3d::Identity();  // shape S in link L
  std::string material;  // visual role from the URDF material name ("shell", "joint", "fist")
};

struct Link {
  std::string name;
  int parent_link = -1;   // -1 for the root
  int parent_joint = -1;  // the joint whose child this link is; -1 for the root
  std::vector<int> child_joints;
  // Massless frames (no <inertial>, only below fixed joints) have mass 0.
  double mass_kg = 0.0;
  Eigen::Vector3d p_LCom = Eigen::Vector3d::Zero();          // centre of mass in L
  Eigen::Matrix3d I_Com_L = Eigen::Matrix3d::Zero();         // inertia about the CoM, L axes
  std::vector<Shape> collisions;
  std::vector<Shape> visuals;
};

enum class JointType { kRevolute, kFixed };

struct Joint {
  std::string name;
  JointType type = JointType::kFixed;
  int parent_link = -1;
  int child_link = -1;
  // Pose of the joint frame J (= the child link frame at q = 0) in the parent link frame P.
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();  // unit rotation axis in J
  double lower_rad = 0.0, upper_rad = 0.0;
  double velocity_rad_s = 0.0;  // the URDF's velocity limit
  double effort_n_m = 0.0;      // the URDF's torque limit
  // <dynamics>: viscous damping (N m s/rad) and Coulomb friction (N m) at the joint.
  double damping_n_m_s = 0.0;
  double friction_n_m = 0.0;
  // The joint's drive, from a <transmission> naming it (ROS transmission format:
  // <mechanicalReduction>, with Drake's <drake:rotor_inertia value=".."/> in its
  // <actuator>): the gear ratio and the motor rotor's inertia (kg m^2). 0 without one.
  double gear_ratio = 0.0;
  double rotor_inertia_kg_m2 = 0.0;
  // The rotor inertia seen at the joint through the gearbox (kg m^2): rotor
  // inertia x gear ratio squared (the "armature" of MuJoCo and Drake).
  double armature_kg_m2() const { return rotor_inertia_kg_m2 * gear_ratio * gear_ratio; }
  int dof = -1;  // index into the configuration q; -1 for fixed joints
  // <mimic>: q[dof] = multiplier * q[mimic_dof] + offset. -1 when not mimicking.
  int mimic_dof = -1;
  double mimic_multiplier = 1.0, mimic_offset_rad = 0.0;
};

// A named kinematic chain from the root to a striking frame.
enum class LimbId { kLArm, kRArm, kLLeg, kRLeg, kHead };
inline constexpr LimbId kAllLimbs[] = {LimbId::kLArm, LimbId::kRArm, LimbId::kLLeg,
                                       LimbId::kRLeg, LimbId::kHead};

struct Limb {
  LimbId id = LimbId::kLArm;
  std::string name;       // "LArm", "RArm", "LLeg", "RLeg", "Head"
  std::vector<int> dofs;  // the chain's revolute joints, root side first
  std::vector<int> links; // every link the chain's joints move (its mass), root side first
  int tip_link = -1;      // the striking frame: l_fist, r_fist, l_sole, r_sole, head
};

// Frame names that end each limb chain. A new robot model provides these
// frames to be usable in the arena (docs/robot-models.md).
std::string_view LimbName(LimbId id);
std::string_view LimbTipFrame(LimbId id);
// Parses "LArm" etc.; returns false for an unknown name.
bool ParseLimbName(std::string_view name, LimbId* id);

class RobotModel {
 public:
  // Parses and validates a URDF file: a regular file of at most 16 MiB whose
  // XML is checked before urdfdom reads it (docs/robot-models.md). Throws
  // ModelError naming the file, the element and the reason on any problem.
  static RobotModel LoadFile(const std::filesystem::path& path);
  // Same, from text; `source` names it in messages.
  static RobotModel LoadString(const std::string& urdf_xml, const std::string& source);

  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }

  // Links in depth-first order from the root (a parent always precedes its
  // children); link 0 is the root. Joints indexed as in Link::parent_joint.
  std::span<const Link> links() const { return links_; }
  std::span<const Joint> joints() const { return joints_; }
  const Link& link(int i) const { return links_.at(static_cast<size_t>(i)); }
  const Joint& joint(int i) const { return joints_.at(static_cast<size_t>(i)); }

  // Degrees of freedom = revolute joints, in link depth-first order.
  int num_dofs() const { return static_cast<int>(dof_joints_.size()); }
  const Joint& dof_joint(int dof) const { return joints_.at(static_cast<size_t>(dof_joints_.at(static_cast<size_t>(dof)))); }
  const std::string& dof_name(int dof) const { return dof_joint(dof).name; }

  // -1 when absent.
  int FindLink(std::string_view name) const;
  int FindJoint(std::string_view name) const;
  int FindDof(std::string_view joint_name) const;

  const Limb& limb(LimbId id) const { return limbs_.at(static_cast<size_t>(id)); }

  double total_mass_kg() const { return total_mass_kg_; }

 private:
  RobotModel() = default;

  std::string name_;
  std::string source_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<int> dof_joints_;
  std::vector<Limb> limbs_;
  double total_mass_kg_ = 0.0;
};

}  // namespace naobox::robots
