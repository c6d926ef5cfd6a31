// naobox bound: the arm's momentum bound maximised over its configurations,
// as JSON, and its bad input (exit 2, one line naming the option).
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "naobox/scenarios/commands.h"

namespace naobox::scenarios {
namespace {

const std::string kNao = std::string(NAOBOX_SOURCE_DIR) + "/robots/nao/nao.urdf";

int Bound(std::vector<std::string> args, std::string* out, std::string* err) {
  args.insert(args.begin(), {"naobox", "bound"});
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());
  std::ostringstream o, e;
  const int status = RunCommandLine(static_cast<int>(argv.size()), argv.data(), o, e);
  *out = o.str();
  *err = e.str();
  return status;
}

TEST(BoundCommand, GivesTheArmsBoundAndTheConfigurationThatAttainsIt) {
  std::string out, err;
  ASSERT_EQ(Bound({kNao, "--limb", "RArm", "--direction", "x", "--samples", "512", "--json"}, &out, &err), kExitOk)
      << err;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["limb"], "RArm");
  EXPECT_EQ(j["configuration_deg"].size(), 5u);  // the arm's five joints
  // More than any strike measured so far (0.18 kg m/s), less than the whole
  // arm's mass (0.3 kg) at its fastest joint times its reach.
  EXPECT_GT(j["bound_kg_m_s"].get<double>(), 0.3);
  EXPECT_LT(j["bound_kg_m_s"].get<double>(), 2.0);
  EXPECT_EQ(j["striking_point"], "r_fist");
}

TEST(BoundCommand, BadInputIsOneLineAndExitTwo) {
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  for (const Case& c : {Case{{kNao, "--limb", "Rarm"}, "--limb: unknown limb 'Rarm' (did you mean 'RArm'?)"},
                        Case{{kNao, "--direction", "forward"}, "--direction: expected x, y, z"},
                        Case{{kNao, "--direction", "0,0,0"}, "--direction: expected x, y, z"},
                        Case{{kNao, "--samples", "0"}, "--samples: must be in [1, 1000000]"},
                        Case{{"/nonexistent.urdf"}, "/nonexistent.urdf"}}) {
    std::string out, err;
    EXPECT_EQ(Bound(c.args, &out, &err), kExitBadInput) << c.message;
    EXPECT_NE(err.find(c.message), std::string::npos) << err;
    EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
    EXPECT_TRUE(out.empty());
  }
}

}  // namespace
}  // namespace naobox::scenarios
