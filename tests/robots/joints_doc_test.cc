// docs/joints.md's table of the Nao's joints against the model and the guard
// pose: every revolute joint once, in dof order, with its limb, axis, limits,
// guard angle and the measured direction of a positive angle.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "naobox/robots/kinematics.h"
#include "naobox/robots/poses.h"
#include "naobox/robots/robot_model.h"

namespace naobox::robots {
namespace {

const std::string kNaoUrdf = std::string(NAOBOX_SOURCE_DIR) + "/robots/nao/nao.urdf";
const std::string kJointsDoc = std::string(NAOBOX_SOURCE_DIR) + "/docs/joints.md";

// The table prints degrees to 0.1: a printed value is within half of that
// (and a hair for the radians' own decimals) of the model's.
constexpr double kDegreeTolerance = 0.05 + 1e-6;
// The URDF writes the 45-degree axes to 10 decimals, the table to 4.
constexpr double kAxisTolerance = 5e-5;
// The step the "Measured" column's words come from, rad.
constexpr double kProbeStepRad = 0.1;
// A measured move smaller than this (m, for the step) would be no evidence.
constexpr double kMinProbeMoveM = 0.002;

double Deg(double rad) { return rad * 180.0 / std::numbers::pi; }

std::string Trim(std::string s) {
  const auto not_space = [](unsigned char c) { return !std::isspace(c); };
  s.erase(s.begin(), std::find_if(s.begin(), s.end(), not_space));
  s.erase(std::find_if(s.rbegin(), s.rend(), not_space).base(), s.end());
  return s;
}

// "−" (U+2212) reads as '-'.
std::string AsciiMinus(const std::string& s) {
  const std::string minus = "\u2212";
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    if (s.compare(i, minus.size(), minus) == 0) {
      out += '-';
      i += minus.size();
    } else {
      out += s[i++];
    }
  }
  return out;
}

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  std::getline(in, cell, '|');  // before the first bar
  while (std::getline(in, cell, '|')) cells.push_back(Trim(cell));
  if (!cells.empty() && cells.back().empty()) cells.pop_back();  // after the last bar
  return cells;
}

std::string Unquoted(const std::string& s) {
  return s.size() >= 2 && s.front() == '`' && s.back() == '`' ? s.substr(1, s.size() - 2) : s;
}

double Number(const std::string& cell) {
  std::size_t used = 0;
  const std::string ascii = AsciiMinus(cell);
  const double value = std::stod(ascii, &used);
  EXPECT_EQ(used, ascii.size()) << "not a number: '" << cell << "'";
  return value;
}

struct Row {
  int line = 0;
  std::vector<std::string> cells;
};

// The rows of the table whose header starts "| q | Joint |".
std::vector<Row> JointRows() {
  std::ifstream file(kJointsDoc);
  EXPECT_TRUE(file.good()) << kJointsDoc;
  std::vector<Row> rows;
  std::string line;
  bool in_table = false;
  for (int n = 1; std::getline(file, line); ++n) {
    const std::vector<std::string> cells = Cells(line);
    if (!in_table) {
      in_table = cells.size() >= 2 && cells[0] == "q" && cells[1] == "Joint";
      continue;
    }
    if (line.empty() || line[0] != '|') break;
    if (cells.front().find_first_not_of("-: ") == std::string::npos) continue;  // |---|
    rows.push_back({n, cells});
  }
  return rows;
}

class JointsDocTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { model_ = new RobotModel(RobotModel::LoadFile(kNaoUrdf)); }
  static void TearDownTestSuite() { delete model_; }
  const RobotModel& m() const { return *model_; }

  // Where a point named in the "Measured" column is, for dof's joint and limb.
  Eigen::Vector3d Probe(const Kinematics& kin, int dof, int tip, const std::string& name) const {
    const int child = m().dof_joint(dof).child_link;
    const auto at = [&](int link, const Eigen::Vector3d& p_L) {
      return Eigen::Vector3d(kin.X_WL[static_cast<std::size_t>(link)] * p_L);
    };
    if (name == "fist") return at(tip, Eigen::Vector3d::Zero());
    if (name == "toe") return at(tip, Eigen::Vector3d(0.10, 0.0, 0.0));
    if (name == "face") return at(tip, Eigen::Vector3d(0.05, 0.0, 0.0));
    if (name == "top") return at(child, Eigen::Vector3d(0.0, 0.0, 0.05));
    if (name == "left edge") return at(child, Eigen::Vector3d(0.0, 0.05, 0.0));
    ADD_FAILURE() << "unknown point '" << name << "'";
    return Eigen::Vector3d::Zero();
  }

  static RobotModel* model_;
};
RobotModel* JointsDocTest::model_ = nullptr;

