#include "naobox/robots/robot_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cctype>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <set>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>

#include "naobox/input/input_file.h"
#include "naobox/input/utf8.h"
#include "urdf_xml.h"

namespace naobox::robots {
namespace {

struct LimbSpec {
  LimbId id;
  std::string_view name;
  std::string_view tip;
};
constexpr std::array<LimbSpec, 5> kLimbSpecs{{
    {LimbId::kLArm, "LArm", "l_fist"},
    {LimbId::kRArm, "RArm", "r_fist"},
    {LimbId::kLLeg, "LLeg", "l_sole"},
    {LimbId::kRLeg, "RLeg", "r_sole"},
    {LimbId::kHead, "Head", "head"},
}};

// The Nao's URDF is 21 KB with 29 links. A model a hundred times larger is
// still well under this; the bound keeps /dev/zero-like input out of the parser.
constexpr std::uintmax_t kMaxUrdfBytes = 16 << 20;
// The loader and the arena do work per link and per link pair: a model with
// thousands of links is not a boxer. The Nao has 29.
constexpr int kMaxLinks = 500;

// Shorter axes are taken as zero: their direction is rounding noise.
constexpr double kMinAxisLength = 1e-9;

// Relative slack on the inertia triangle inequality: the published tensors
// are rounded to 5 significant digits.
constexpr double kTriangleSlack = 1e-6;

// Collects what urdfdom logs through console_bridge: a malformed number is
// logged as an error while parseURDF still returns a model, so any logged
// error counts as a failed load.
class CapturingOutput : public console_bridge::OutputHandler {
 public:
  CapturingOutput() { console_bridge::useOutputHandler(this); }
  ~CapturingOutput() override { console_bridge::restorePreviousOutputHandler(); }
  CapturingOutput(const CapturingOutput&) = delete;
  CapturingOutput& operator=(const CapturingOutput&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level == console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error_.empty()) {
      first_error_ = text;
    }
  }
  const std::string& first_error() const { return first_error_; }

 private:
  std::string first_error_;
};

// A <transmission> as the loader reads it (urdfdom skips transmissions).
struct Transmission {
  XmlPosition at;
  double gear_ratio = 0.0;
  double rotor_inertia_kg_m2 = 0.0;
};
using TransmissionsByJoint = std::map<std::string, Transmission, std::less<>>;

// Positions in messages come from the XML pre-check (urdfdom reports none).
class ErrorFormatter {
 public:
  ErrorFormatter(std::string source, const UrdfXmlIndex* index, const std::string* xml)
      : source_(std::move(source)), index_(index), xml_(xml) {}

  [[noreturn]] void Fail(XmlPosition at, const std::string& what) const {
    FailAt(source_, at, what);
  }
  [[noreturn]] void FailLink(std::string_view link, const std::string& reason) const {
    Fail(Find(index_->links, link), "link '" + std::string(link) + "': " + reason);
  }
  [[noreturn]] void FailJoint(std::string_view joint, const std::string& reason) const {
    Fail(Find(index_->joints, joint), "joint '" + std::string(joint) + "': " + reason);
  }
  // The element of the longest link or joint name that the text mentions,
  // else the first place holding a value that the text quotes in brackets
  // (urdfdom writes "mass [abc] is not a float").
  XmlPosition Guess(const std::string& text) const {
    XmlPosition at;
    size_t best = 0;
    for (const auto* positions : {&index_->links, &index_->joints}) {
      for (const auto& [name, p] : *positions) {
        if (name.size() > best && text.find(name) != std::string::npos) {
          best = name.size();
          at = p;
        }
      }
    }
    if (at.line > 0) return at;
    for (size_t open = text.find('['); open != std::string::npos; open = text.find('[', open + 1)) {
      const size_t close = text.find(']', open);
      if (close == std::string::npos) break;
      std::string quoted = "\"";
      quoted.append(text, open + 1, close - open - 1).push_back('"');
      const size_t found = xml_->find(quoted);
      if (close > open + 1 && found != std::string::npos) {
        const input::TextPosition p = input::PositionOf(*xml_, found);
        return {p.line, p.column};
      }
    }
    return {};
  }

