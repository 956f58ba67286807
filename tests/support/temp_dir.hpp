// TempDir: a fresh directory under the system's temporary folder, removed with its contents when
// the object goes out of scope. For tests that need real files (stores, campaign files, scripts).
//
//   TempDir dir;
//   ResultsStore store(dir.file("study.db"));
//   dir.write("loads.json", R"({"panhead": {"Fz_N": 10}})");
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace pantopt::test_support {

class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "pantopt-test") {
    std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
    if (::mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

  // Writes `text` to `name` (creating sub-folders) and returns the file's path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path target = path_ / name;
    std::filesystem::create_directories(target.parent_path());
    std::ofstream(target) << text;
    return target.string();
  }

 private:
  std::filesystem::path path_;
};

// One TempDir for the whole test process, removed when it exits: for file-scope helpers whose
// files must outlive the call that writes them.
inline const TempDir& process_temp_dir() {
  static const TempDir dir;
  return dir;
}

}  // namespace pantopt::test_support
