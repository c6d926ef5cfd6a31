#include "timeseries.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#include "naobox/robots/kinematics.h"
#include "naobox/scenarios/scenario.h"

namespace naobox::scenarios {
namespace {

namespace fs = std::filesystem;

void Put(std::ofstream& out, const char* format, double value) {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, value);
  out << buf;
}

// Floor contacts' force on robot r this step: total (N, world) and its
// centre of pressure on the floor (m); no contact: NaN.
void FloorSupport(const arena::Arena& a, int r, Eigen::Vector3d* force_W, Eigen::Vector2d* cop_W) {
  *force_W = Eigen::Vector3d::Zero();
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  for (const arena::ContactPoint& c : a.ledger().floor_contacts) {
    const bool robot_is_a = c.a.kind == arena::BodyRef::Kind::kRobot && c.a.index == r;
    const bool robot_is_b = c.b.kind == arena::BodyRef::Kind::kRobot && c.b.index == r;
    if (!robot_is_a && !robot_is_b) continue;
    const Eigen::Vector3d f = (robot_is_a ? c.impulse_on_a_W : Eigen::Vector3d(-c.impulse_on_a_W)) / a.def().physics.step_s;
    *force_W += f;
    moment += f.z() * c.p_W.head<2>();
  }
  *cop_W = force_W->z() > 0.0 ? Eigen::Vector2d(moment / force_W->z()) : Eigen::Vector2d::Constant(NAN);
}

}  // namespace

Timeseries::Timeseries(const fs::path& path, const arena::Arena& a, bool full) : full_(full) {
  out_.open(path, std::ios::binary | std::ios::trunc);
  out_ << "t_s";
  for (int r = 0; r < 2; ++r) {
    const std::string p = kRobotNames[r];
    out_ << ',' << p << "_torso_height_m," << p << "_lfist_speed_m_s," << p << "_rfist_speed_m_s," << p
         << "_max_joint_speed_rad_s";
    if (!full_) continue;
    out_ << ',' << p << "_momentum_x_kg_m_s," << p << "_momentum_y_kg_m_s," << p << "_momentum_z_kg_m_s," << p
         << "_cop_x_m," << p << "_cop_y_m";
    const robots::RobotModel& m = a.model(r);
    for (const char* what : {"q_rad", "qdot_rad_s", "qdot_command_rad_s", "torque_n_m"}) {
      for (int d = 0; d < m.num_dofs(); ++d) out_ << ',' << p << '_' << m.dof_name(d) << '_' << what;
    }
  }
  out_ << ",contact_impulse_n_s";
  if (full_) out_ << ",blue_contact_force_x_n,blue_contact_force_y_n,blue_contact_force_z_n";
  out_ << '\n';
}

void Timeseries::Row(const arena::Arena& a) {
  Put(out_, "%.6f", a.time_s());
  for (int r = 0; r < 2; ++r) {
    const robots::RobotModel& m = a.model(r);
    const arena::RobotState& s = a.state(r);
    Put(out_, ",%.6f", s.X_WB.translation().z());
    for (robots::LimbId id : {robots::LimbId::kLArm, robots::LimbId::kRArm}) {
      Put(out_, ",%.6f",
          robots::PointVelocity(m, s.kin, m.limb(id).tip_link, Eigen::Vector3d::Zero(), s.v_WB, s.w_WB, s.qdot).norm());
    }
    Put(out_, ",%.6f", s.qdot.cwiseAbs().maxCoeff());
    if (!full_) continue;
    std::vector<int> links(m.links().size());
    for (size_t l = 0; l < links.size(); ++l) links[l] = static_cast<int>(l);
    const Eigen::Vector3d p = robots::LinearMomentum(m, s.kin, links, s.v_WB, s.w_WB, s.qdot);
    for (int k = 0; k < 3; ++k) Put(out_, ",%.6g", p[k]);
    Eigen::Vector3d support;
    Eigen::Vector2d cop;
    FloorSupport(a, r, &support, &cop);
    for (int k = 0; k < 2; ++k) Put(out_, ",%.6f", cop[k]);
    for (const Eigen::VectorXd* v : {&s.q, &s.qdot, &s.qdot_command, &s.tau_drive}) {
      for (int d = 0; d < m.num_dofs(); ++d) Put(out_, ",%.6g", v->size() > d ? (*v)[d] : 0.0);
    }
  }
  Put(out_, ",%.6g", a.step_contact_impulse_n_s());
  if (full_) {
    // What red's links pushed onto blue's this step (N, world).
    Eigen::Vector3d on_blue = Eigen::Vector3d::Zero();
    for (const arena::ContactPoint& c : a.ledger().robot_contacts) {
      if (c.a.kind != arena::BodyRef::Kind::kRobot || c.b.kind != arena::BodyRef::Kind::kRobot) continue;
      if (c.a.index == 1 && c.b.index == 0) on_blue += c.impulse_on_a_W;
      if (c.a.index == 0 && c.b.index == 1) on_blue -= c.impulse_on_a_W;
    }
    on_blue /= a.def().physics.step_s;
    for (int k = 0; k < 3; ++k) Put(out_, ",%.6g", on_blue[k]);
  }
  out_ << '\n';
  if (!out_) Fail();
}

void Timeseries::Close() {
  out_.close();
  if (!out_) Fail();
}

void Timeseries::Fail() const {
  throw std::runtime_error("timeseries.csv: cannot be written (" + std::string(std::strerror(errno)) + ")");
}

}  // namespace naobox::scenarios
