// ScratchDir: a TempDir with helpers for pipelines: `dir / "name"` and small executable /bin/sh
// scripts.
#pragma once

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "support/temp_dir.hpp"
#include "support/text_files.hpp"

namespace pantopt::test_support {

class ScratchDir : public TempDir {
 public:
  std::string operator/(const std::string& name) const { return file(name); }

  // An executable /bin/sh script with `body` after the #! line.
  std::string script(const std::string& name, const std::string& body) const {
    const std::string path = write(name, "#!/bin/sh\n" + body);
    ::chmod(path.c_str(), 0755);
    return path;
  }
};

}  // namespace pantopt::test_support
