// The paper's campaign file (data/campaigns/paper-350.toml: the built-in model, 110-180 N, 80 N)
// under another name and store, with other [problem] lines, for end-to-end tests of campaigns.
//
//   work.write("two.toml", paper_campaign("two", "speed_kmh = [300, 380]"));
//   const json run = run_json(work, "two.toml");   // store two.db
#pragma once

#include <regex>
#include <string>

#include "support/text_files.hpp"

namespace pantopt::test_support {

inline std::string paper_campaign(const std::string& name, const std::string& speed_line,
                                  const std::string& window_line = "window_N = [110, 180]",
                                  const std::string& static_line = "static_uplift_N = 80") {
  std::string text = read_text(std::string(PANTOPT_DATA_DIR) + "/campaigns/paper-350.toml");
  text = std::regex_replace(text, std::regex("name = \"paper-350\""), "name = \"" + name + "\"");
  text = std::regex_replace(text, std::regex("paper-350\\.db"), name + ".db");
  text = std::regex_replace(text, std::regex("speed_kmh = 350"), speed_line);
  text = std::regex_replace(text, std::regex("window_N = \\[110, 180\\]"), window_line);
  text = std::regex_replace(text, std::regex("static_uplift_N = 80"), static_line);
  return text;
}

}  // namespace pantopt::test_support