 private:
  static XmlPosition Find(const std::map<std::string, XmlPosition, std::less<>>& positions,
                          std::string_view name) {
    auto it = positions.find(name);
    return it == positions.end() ? XmlPosition{} : it->second;
  }
  std::string source_;
  const UrdfXmlIndex* index_;
  const std::string* xml_;
};

// A number that fills the whole text (no trailing characters), else NaN.
double ParseNumber(const char* text) {
  if (text == nullptr) return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  while (end != nullptr && std::isspace(static_cast<unsigned char>(*end))) ++end;
  return end != text && end != nullptr && *end == '\0' ? v : std::numeric_limits<double>::quiet_NaN();
}

// The <transmission> elements: the ROS format (one <joint name>, an
// <actuator> with <mechanicalReduction>), plus Drake's <drake:rotor_inertia
// value> (and <drake:gear_ratio value>, which wins over mechanicalReduction)
// inside the actuator.
TransmissionsByJoint ReadTransmissions(const TiXmlElement& robot, const std::string& source) {
  TransmissionsByJoint out;
  auto fail = [&](const TiXmlElement& e, const std::string& why) {
    FailAt(source, {e.Row(), e.Column()}, "transmission: " + why);
  };
  for (const TiXmlElement* t = robot.FirstChildElement("transmission"); t;
       t = t->NextSiblingElement("transmission")) {
    const TiXmlElement* joint = t->FirstChildElement("joint");
    const char* joint_name = joint ? joint->Attribute("name") : nullptr;
    if (joint_name == nullptr) fail(*t, "no <joint name=\"...\"> inside");
    if (joint->NextSiblingElement("joint") != nullptr) {
      fail(*t, "more than one <joint> (only simple one-joint transmissions are supported)");
    }
    const TiXmlElement* actuator = t->FirstChildElement("actuator");
    if (actuator == nullptr) fail(*t, "joint '" + std::string(joint_name) + "': no <actuator>");
    Transmission tr;
    tr.at = {t->Row(), t->Column()};
    const TiXmlElement* gear = actuator->FirstChildElement("drake:gear_ratio");
    const TiXmlElement* reduction = actuator->FirstChildElement("mechanicalReduction");
    if (gear != nullptr) {
      tr.gear_ratio = ParseNumber(gear->Attribute("value"));
    } else if (reduction != nullptr) {
      tr.gear_ratio = ParseNumber(reduction->GetText());
    } else {
      fail(*t, "joint '" + std::string(joint_name) +
                   "': no <mechanicalReduction> or <drake:gear_ratio value> in the <actuator>");
    }
    if (!(tr.gear_ratio > 0.0) || !std::isfinite(tr.gear_ratio)) {
      fail(*t, "joint '" + std::string(joint_name) + "': the gear ratio must be a positive number");
    }
    if (const TiXmlElement* rotor = actuator->FirstChildElement("drake:rotor_inertia")) {
      tr.rotor_inertia_kg_m2 = ParseNumber(rotor->Attribute("value"));
      if (!(tr.rotor_inertia_kg_m2 >= 0.0) || !std::isfinite(tr.rotor_inertia_kg_m2)) {
        fail(*rotor, "joint '" + std::string(joint_name) +
                         "': drake:rotor_inertia value must be a number >= 0 (kg m^2)");
      }
    }
    if (!out.emplace(joint_name, tr).second) {
      fail(*t, "joint '" + std::string(joint_name) + "' has a second transmission");
    }
  }
  return out;
}

// The transmissions, read with TinyXML once CheckUrdfXml has bounded the
// depth and refused DOCTYPEs (TinyXML recurses once per level).
TransmissionsByJoint ReadTransmissionsFromXml(const std::string& xml, const std::string& source) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
  if (robot == nullptr) FailAt(source, {}, "malformed XML: " + std::string(doc.ErrorDesc()));
  return ReadTransmissions(*robot, source);
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() << pose.position.x, pose.position.y, pose.position.z;
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                  pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

bool AllFinite(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

Shape ToShape(const urdf::Geometry& geometry, const urdf::Pose& origin, std::string material,
              const ErrorFormatter& err, std::string_view link, std::string_view kind) {
  Shape s;
  s.X_LS = ToIsometry(origin);
  s.material = std::move(material);
  auto positive = [&](double v, const char* what) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      err.FailLink(link, std::string(kind) + " " + what + " must be a positive number");
    }
  };
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      s.type = ShapeType::kBox;
      s.box_size_m << box.dim.x, box.dim.y, box.dim.z;
      positive(box.dim.x, "box size x");
      positive(box.dim.y, "box size y");
      positive(box.dim.z, "box size z");
      break;
    }
    case urdf::Geometry::SPHERE: {
      s.type = ShapeType::kSphere;
      s.radius_m = static_cast<const urdf::Sphere&>(geometry).radius;
      positive(s.radius_m, "sphere radius");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cyl = static_cast<const urdf::Cylinder&>(geometry);
      s.type = ShapeType::kCylinder;
      s.radius_m = cyl.radius;
      s.length_m = cyl.length;
      positive(s.radius_m, "cylinder radius");
      positive(s.length_m, "cylinder length");
      break;
    }
    default:
      err.FailLink(link, std::string(kind) +
                             " geometry is not a primitive (expected box, sphere or cylinder)");
  }
  if (!AllFinite(s.X_LS)) err.FailLink(link, std::string(kind) + " origin is not finite");
  return s;
}

}  // namespace

