// Tests core/io/state_file.cc (the --state FILE of the linear-analysis commands). References:
// hand-written state files whose values and shapes are known by construction.
#include "core/io/state_file.h"

#include <gtest/gtest.h>

#include <fstream>

#include "test_paths.h"

namespace flexdyn::io {
namespace {

TEST(StateFileTest, ReadsOneRowOrOneColumn) {
  const std::string row = test::ScratchPath("state_row.txt");
  const std::string column = test::ScratchPath("state_column.csv");
  std::ofstream(row) << "0.01 0.02 0.03 0.1 0.2 0.3\n";
  std::ofstream(column) << "# state\n0.01\n0.02\n0.03\n0.1\n0.2\n0.3\n";
  Eigen::VectorXd expected(6);
  expected << 0.01, 0.02, 0.03, 0.1, 0.2, 0.3;
  for (const std::string& path : {row, column}) {
    Diagnostics d;
    Eigen::VectorXd x;
    ASSERT_TRUE(ReadStateFile(path, 6, SourceLoc{"/models/chain.yaml"}, "--state", &x, &d)) << d.FormatAll();
    EXPECT_EQ(x, expected) << path;
    EXPECT_EQ(d.items().size(), 0u);
  }
}

TEST(StateFileTest, WrongShapeOrMissingFileIsAnError) {
  const std::string path = test::ScratchPath("state_matrix.txt");
  std::ofstream(path) << "1 2\n3 4\n5 6\n";
  Diagnostics d;
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 7.0);
  EXPECT_FALSE(ReadStateFile(path, 6, SourceLoc{"/models/chain.yaml"}, "--state", &x, &d));
  ASSERT_EQ(d.num_errors(), 1) << d.FormatAll();
  EXPECT_EQ(Diagnostics::Format(d.items()[0]),
            path + ": error: --state: needs one row or column of 6 values (the model's states, in "
                   "the order of the `flexdyn-cli simulate` columns after t), got 3 x 2");
  EXPECT_EQ(x, Eigen::VectorXd::Constant(1, 7.0));  // unchanged
  Diagnostics d2;
  EXPECT_FALSE(ReadStateFile(test::ScratchPath("no_such_state.txt"), 6, SourceLoc{"/models/chain.yaml"},
                             "--state", &x, &d2));
  ASSERT_EQ(d2.num_errors(), 1) << d2.FormatAll();
  EXPECT_EQ(d2.items()[0].loc.file, "/models/chain.yaml");
  EXPECT_NE(d2.items()[0].message.find("cannot open side file"), std::string::npos);
}

}  // namespace
}  // namespace flexdyn::io
