// Tests core/io/results_csv.cc. References: hand-written CSV text whose values are known exactly,
// and closed-form norms/drifts (3-4-12 -> 13, a 1e-6 step on a known initial value).
#include "core/io/results_csv.h"

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <fstream>

#include "test_paths.h"

namespace flexdyn::io {
namespace {

TEST(ResultsCsvTest, ParsesHeaderRowsCommentsAndExtraColumns) {
  const std::string text =
      "# written by a test\n"
      "t, H_x ,H_y,H_z,hinge.boom.theta1,unknown_extra\r\n"
      "\n"
      "0,1.5,-2e-3,+3,nan,\n"
      "0.25,1.25,0,3,0.5,7\n"
      "0.5,-nan,inf,-inf,1e300,-0\n";  // what std::ostream writes for non-finite values
  Diagnostics diagnostics;
  const std::optional<ResultsTable> table = ParseResultsCsv(text, "mem.csv", &diagnostics);
  ASSERT_TRUE(table.has_value()) << diagnostics.FormatAll();
  EXPECT_EQ(diagnostics.num_errors(), 0);
  EXPECT_EQ(table->num_columns(), 6);
  EXPECT_EQ(table->num_rows(), 3);
  EXPECT_EQ(table->names()[1], "H_x");  // trimmed
  EXPECT_EQ(table->column("t")[1], 0.25);
  EXPECT_EQ(table->column("H_x")[0], 1.5);
  EXPECT_EQ(table->column("H_y")[0], -2e-3);
  EXPECT_EQ(table->column("H_z")[0], 3.0);
  EXPECT_TRUE(std::isnan(table->column("hinge.boom.theta1")[0]));
  EXPECT_TRUE(std::isnan(table->column("unknown_extra")[0]));  // empty cell
  EXPECT_EQ(table->column("unknown_extra")[1], 7.0);
  EXPECT_TRUE(std::isnan(table->column("H_x")[2]));
  EXPECT_EQ(table->column("H_y")[2], HUGE_VAL);
  EXPECT_EQ(table->column("H_z")[2], -HUGE_VAL);
  EXPECT_EQ(table->FindColumn("L_x"), -1);
  EXPECT_THROW(table->column("L_x"), std::out_of_range);
}

TEST(ResultsCsvTest, ReportsBadCellsAndShortRowsWithLineAndColumn) {
  const std::string text = "t,energy\n0,1\n0.1,abc\n0.2\n";
  Diagnostics diagnostics;
  EXPECT_FALSE(ParseResultsCsv(text, "bad.csv", &diagnostics).has_value());
  ASSERT_EQ(diagnostics.num_errors(), 2) << diagnostics.FormatAll();
  const Diagnostic& bad_cell = diagnostics.items()[0];
  EXPECT_EQ(bad_cell.loc.file, "bad.csv");
  EXPECT_EQ(bad_cell.loc.line, 3);
  EXPECT_EQ(bad_cell.loc.column, 5);
  EXPECT_EQ(bad_cell.field, "energy");
  EXPECT_EQ(diagnostics.items()[1].loc.line, 4);
}

TEST(ResultsCsvTest, RejectsEmptyFileAndRepeatedNames) {
  Diagnostics empty;
  EXPECT_FALSE(ParseResultsCsv("# only a comment\n", "e.csv", &empty).has_value());
  EXPECT_EQ(empty.num_errors(), 1);
  Diagnostics repeated;
  EXPECT_FALSE(ParseResultsCsv("t,x,x\n0,1,2\n", "r.csv", &repeated).has_value());
  EXPECT_EQ(repeated.num_errors(), 1);
}

TEST(ResultsCsvTest, ParsingIgnoresTheCLocale) {
  // A Qt application calls setlocale(LC_ALL, ""); under a German locale strtod would stop at '.'.
  const char* previous = std::setlocale(LC_NUMERIC, nullptr);
  const std::string saved = previous ? previous : "C";
  const bool switched = std::setlocale(LC_NUMERIC, "de_DE.UTF-8") != nullptr;
  Diagnostics diagnostics;
  const auto table = ParseResultsCsv("t\n0.5\n", "l.csv", &diagnostics);
  std::setlocale(LC_NUMERIC, saved.c_str());
  ASSERT_TRUE(table.has_value());
  EXPECT_EQ(table->column("t")[0], 0.5);
  if (!switched) GTEST_SKIP() << "de_DE.UTF-8 locale not installed; parsed in the C locale only";
}

TEST(ResultsCsvTest, ReadsFileAndReportsMissingFile) {
  const std::string path = flexdyn::test::ScratchPath("results_csv_test.csv");
  {
    std::ofstream out(path);
    out << "t,energy\n0,2\n1,2.5\n";
  }
  Diagnostics diagnostics;
  const auto table = ReadResultsCsv(path, &diagnostics);
  ASSERT_TRUE(table.has_value()) << diagnostics.FormatAll();
  EXPECT_EQ(table->column("energy")[1], 2.5);

  Diagnostics missing;
  EXPECT_FALSE(ReadResultsCsv(path + ".does-not-exist", &missing).has_value());
  EXPECT_EQ(missing.num_errors(), 1);
}

TEST(ResultsCsvTest, TableConstructorChecksShapes) {
  EXPECT_THROW(ResultsTable({"a", "b"}, {{1.0}}), std::invalid_argument);
  EXPECT_THROW(ResultsTable({"a", "b"}, {{1.0}, {1.0, 2.0}}), std::invalid_argument);
  EXPECT_THROW(ResultsTable({"a", "a"}, {{1.0}, {2.0}}), std::invalid_argument);
}

TEST(ResultsCsvTest, RowNormMatchesPythagoreanQuadruple) {
  const std::vector<double> norm = CalcRowNorm({3.0, 0.0}, {4.0, -2.0}, {12.0, 0.0});
  ASSERT_EQ(norm.size(), 2u);
  EXPECT_DOUBLE_EQ(norm[0], 13.0);
  EXPECT_DOUBLE_EQ(norm[1], 2.0);
  EXPECT_THROW(CalcRowNorm({1.0}, {1.0, 2.0}, {1.0}), std::invalid_argument);
}

TEST(ResultsCsvTest, ChangeFromInitialIsRelativeUnlessStartIsZero) {
  const ChangeFromInitial rel = CalcChangeFromInitial({-4.0, -4.0 * (1.0 + 1e-6), -2.0});
  EXPECT_TRUE(rel.relative);
  EXPECT_EQ(rel.values[0], 0.0);
  EXPECT_NEAR(rel.values[1], -1e-6, 1e-15);  // divides by |y0|, keeps the sign of the change
  EXPECT_DOUBLE_EQ(rel.values[2], 0.5);

  const ChangeFromInitial abs = CalcChangeFromInitial({0.0, 3e-9});
  EXPECT_FALSE(abs.relative);
  EXPECT_DOUBLE_EQ(abs.values[1], 3e-9);
  EXPECT_TRUE(CalcChangeFromInitial({}).values.empty());
}

TEST(ResultsCsvTest, VectorDriftSeesARotationThatKeepsTheNorm) {
  // v0 = (2, 0, 0) rotated by 90 deg about z keeps |v| = 2 but |v - v0| = 2*sqrt(2).
  const ChangeFromInitial drift = CalcVectorDriftFromInitial({2.0, 0.0}, {0.0, 2.0}, {0.0, 0.0});
  EXPECT_TRUE(drift.relative);
  EXPECT_EQ(drift.values[0], 0.0);
  EXPECT_DOUBLE_EQ(drift.values[1], std::sqrt(2.0));
  const ChangeFromInitial norm_change = CalcChangeFromInitial(CalcRowNorm({2.0, 0.0}, {0.0, 2.0}, {0.0, 0.0}));
  EXPECT_DOUBLE_EQ(norm_change.values[1], 0.0);

  const ChangeFromInitial at_rest = CalcVectorDriftFromInitial({0.0, 3e-9}, {0.0, 4e-9}, {0.0, 0.0});
  EXPECT_FALSE(at_rest.relative);
  EXPECT_DOUBLE_EQ(at_rest.values[1], 5e-9);
}

}  // namespace
}  // namespace flexdyn::io

