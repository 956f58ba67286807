// libFuzzer target: a campaign file (TOML text) through parse_campaign_spec(). A campaign file
// either parses or raises pantopt::Error; anything else (a crash, a sanitizer report, another
// exception) is a finding. Relative paths in the text resolve against an empty directory.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "pantopt/core/error.hpp"
#include "pantopt/doe/campaign/campaign_spec.hpp"

namespace {

const std::string& campaign_dir() {
  static const std::string dir = [] {
    const auto path = std::filesystem::temp_directory_path() / "pantopt-fuzz-campaign";
    std::filesystem::create_directories(path);
    return path.string();
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const pantopt::doe::CampaignSpec spec =
        pantopt::doe::parse_campaign_spec(text, "fuzz.toml", campaign_dir());
    if (spec.text != text) std::abort();  // the spec keeps the text it was read from
  } catch (const pantopt::Error&) {
  }
  return 0;
}
