// Text files for tests: read a whole file as it is on disk (an empty string when it cannot be
// read, so an assertion on the text fails with the text shown).
//
//   EXPECT_EQ(read_text(dir.path() / "runs/p1/args.txt"), "4.75\nupstream\n350\n");
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace pantopt::test_support {

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace pantopt::test_support
