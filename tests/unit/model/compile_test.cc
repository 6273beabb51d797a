// Semantic checks of model::Compile on bad model files, run through `flexdyn-cli validate`:
// each class of error gets a diagnostic with file, line, field path and a hint, exit status 1,
// and no crash. (Syntax, type, unit, name and size errors are the reader's: tests/unit/io.)
#include <gtest/gtest.h>

#include <regex>

#include "test_paths.h"

namespace flexdyn::test {
namespace {

struct BadCase {
  const char* file;
  const char* field;    // expected field path in the diagnostic
  const char* message;  // expected words of the message
  bool needs_line;      // the diagnostic must carry file:line:col
};

class CompileDiagnostics : public ::testing::TestWithParam<BadCase> {};

TEST_P(CompileDiagnostics, ValidateReportsFileLineFieldAndFails) {
  const BadCase& c = GetParam();
  const std::string path = SourcePath(std::string("tests/unit/model/data/") + c.file);
  std::string output;
  EXPECT_EQ(RunCli("validate " + path, &output), 1) << output;
  EXPECT_NE(output.find(c.field), std::string::npos) << output;
  EXPECT_NE(output.find(c.message), std::string::npos) << output;
  EXPECT_EQ(output.find("\nok"), std::string::npos) << output;
  if (c.needs_line) {
    const std::regex located(std::string(c.file) + ":[0-9]+:[0-9]+: error: ");
    EXPECT_TRUE(std::regex_search(output, located)) << output;
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllClasses, CompileDiagnostics,
    ::testing::Values(
        BadCase{"disconnected.yaml", "bodies[lonely]", "not connected", true},
        BadCase{"non_pd_mass.yaml", "bodies[bus].inertia", "not physically realizable", true},
        BadCase{"contradictory_loop.yaml", "hinges[", "contradict each other", true},
        BadCase{"q_on_inertial.yaml", "hinges[backwards].q.body", "must be on a body", true},
        BadCase{"first_hinge_not_inertial.yaml", "hinges[ab].p.body", "first hinge must", true},
        BadCase{"spring_on_quaternion.yaml", "coordinates.theta2.spring.table", "linear springs only", true},
        BadCase{"singular_initial_euler.yaml", "coordinates.theta2", "singularity", true}));

}  // namespace
}  // namespace flexdyn::test
