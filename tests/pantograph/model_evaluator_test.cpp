// The `model` evaluator: outputs, speed scaling, bad inputs, fingerprint, default parameter path.
#include "pantopt/pantograph/model_evaluator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "pantopt/core/error.hpp"
#include "pantopt/pantograph/aero_model_file.hpp"
#include "pantopt/pantograph/component_loads.hpp"
#include "pantopt/pantograph/data_paths.hpp"
#include "support/temp_dir.hpp"

namespace pantopt::pantograph {
namespace {

const std::string kCommitted = std::string(PANTOPT_DATA_DIR) + "/models/reduced-350.toml";

ModelEvaluator committed_model() {
  return ModelEvaluator(load_aero_model_parameters(kCommitted), kCommitted);
}

TEST(ModelEvaluator, ReportsUpliftBaffleLiftAndAerodynamicOutputs) {
  const ModelEvaluator model = committed_model();
  const AeroModelParameters& p = model.model().parameters();
  const Evaluation e = model.evaluate({4.75, Direction::upstream, 350.0}, {"/tmp/run", "p1"});
  ASSERT_TRUE(e.ok()) << e.message;
  EXPECT_EQ(e.point.key(), DesignPoint({4.75, Direction::upstream, 350.0}).key());
  const double q_Pa = 0.5 * 1.225 * std::pow(350.0 / 3.6, 2);
  EXPECT_NEAR(e.outputs.at("q_Pa"), q_Pa, 1e-9);
  EXPECT_NEAR(e.outputs.at("alpha_eff_deg"),
              -4.75 + p.baffle[index(Direction::upstream)].offset_deg, 1e-12);
  EXPECT_NEAR(*e.uplift_N, e.outputs.at("no_baffle_uplift_N") + *e.baffle_lift_N, 1e-9);
  EXPECT_NEAR(e.outputs.at("strip_lift_N"), q_Pa * p.strips.lift_area_m2, 1e-9);
  EXPECT_GT(e.outputs.at("drag_N"), 1000.0);
  EXPECT_EQ(e.outputs.count("frame_uplift_N"), 1u);
  EXPECT_EQ(e.run_dir, "/tmp/run");
  EXPECT_FALSE(e.started_at.empty());
  EXPECT_FALSE(e.finished_at.empty());
}

TEST(ModelEvaluator, ComponentLoadsAreReturnedInTheStaticsInputForm) {
  const ModelEvaluator model = committed_model();
  const Evaluation e = model.evaluate({4.75, Direction::downstream, 350.0}, {});
  ASSERT_TRUE(e.ok()) << e.message;
  const ComponentLoads loads = parse_component_loads_json(e.components_json, "evaluation");
  EXPECT_NEAR(loads.at("baffles").Fz_N, *e.baffle_lift_N, 1e-9);
  EXPECT_NEAR(loads.at("panhead").Fz_N,
              e.outputs.at("strip_lift_N") + e.outputs.at("panhead_lift_N"), 1e-9);
  EXPECT_EQ(loads.count("upper_arm"), 1u);
  EXPECT_EQ(loads.count("balance_arm"), 0u);
}

TEST(ModelEvaluator, WithoutABaffleTheBaffleLiftIsZero) {
  const ModelEvaluator model = committed_model();
  for (Direction direction : kDirections) {
    const Evaluation e = model.evaluate({std::nullopt, direction, 350.0}, {});
    ASSERT_TRUE(e.ok()) << e.message;
    EXPECT_EQ(*e.baffle_lift_N, 0.0);
    EXPECT_EQ(e.outputs.count("alpha_eff_deg"), 0u);
    EXPECT_DOUBLE_EQ(*e.uplift_N, e.outputs.at("no_baffle_uplift_N"));
  }
}

TEST(ModelEvaluator, HeadAndBaffleForcesScaleWithDynamicPressure) {
  const ModelEvaluator model = committed_model();
  for (Direction direction : kDirections) {
    for (std::optional<double> angle :
         {std::optional<double>(-17.0), std::optional<double>(4.75), std::optional<double>(25.0)}) {
      const Evaluation fast = model.evaluate({angle, direction, 350.0}, {});
      const Evaluation slow = model.evaluate({angle, direction, 175.0}, {});
      ASSERT_TRUE(fast.ok() && slow.ok());
      EXPECT_NEAR(*slow.baffle_lift_N, *fast.baffle_lift_N / 4.0, 1e-12 * 200.0);
      EXPECT_NEAR(slow.outputs.at("q_Pa"), fast.outputs.at("q_Pa") / 4.0, 1e-9);
      EXPECT_NEAR(slow.outputs.at("panhead_drag_N"), fast.outputs.at("panhead_drag_N") / 4.0, 1e-9);
    }
  }
}

TEST(ModelEvaluator, PointsOutsideTheModelRangeAreFailedEvaluations) {
  const ModelEvaluator model = committed_model();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    DesignPoint point;
    const char* says;
  };
  for (const Case& c : {Case{{30.5, Direction::downstream, 350.0}, "angle"},
                        Case{{-31.0, Direction::upstream, 350.0}, "angle"},
                        Case{{nan, Direction::upstream, 350.0}, "angle"},
                        Case{{4.75, Direction::downstream, 0.0}, "speed"},
                        Case{{std::nullopt, Direction::downstream, -100.0}, "speed"},
                        Case{{4.75, Direction::upstream, nan}, "speed"}}) {
    Evaluation e;
    ASSERT_NO_THROW(e = model.evaluate(c.point, {}));
    EXPECT_EQ(e.status, EvaluationStatus::failed) << c.point.describe();
    EXPECT_FALSE(e.uplift_N.has_value());
    EXPECT_NE(e.message.find(c.says), std::string::npos) << e.message;
  }
  for (double edge : {-30.0, 30.0}) {
    EXPECT_TRUE(model.evaluate({edge, Direction::downstream, 350.0}, {}).ok());
  }
  // Far beyond any train's speed (the CLI and campaign files refuse it) the loads overflow: a
  // failed point saying so, never a non-finite number for the store to refuse.
  const Evaluation overflow = model.evaluate({0.0, Direction::downstream, 1e200}, {});
  EXPECT_EQ(overflow.status, EvaluationStatus::failed);
  EXPECT_FALSE(overflow.uplift_N.has_value());
  EXPECT_NE(overflow.message.find("not finite"), std::string::npos) << overflow.message;
}

// The timing (evaluations per second) is bench/model_gbench.cpp's: no timed assertion here.
TEST(ModelEvaluator, IsDeterministic) {
  const ModelEvaluator model = committed_model();
  const DesignPoint point{5.8, Direction::downstream, 300.0};
  const Evaluation first = model.evaluate(point, {});
  ASSERT_TRUE(first.ok()) << first.message;
  for (int i = 0; i < 1000; ++i) {
    const Evaluation again = model.evaluate(point, {});
    ASSERT_EQ(*again.uplift_N, *first.uplift_N);
    ASSERT_EQ(again.outputs, first.outputs);
    ASSERT_EQ(again.components_json, first.components_json);
  }
  EXPECT_EQ(*committed_model().evaluate(point, {}).uplift_N, *first.uplift_N);
}

TEST(ModelEvaluator, FingerprintNamesTheModelAndHashesItsParameters) {
  const ModelEvaluator model = committed_model();
  EXPECT_EQ(model.fingerprint().rfind("model:component-aero:", 0), 0u) << model.fingerprint();
  EXPECT_EQ(model.fingerprint(), committed_model().fingerprint());
  EXPECT_EQ(model.fingerprint(), make_model_evaluator(kCommitted)->fingerprint());

  AeroModelParameters changed = model.model().parameters();
  changed.stall_negative_deg *= 1.0 + 1e-12;
  EXPECT_NE(ModelEvaluator(changed, "changed").fingerprint(), model.fingerprint());
}

// Stores written by earlier releases resume only while this text stays the same: it hashes the
// default parameter values and the default geometry file's whole text (comments included).
TEST(ModelEvaluator, TheDefaultFingerprintIsThatOfEarlierReleases) {
  EXPECT_EQ(make_model_evaluator("")->fingerprint(), "model:component-aero:b1bb19aad335784d");
}

TEST(MakeModelEvaluator, EmptyPathLoadsTheDefaultSetFromTheDataDirectory) {
  ASSERT_EQ(std::getenv("PANTOPT_DATA_DIR"), nullptr);
  EXPECT_EQ(default_model_parameters_path(), kCommitted);
  EXPECT_EQ(make_model_evaluator("")->fingerprint(), committed_model().fingerprint());
}

TEST(MakeModelEvaluator, EnvironmentOverridesTheDataDirectory) {
  const std::filesystem::path dir =
      std::filesystem::path(test_support::process_temp_dir().file("pantopt-model-data"));
  std::filesystem::create_directories(dir / "models");
  std::filesystem::create_directories(dir / "pantographs");
  std::filesystem::copy_file(std::string(PANTOPT_DATA_DIR) + "/pantographs/generic-1600.toml",
                             dir / "pantographs" / "generic-1600.toml",
                             std::filesystem::copy_options::overwrite_existing);
  AeroModelParameters other = load_aero_model_parameters(kCommitted);
  other.name = "relocated";
  save_aero_model_parameters(other, (dir / "models" / "reduced-350.toml").string(), "test");
  ASSERT_EQ(setenv("PANTOPT_DATA_DIR", dir.c_str(), 1), 0);
  const std::string path = default_model_parameters_path();
  const std::string fingerprint = make_model_evaluator("")->fingerprint();
  unsetenv("PANTOPT_DATA_DIR");
  EXPECT_EQ(path, (dir / "models" / "reduced-350.toml").string());
  EXPECT_EQ(fingerprint.rfind("model:relocated:", 0), 0u) << fingerprint;
}

TEST(MakeModelEvaluator, MissingParameterFileIsAnErrorNamingIt) {
  const std::string path =
      test_support::process_temp_dir().file("pantopt-model-no-such-model.toml");
  try {
    make_model_evaluator(path);
    FAIL() << "expected pantopt::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pantopt::pantograph
