// Unit tests of core/model/load_function.{h,cc}: LoadFunction::NextJumpTime, the stop times the
// simulator lands on. Reference: the edges of each function written out by hand.
#include "core/model/load_function.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace flexdyn {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// Walks NextJumpTime from t = 0 and returns the first `max` edges.
std::vector<double> Edges(const LoadFunction& f, int max) {
  std::vector<double> edges;
  double t = 0.0;
  while (static_cast<int>(edges.size()) < max) {
    t = f.NextJumpTime(t);
    if (t == kNever) break;
    edges.push_back(t);
  }
  return edges;
}

TEST(LoadFunctionTest, PulseTrainEdges) {
  LoadFunctionSpec spec;
  spec.kind = LoadFunctionSpec::Kind::kPulseTrain;
  spec.amplitude = 2.0;
  spec.start = 0.5;
  spec.width = 0.25;
  spec.period = 1.0;
  spec.count = 3;
  const std::vector<double> expected = {0.5, 0.75, 1.5, 1.75, 2.5, 2.75};
  EXPECT_EQ(Edges(LoadFunction(spec), 10), expected);
  // From inside a pulse and between pulses.
  EXPECT_EQ(LoadFunction(spec).NextJumpTime(1.6), 1.75);
  EXPECT_EQ(LoadFunction(spec).NextJumpTime(1.75), 2.5);
  // The value jumps where the edges are: on before, off after each fall.
  const LoadFunction f(spec);
  EXPECT_EQ(f.Value(0.5), 2.0);
  EXPECT_EQ(f.Value(0.75), 0.0);
  // Unlimited train: edges go on; single pulse: two edges.
  spec.count = 0;
  EXPECT_EQ(Edges(LoadFunction(spec), 8).size(), 8u);
  EXPECT_EQ(LoadFunction(spec).NextJumpTime(100.6), 100.75);
  spec.period = 0.0;
  spec.count = 1;
  const std::vector<double> single = {0.5, 0.75};
  EXPECT_EQ(Edges(LoadFunction(spec), 10), single);
  // Zero amplitude: no jumps.
  spec.amplitude = 0.0;
  EXPECT_TRUE(Edges(LoadFunction(spec), 10).empty());
}

TEST(LoadFunctionTest, StepAndContinuousFunctions) {
  LoadFunctionSpec step;
  step.kind = LoadFunctionSpec::Kind::kStep;
  step.before = 0.0;
  step.after = 1.0;
  step.time = 2.0;
  EXPECT_EQ(Edges(LoadFunction(step), 10), std::vector<double>{2.0});
  step.after = 0.0;  // no change of value
  EXPECT_TRUE(Edges(LoadFunction(step), 10).empty());
  LoadFunctionSpec constant;
  constant.value = 3.0;
  EXPECT_TRUE(Edges(LoadFunction(constant), 10).empty());
}

}  // namespace
}  // namespace flexdyn