std::string_view LimbName(LimbId id) { return kLimbSpecs.at(static_cast<size_t>(id)).name; }
std::string_view LimbTipFrame(LimbId id) { return kLimbSpecs.at(static_cast<size_t>(id)).tip; }

bool ParseLimbName(std::string_view name, LimbId* id) {
  for (const auto& spec : kLimbSpecs) {
    if (spec.name == name) {
      *id = spec.id;
      return true;
    }
  }
  return false;
}

RobotModel RobotModel::LoadFile(const std::filesystem::path& path) {
  std::string text;
  try {
    text = input::ReadInputFile(path, kMaxUrdfBytes, "URDF file");
  } catch (const input::InputFileError& e) {
    throw ModelError(e.location(), e.field(), e.reason());
  }
  return LoadString(text, path.string());
}

RobotModel RobotModel::LoadString(const std::string& urdf_xml, const std::string& source) {
  const UrdfXmlIndex index = CheckUrdfXml(urdf_xml, source);
  TransmissionsByJoint transmissions = ReadTransmissionsFromXml(urdf_xml, source);
  const ErrorFormatter err(source, &index, &urdf_xml);
  if (index.link_elements > kMaxLinks) {
    err.Fail({}, "the model has " + std::to_string(index.link_elements) +
                     " links, more than the limit of " + std::to_string(kMaxLinks));
  }

  urdf::ModelInterfaceSharedPtr urdf;
  {
    CapturingOutput capture;
    urdf = urdf::parseURDF(urdf_xml);
    if (!capture.first_error().empty()) {
      const std::string& text = capture.first_error();
      err.Fail(err.Guess(text), "URDF rejected: " + text);
    }
  }
  if (!urdf) err.Fail({}, "URDF rejected by the parser");
  if (!urdf->getRoot()) err.Fail({}, "URDF has no root link");

  // urdfdom keeps the last parent of a link named by two joints: the tree
  // would then hold a loop. A link has one parent joint.
  {
    std::map<std::string, std::string, std::less<>> parent_joint_of;
    for (const auto& [name, joint] : urdf->joints_) {
      const auto [it, inserted] = parent_joint_of.emplace(joint->child_link_name, name);
      if (!inserted) {
        err.FailJoint(name, "link '" + joint->child_link_name +
                                "' is already the child of joint '" + it->second +
                                "' (a link has one parent)");
      }
    }
  }

  RobotModel model;
  model.name_ = urdf->getName();
  model.source_ = source;

  // Depth-first from the root, children in joint-name order, so that a parent
  // always precedes its children and the order does not depend on the file.
  struct Pending {
    urdf::LinkConstSharedPtr link;
    int parent_link;
    int parent_joint;
  };
  std::vector<Pending> stack{{urdf->getRoot(), -1, -1}};
  std::set<std::string, std::less<>> visited;  // a loop in the tree would be walked forever
  while (!stack.empty()) {
    Pending p = stack.back();
    stack.pop_back();
    if (!p.link) err.Fail({}, "a joint names a child link that does not exist");
    if (!visited.insert(p.link->name).second) {
      err.FailLink(p.link->name, "reached twice from the root (the joints form a loop)");
    }
    const int li = static_cast<int>(model.links_.size());
    Link link;
    link.name = p.link->name;
    link.parent_link = p.parent_link;
    link.parent_joint = p.parent_joint;
    if (p.parent_joint >= 0) model.joints_[static_cast<size_t>(p.parent_joint)].child_link = li;
    if (p.parent_link >= 0) {
      model.links_[static_cast<size_t>(p.parent_link)].child_joints.push_back(p.parent_joint);
    }

    if (p.link->inertial) {
      const urdf::Inertial& in = *p.link->inertial;
      if (!(in.mass > 0.0) || !std::isfinite(in.mass)) {
        err.FailLink(link.name, "mass must be > 0 kg (got " + std::to_string(in.mass) +
                                    "); leave out <inertial> for a massless frame");
      }
      link.mass_kg = in.mass;
      const Eigen::Isometry3d X_LI = ToIsometry(in.origin);
      if (!AllFinite(X_LI)) err.FailLink(link.name, "inertial origin is not finite");
      Eigen::Matrix3d I_I;
      I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      if (!I_I.allFinite()) err.FailLink(link.name, "inertia is not finite");
      link.p_LCom = X_LI.translation();
      link.I_Com_L = X_LI.linear() * I_I * X_LI.linear().transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(link.I_Com_L);
      const Eigen::Vector3d m = eig.eigenvalues();  // ascending
      if (!(m(0) > 0.0)) {
        err.FailLink(link.name, "inertia is not positive definite (smallest principal moment " +
                                    std::to_string(m(0)) + " kg m^2)");
      }
      if (m(0) + m(1) < m(2) * (1.0 - kTriangleSlack)) {
        err.FailLink(link.name,
                     "inertia violates the triangle inequality (principal moments must satisfy "
                     "I1 + I2 >= I3)");
      }
    }
    auto material_of = [](const urdf::Visual& v) {
      return v.material_name.empty() && v.material ? v.material->name : v.material_name;
    };
    for (const auto& c : p.link->collision_array) {
      if (!c || !c->geometry) err.FailLink(link.name, "collision without geometry");
      link.collisions.push_back(ToShape(*c->geometry, c->origin, "", err, link.name, "collision"));
    }
    for (const auto& v : p.link->visual_array) {
      if (!v || !v->geometry) err.FailLink(link.name, "visual without geometry");
      link.visuals.push_back(
          ToShape(*v->geometry, v->origin, material_of(*v), err, link.name, "visual"));
    }
    model.links_.push_back(std::move(link));

    std::vector<urdf::JointConstSharedPtr> children(p.link->child_joints.begin(),
                                                    p.link->child_joints.end());
    std::sort(children.begin(), children.end(),
              [](const auto& a, const auto& b) { return a->name > b->name; });  // stack: reversed
    for (const auto& uj : children) {
      Joint j;
      j.name = uj->name;
      j.parent_link = li;
      j.X_PJ = ToIsometry(uj->parent_to_joint_origin_transform);
      if (!AllFinite(j.X_PJ)) err.FailJoint(j.name, "origin is not finite");
      switch (uj->type) {
        case urdf::Joint::FIXED:
          j.type = JointType::kFixed;
          break;
        case urdf::Joint::REVOLUTE: {
          j.type = JointType::kRevolute;
          const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
          const double length =
              axis.norm();  // inf for 1e308 components: refused, not normalised to 0
          if (!std::isfinite(length)) err.FailJoint(j.name, "axis is not a finite direction");
          if (length < kMinAxisLength) err.FailJoint(j.name, "axis is zero");
          j.axis_J = axis / length;
          if (!uj->limits) err.FailJoint(j.name, "revolute joint without <limit>");
          j.lower_rad = uj->limits->lower;
          j.upper_rad = uj->limits->upper;
          j.velocity_rad_s = uj->limits->velocity;
          j.effort_n_m = uj->limits->effort;
          if (!std::isfinite(j.lower_rad) || !std::isfinite(j.upper_rad) ||
              !(j.lower_rad < j.upper_rad)) {
            err.FailJoint(j.name, "limit lower (" + std::to_string(j.lower_rad) +
                                      ") must be less than upper (" + std::to_string(j.upper_rad) +
                                      ")");
          }
          if (!(j.velocity_rad_s > 0.0) || !std::isfinite(j.velocity_rad_s)) {
            err.FailJoint(j.name, "limit velocity must be > 0 rad/s");
          }
          if (!(j.effort_n_m > 0.0) || !std::isfinite(j.effort_n_m)) {
            err.FailJoint(j.name, "limit effort must be > 0 N m");
          }
          if (uj->dynamics) {
            j.damping_n_m_s = uj->dynamics->damping;
            j.friction_n_m = uj->dynamics->friction;
            if (!(j.damping_n_m_s >= 0.0) || !std::isfinite(j.damping_n_m_s) ||
                !(j.friction_n_m >= 0.0) || !std::isfinite(j.friction_n_m)) {
              err.FailJoint(j.name, "dynamics damping and friction must be numbers >= 0");
            }
          }
          if (auto t = transmissions.find(j.name); t != transmissions.end()) {
            j.gear_ratio = t->second.gear_ratio;
            j.rotor_inertia_kg_m2 = t->second.rotor_inertia_kg_m2;
            transmissions.erase(t);
          }
          break;
        }
        default:
          err.FailJoint(j.name, "unsupported joint type (expected revolute or fixed)");
      }
      const int ji = static_cast<int>(model.joints_.size());
      model.joints_.push_back(std::move(j));
      stack.push_back({urdf->getLink(uj->child_link_name), li, ji});
    }
  }
  // Renumber joints so that joint i is the parent joint of link i + 1 (link
  // order), then number the dofs in the same order.
  {
    std::vector<int> new_index(model.joints_.size(), -1);
    std::vector<Joint> ordered;
    for (Link& link : model.links_) {
      if (link.parent_joint < 0) continue;
      new_index[static_cast<size_t>(link.parent_joint)] = static_cast<int>(ordered.size());
      ordered.push_back(model.joints_[static_cast<size_t>(link.parent_joint)]);
    }
    for (Link& link : model.links_) {
      if (link.parent_joint >= 0) link.parent_joint = new_index[static_cast<size_t>(link.parent_joint)];
      for (int& c : link.child_joints) c = new_index[static_cast<size_t>(c)];
    }
    model.joints_ = std::move(ordered);
  }
  for (const Link& link : model.links_) {
    if (link.parent_joint < 0) continue;
    Joint& j = model.joints_[static_cast<size_t>(link.parent_joint)];
    if (j.type == JointType::kRevolute) {
      j.dof = static_cast<int>(model.dof_joints_.size());
      model.dof_joints_.push_back(link.parent_joint);
      if (link.mass_kg <= 0.0) {
        err.FailLink(link.name, "moved by revolute joint '" + j.name +
                                    "' but has no mass (<inertial> is required)");
      }
    }
  }
  // What is left names no revolute joint.
  for (const auto& [joint, t] : transmissions) {
    err.Fail(t.at, "transmission: joint '" + joint + "' is not a revolute joint of the model");
  }
  if (model.links_.size() != urdf->links_.size()) {
    err.Fail({}, "the link tree is not connected: " + std::to_string(urdf->links_.size()) +
                     " links declared, " + std::to_string(model.links_.size()) +
                     " reachable from the root '" + urdf->getRoot()->name + "'");
  }
  if (model.links_[0].mass_kg <= 0.0) {
    err.FailLink(model.links_[0].name, "the root link needs a mass (<inertial>)");
  }

  // Mimic joints, resolved once every dof has its index.
  for (Joint& j : model.joints_) {
    const auto uj = urdf->getJoint(j.name);
    if (!uj || !uj->mimic) continue;
    if (j.type != JointType::kRevolute) err.FailJoint(j.name, "<mimic> on a fixed joint");
    const int master = model.FindDof(uj->mimic->joint_name);
    if (master < 0 || master == j.dof) {
      err.FailJoint(j.name, "<mimic> names '" + uj->mimic->joint_name +
                                "', which is not another revolute joint");
    }
    j.mimic_dof = master;
    j.mimic_multiplier = uj->mimic->multiplier;
    j.mimic_offset_rad = uj->mimic->offset;
    if (!std::isfinite(j.mimic_multiplier) || !std::isfinite(j.mimic_offset_rad)) {
      err.FailJoint(j.name, "<mimic> multiplier and offset must be finite");
    }
  }
  // Second pass, once every mimic is known: no chains (a master that itself mimics).
  for (const Joint& j : model.joints_) {
    if (j.mimic_dof >= 0 && model.dof_joint(j.mimic_dof).mimic_dof >= 0) {
      err.FailJoint(j.name, "<mimic> of '" + model.dof_name(j.mimic_dof) +
                                "', which itself mimics another joint (chains are not supported)");
    }
  }

  for (const LimbSpec& spec : kLimbSpecs) {
    Limb limb;
    limb.id = spec.id;
    limb.name = std::string(spec.name);
    limb.tip_link = model.FindLink(spec.tip);
    if (limb.tip_link < 0) {
      err.Fail({}, "limb " + limb.name + ": frame '" + std::string(spec.tip) +
                       "' not found (every model needs l_fist, r_fist, l_sole, r_sole and head)");
    }
    // Walk up from the tip to the root; the chain's first joint is the root's child.
    int chain_root_link = limb.tip_link;
    for (int l = limb.tip_link; model.links_[static_cast<size_t>(l)].parent_link >= 0;
         l = model.links_[static_cast<size_t>(l)].parent_link) {
      const Joint& j = model.joints_[static_cast<size_t>(model.links_[static_cast<size_t>(l)].parent_joint)];
      if (j.dof >= 0) limb.dofs.push_back(j.dof);
      chain_root_link = l;
    }
    std::reverse(limb.dofs.begin(), limb.dofs.end());
    if (limb.dofs.empty()) err.Fail({}, "limb " + limb.name + " has no revolute joints");
    // The limb's mass: the chain's first link and everything below it.
    for (int l = 0; l < static_cast<int>(model.links_.size()); ++l) {
      for (int a = l; a >= 0; a = model.links_[static_cast<size_t>(a)].parent_link) {
        if (a == chain_root_link) {
          limb.links.push_back(l);
          break;
        }
      }
    }
    model.limbs_.push_back(std::move(limb));
  }

  for (const Link& link : model.links_) model.total_mass_kg_ += link.mass_kg;
  return model;
}

int RobotModel::FindLink(std::string_view name) const {
  for (size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::FindJoint(std::string_view name) const {
  for (size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int RobotModel::FindDof(std::string_view joint_name) const {
  const int j = FindJoint(joint_name);
  return j < 0 ? -1 : joints_[static_cast<size_t>(j)].dof;
}

}  // namespace naobox::robots