TEST_F(JointsDocTest, EveryRevoluteJointHasOneRowInDofOrder) {
  const std::vector<Row> rows = JointRows();
  ASSERT_EQ(static_cast<int>(rows.size()), m().num_dofs()) << kJointsDoc;
  for (int dof = 0; dof < m().num_dofs(); ++dof) {
    const Row& row = rows[static_cast<std::size_t>(dof)];
    ASSERT_EQ(row.cells.size(), 9u) << "line " << row.line;
    EXPECT_EQ(Number(row.cells[0]), static_cast<double>(dof)) << "line " << row.line;
    EXPECT_EQ(Unquoted(row.cells[1]), m().dof_name(dof)) << "line " << row.line;
    EXPECT_FALSE(row.cells[4].empty()) << "line " << row.line << ": no words";
  }
}

TEST_F(JointsDocTest, LimbAxisLimitsAndGuardAngleMatchTheModelAndPose) {
  Eigen::VectorXd guard;
  ASSERT_TRUE(NamedPose(m(), "guard", &guard));
  const std::vector<Row> rows = JointRows();
  ASSERT_EQ(static_cast<int>(rows.size()), m().num_dofs());
  for (int dof = 0; dof < m().num_dofs(); ++dof) {
    const Row& row = rows[static_cast<std::size_t>(dof)];
    ASSERT_EQ(row.cells.size(), 9u);
    const Joint& joint = m().dof_joint(dof);
    const std::string where = "line " + std::to_string(row.line) + " (" + joint.name + ")";
    LimbId limb;
    ASSERT_TRUE(ParseLimbName(row.cells[2], &limb)) << where << ": limb '" << row.cells[2] << "'";
    const std::vector<int>& dofs = m().limb(limb).dofs;
    EXPECT_NE(std::find(dofs.begin(), dofs.end(), dof), dofs.end()) << where << ": not in " << row.cells[2];
    // "(x, y, z)"
    std::string axis = row.cells[3];
    ASSERT_TRUE(axis.size() > 2 && axis.front() == '(' && axis.back() == ')') << where << ": axis '" << axis << "'";
    axis = axis.substr(1, axis.size() - 2);
    std::stringstream parts(axis);
    std::string part;
    for (int i = 0; i < 3; ++i) {
      ASSERT_TRUE(std::getline(parts, part, ',')) << where << ": axis '" << row.cells[3] << "'";
      EXPECT_NEAR(Number(Trim(part)), joint.axis_J[i], kAxisTolerance) << where << " axis[" << i << "]";
    }
    EXPECT_FALSE(std::getline(parts, part, ',')) << where << ": more than 3 axis components";
    EXPECT_NEAR(Number(row.cells[6]), Deg(joint.lower_rad), kDegreeTolerance) << where << " lower";
    EXPECT_NEAR(Number(row.cells[7]), Deg(joint.upper_rad), kDegreeTolerance) << where << " upper";
    EXPECT_NEAR(Number(row.cells[8]), Deg(guard[dof]), kDegreeTolerance) << where << " guard";
  }
}

// "`fist` -z": moving the joint alone by +0.1 rad from the zero pose moves
// that point mostly along -z of the torso frame.
TEST_F(JointsDocTest, MeasuredDirectionIsWhatThePositiveAngleDoes) {
  const std::vector<Row> rows = JointRows();
  ASSERT_EQ(static_cast<int>(rows.size()), m().num_dofs());
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m().num_dofs());
  const Kinematics before = ForwardKinematics(m(), zero);
  for (int dof = 0; dof < m().num_dofs(); ++dof) {
    const Row& row = rows[static_cast<std::size_t>(dof)];
    ASSERT_EQ(row.cells.size(), 9u);
    const std::string where = "line " + std::to_string(row.line) + " (" + m().dof_name(dof) + ")";
    LimbId limb;
    ASSERT_TRUE(ParseLimbName(row.cells[2], &limb)) << where;
    const int tip = m().limb(limb).tip_link;
    // "`point` ±axis"
    const std::string measured = AsciiMinus(row.cells[5]);
    const std::size_t close = measured.find('`', 1);
    ASSERT_TRUE(measured.size() > 3 && measured[0] == '`' && close != std::string::npos) << where << ": '" << measured << "'";
    const std::string point = measured.substr(1, close - 1);
    const std::string direction = Trim(measured.substr(close + 1));
    ASSERT_EQ(direction.size(), 2u) << where << ": direction '" << direction << "'";
    ASSERT_TRUE(direction[0] == '+' || direction[0] == '-') << where;
    const int axis = static_cast<int>(std::string("xyz").find(direction[1]));
    ASSERT_GE(axis, 0) << where << ": direction '" << direction << "'";

    Eigen::VectorXd q = zero;
    q[dof] = kProbeStepRad;
    const Kinematics after = ForwardKinematics(m(), q);
    const Eigen::Vector3d move = Probe(after, dof, tip, point) - Probe(before, dof, tip, point);
    int largest = 0;
    move.cwiseAbs().maxCoeff(&largest);
    EXPECT_GT(move.norm(), kMinProbeMoveM) << where << ": the point hardly moves";
    EXPECT_EQ(largest, axis) << where << ": moves by " << move.transpose();
    EXPECT_EQ(move[axis] > 0.0, direction[0] == '+') << where << ": moves by " << move.transpose();
  }
}

}  // namespace
}  // namespace naobox::robots
