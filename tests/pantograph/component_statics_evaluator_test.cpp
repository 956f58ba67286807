#include "pantopt/pantograph/component_statics_evaluator.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "pantopt/core/command_evaluator.hpp"
#include "pantopt/core/error.hpp"
#include "support/scratch_dir.hpp"

namespace pantopt::pantograph {
namespace {

using test_support::ScratchDir;

const DesignPoint kPoint{4.75, Direction::upstream, 350.0};

// A command printing `json`, wrapped in the statics of `geometry_path` (empty: the default frame).
Evaluation run(const std::string& json, const ScratchDir& dir,
               const std::string& geometry_path = "") {
  CommandSettings s;
  s.argv = {dir.script("eval.sh", "echo '" + json + "'\n")};
  s.campaign_dir = dir.path().string();
  s.timeout_s = 20.0;
  ComponentStaticsEvaluator evaluator(std::make_unique<CommandEvaluator>(s), geometry_path);
  return evaluator.evaluate(kPoint, {dir / "runs/p1", "p1"});
}

TEST(ComponentStaticsEvaluator, ComponentLoadsAloneGoThroughTheMultibodyStatics) {
  ScratchDir dir;
  const Evaluation e = run(
      R"({"components": {"panhead": {"Fz_N": 10}, "baffles": {"Fz_N": 2.5, "Fx_N": 40}}})", dir);
  ASSERT_TRUE(e.ok()) << e.message;
  // Lift on panhead-borne components reaches the contact 1:1; their drag goes into the wire.
  EXPECT_NEAR(*e.uplift_N, 12.5, 1e-9);
}

TEST(ComponentStaticsEvaluator, ThePipelinesOwnUpliftIsKeptAndTheStaticsFigureBesideIt) {
  ScratchDir dir;
  const Evaluation e =
      run(R"({"uplift_N": 12.5, "drag_N": 40, "components": {"panhead": {"Fz_N": 1.5}}})", dir);
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_EQ(*e.uplift_N, 12.5);
  EXPECT_EQ(e.outputs,
            (std::map<std::string, double>{{"drag_N", 40.0}, {"statics_uplift_N", 1.5}}));
}

TEST(ComponentStaticsEvaluator, UnknownComponentsFailTheEvaluationNamingThem) {
  ScratchDir dir;
  const Evaluation e = run(R"({"components": {"pantograph_roof": {"Fz_N": 1}}})", dir);
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_FALSE(e.uplift_N.has_value());
  EXPECT_NE(e.message.find("multibody statics"), std::string::npos) << e.message;
  EXPECT_NE(e.message.find("pantograph_roof"), std::string::npos) << e.message;
}

TEST(ComponentStaticsEvaluator, UnusableLoadsFailOnceTheAttemptsAreOverWithoutAnotherRun) {
  ScratchDir dir;
  CommandSettings s;
  s.argv = {dir.script("eval.sh",
                       "echo run >> runs.log\n"
                       "echo '{\"components\": {\"roof\": {\"Fz_N\": 1}}}'\n")};
  s.campaign_dir = dir.path().string();
  s.retries = 2;
  ComponentStaticsEvaluator evaluator(std::make_unique<CommandEvaluator>(s), "");
  const Evaluation e = evaluator.evaluate(kPoint, {dir / "runs/p1", "p1"});
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_EQ(e.attempt, 1);
  EXPECT_EQ(test_support::read_text(dir.path() / "runs/p1/runs.log"), "run\n");
  EXPECT_NE(e.message.find("multibody statics"), std::string::npos) << e.message;
}

TEST(ComponentStaticsEvaluator, FailuresAndPlainUpliftsPassThrough) {
  ScratchDir dir;
  const Evaluation plain = run(R"({"uplift_N": 3.5})", dir);
  ASSERT_TRUE(plain.ok()) << plain.message;
  EXPECT_EQ(*plain.uplift_N, 3.5);
  EXPECT_TRUE(plain.outputs.empty());
  const Evaluation garbage = run("not json", dir);
  EXPECT_EQ(garbage.status, EvaluationStatus::failed);
  EXPECT_EQ(garbage.message.find("multibody"), std::string::npos) << garbage.message;
}

TEST(ComponentStaticsEvaluator, FingerprintIsTheInnerOnePlusAGivenGeometry) {
  ScratchDir dir;
  CommandSettings s;
  s.argv = {"/bin/true"};
  const std::string inner = CommandEvaluator(s).fingerprint();
  EXPECT_EQ(ComponentStaticsEvaluator(std::make_unique<CommandEvaluator>(s), "").fingerprint(),
            inner);
  EXPECT_EQ(
      ComponentStaticsEvaluator(std::make_unique<CommandEvaluator>(s), "/g.toml").fingerprint(),
      inner + ";geometry=/g.toml");
  // The text stores of earlier releases hold for this command: they resume only while it stays.
  EXPECT_EQ(
      ComponentStaticsEvaluator(std::make_unique<CommandEvaluator>(s), "/g.toml").fingerprint(),
      "command:argv=[\"/bin/true\"];directions=downstream:downstream,upstream:upstream;"
      "result_file=;geometry=/g.toml");
  EXPECT_THROW(ComponentStaticsEvaluator(nullptr, ""), Error);
}

TEST(ComponentStaticsEvaluator, AMissingGeometryFailsTheEvaluationSayingWhy) {
  ScratchDir dir;
  const Evaluation e =
      run(R"({"components": {"panhead": {"Fz_N": 10}}})", dir, dir / "missing.toml");
  EXPECT_EQ(e.status, EvaluationStatus::failed);
  EXPECT_NE(e.message.find("missing.toml"), std::string::npos) << e.message;
}

}  // namespace
}  // namespace pantopt::pantograph
