// The contact ledger: every contact the solver resolved, per physics step,
// with the impulse it applied, and the hits built from them (DESIGN.md,
// "Measurements").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace naobox::arena {

// What a contact touches.
struct BodyRef {
  enum class Kind : std::uint8_t { kRobot, kProp, kFloor };
  Kind kind = Kind::kFloor;
  int index = 0;  // robot or prop index
  int link = -1;  // robots: the model link index (of the body's own link); else -1
  bool operator==(const BodyRef&) const = default;
};

struct ContactPoint {
  BodyRef a, b;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // midway between the witness points, m
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();  // unit normal, from b towards a
  double distance_m = 0.0;                        // negative when penetrating
  double normal_impulse_n_s = 0.0;                // >= 0
  // Normal plus friction impulse the solver applied to a during the step
  // (b received the opposite), N s.
  Eigen::Vector3d impulse_on_a_W = Eigen::Vector3d::Zero();
};

// How one side of a hit moved at the start of its first contact step.
struct HitSideMotion {
  std::string limb;                 // the limb the link belongs to ("RArm"); empty if none
  double point_speed_m_s = 0.0;     // that limb's tip frame (fist, sole); else the contact point
  Eigen::Vector3d limb_momentum_W = Eigen::Vector3d::Zero();  // sum m v of the limb's links
  Eigen::Vector3d body_momentum_W = Eigen::Vector3d::Zero();  // sum m v of the whole robot (or prop)
};

// One run of consecutive steps in contact between a link of a robot and a
// link of the other robot (or a prop).
struct Hit {
  BodyRef striker, struck;
  double t_start_s = 0.0;
  double duration_s = 0.0;
  int steps = 0;
  bool open = true;  // still in contact at the last step
  // Sum over the hit's steps of the impulses applied to the struck body, N s.
  Eigen::Vector3d impulse_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_first_W = Eigen::Vector3d::Zero();  // first contact point
  // Both sides at the start of the first contact step. The striker is the
  // side moving faster towards the other along the normal; a guard moving
  // into a slowing fist can be it, so strike bookkeeping looks at both.
  HitSideMotion striker_motion, struck_motion;
  double closing_speed_m_s = 0.0;   // relative normal speed at the contact point

  double impulse_n_s() const { return impulse_W.norm(); }
  // The striker's limb momentum along the delivered impulse (the report's figure).
  double limb_momentum_along_impulse() const {
    const double n = impulse_W.norm();
    return n > 0.0 ? striker_motion.limb_momentum_W.dot(impulse_W / n) : 0.0;
  }
};

struct ContactLedger {
  // Contacts of the last physics step.
  std::vector<ContactPoint> robot_contacts;  // robot-robot and robot-prop
  std::vector<ContactPoint> floor_contacts;  // anything-floor
  // Every step that had a robot-robot or robot-prop contact, in order, when
  // ArenaDef::keep_contact_log is set.
  struct StepRecord {
    std::int64_t step = 0;
    double t_s = 0.0;
    std::vector<ContactPoint> points;
  };
  std::vector<StepRecord> log;
  std::vector<Hit> hits;
};

}  // namespace naobox::arena
