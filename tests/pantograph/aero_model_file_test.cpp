// Reading and writing the built-in model's parameter file.
#include "pantopt/pantograph/aero_model_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "pantopt/core/error.hpp"
#include "support/temp_dir.hpp"
#include "support/text_files.hpp"

namespace pantopt::pantograph {
namespace {

const std::string kCommitted = std::string(PANTOPT_DATA_DIR) + "/models/reduced-350.toml";

using test_support::read_text;

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = test_support::process_temp_dir().file(name);
  std::ofstream(path) << text;
  return path;
}

void expect_error_mentions(const std::string& path, const std::string& words) {
  try {
    load_aero_model_parameters(path);
    FAIL() << "expected pantopt::Error for " << path;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(AeroModelFile, SaveThenLoadIsExact) {
  const AeroModelParameters p = load_aero_model_parameters(kCommitted);
  const std::string path = test_support::process_temp_dir().file("pantopt-model-roundtrip.toml");
  save_aero_model_parameters(p, path, "round trip\nsecond line");
  EXPECT_EQ(read_text(path).rfind("# round trip\n# second line\n", 0), 0u);
  const AeroModelParameters q = load_aero_model_parameters(path);
  EXPECT_EQ(q.canonical_text(), p.canonical_text());
  EXPECT_EQ(q.pack(), p.pack());
}

TEST(AeroModelFile, MissingKeyIsNamed) {
  std::string text = read_text(kCommitted);
  const auto at = text.find("\noffset_deg");
  ASSERT_NE(at, std::string::npos);
  text.replace(at + 1, 10, "offset_rad");
  expect_error_mentions(write_temp("pantopt-model-missing.toml", text), "offset_deg");
}

TEST(AeroModelFile, NonPositiveAreaIsRejected) {
  AeroModelParameters p = load_aero_model_parameters(kCommitted);
  p.baffle[index(Direction::upstream)].effective_area_m2 = -0.01;
  const std::string path = test_support::process_temp_dir().file("pantopt-model-negative.toml");
  save_aero_model_parameters(p, path, "");
  expect_error_mentions(path, "baffle.upstream.effective_area_m2");
}

TEST(AeroModelFile, DragCrisisMustLowerTheDrag) {
  AeroModelParameters p = load_aero_model_parameters(kCommitted);
  p.frame_cd.supercritical_cd = 1.5;
  const std::string path = test_support::process_temp_dir().file("pantopt-model-crisis.toml");
  save_aero_model_parameters(p, path, "");
  expect_error_mentions(path, "frame.subcritical_cd");
}

TEST(AeroModelFile, SyntaxErrorIsReportedWithTheFile) {
  expect_error_mentions(write_temp("pantopt-model-syntax.toml", "name = \"x\"\ngeometry = = 3\n"),
                        "line 2");
}

}  // namespace
}  // namespace pantopt::pantograph