namespace flexdyn::io {
namespace {

// The incremental drifts of the live monitors equal the whole-run ones of flexdyn-plot, however
// the rows arrive.
TEST(ResultsDriftTest, AppendedDriftsEqualTheWholeRunOnes) {
  const std::vector<double> x = {1.0, 1.1, 0.9, 1.2, 1.0}, y = {0.0, 0.1, -0.2, 0.05, 0.3},
                            z = {2.0, 2.0, 2.1, 1.9, 2.05};
  const ChangeFromInitial whole = CalcVectorDriftFromInitial(x, y, z);
  std::vector<double> norm, norm_drift, vector_drift, all;
  for (size_t first : {size_t{0}, size_t{2}, size_t{4}}) {
    std::vector<double> xs(x.begin(), x.begin() + std::min<size_t>(first + 2, x.size()));
    std::vector<double> ys(y.begin(), y.begin() + xs.size()), zs(z.begin(), z.begin() + xs.size());
    EXPECT_TRUE(AppendVectorDrift(xs, ys, zs, first, &norm, &norm_drift, &vector_drift));
    all.insert(all.end(), vector_drift.begin(), vector_drift.end());
  }
  ASSERT_EQ(all.size(), whole.values.size());
  for (size_t i = 0; i < all.size(); ++i) EXPECT_DOUBLE_EQ(all[i], whole.values[i]);
  std::vector<double> drift;
  const std::vector<double> e = {10.0, 10.5, 9.0};
  EXPECT_TRUE(AppendScalarDrift(e, 1, &drift));
  ASSERT_EQ(drift.size(), 2u);
  EXPECT_DOUBLE_EQ(drift[1], 0.1);
  // An initial value of zero: absolute drift.
  EXPECT_FALSE(AppendScalarDrift({0.0, 2.0}, 0, &drift));
  EXPECT_DOUBLE_EQ(drift[1], 2.0);
}

}  // namespace
}  // namespace flexdyn::io
