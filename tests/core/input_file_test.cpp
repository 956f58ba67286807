#include "pantopt/core/input_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "pantopt/core/error.hpp"
#include "support/temp_dir.hpp"

namespace pantopt {
namespace {

using test_support::TempDir;

std::string refusal(const std::string& path, const std::string& what) {
  try {
    read_input_file(path, what);
  } catch (const Error& e) {
    return e.what();
  }
  return "read";
}

TEST(InputFile, ReadsTheWholeFileByteForByteThroughASymlink) {
  TempDir dir;
  std::string text(200000, 'x');  // past one read() of 64 KiB
  text[7] = '\0';
  text.back() = '\n';
  const std::string path = dir.write("table.csv", text);
  EXPECT_EQ(read_input_file(path, "table"), text);
  std::filesystem::create_symlink(path, dir.file("link.csv"));
  EXPECT_EQ(read_input_file(dir.file("link.csv"), "table"), text);
  EXPECT_EQ(read_input_file(dir.write("empty.csv", ""), "table"), "");
}

TEST(InputFile, RefusesWhatIsNotARegularFileNamingIt) {
  TempDir dir;
  std::filesystem::create_directory(dir.file("folder"));
  EXPECT_EQ(refusal(dir.file("folder"), "campaign file"),
            "campaign file '" + dir.file("folder") + "' is a directory, not a regular file");
  EXPECT_EQ(refusal("/dev/null", "evaluations table"),
            "evaluations table '/dev/null' is a character device, not a regular file");
  // A FIFO without a writer: refused at once (a blocking open would wait for a writer for good).
  ASSERT_EQ(::mkfifo(dir.file("fifo").c_str(), 0644), 0);
  EXPECT_EQ(refusal(dir.file("fifo"), "geometry"),
            "geometry '" + dir.file("fifo") + "' is a FIFO, not a regular file");
  std::filesystem::create_symlink(dir.file("fifo"), dir.file("to-fifo"));
  EXPECT_EQ(refusal(dir.file("to-fifo"), "geometry"),
            "geometry '" + dir.file("to-fifo") + "' is a FIFO, not a regular file");
  EXPECT_EQ(
      refusal(dir.file("missing.toml"), "campaign file"),
      "campaign file '" + dir.file("missing.toml") + "' cannot be read: No such file or directory");
}

TEST(InputFile, NamesEveryKindOfFile) {
  EXPECT_EQ(file_type_name(S_IFREG | 0644), "a regular file");
  EXPECT_EQ(file_type_name(S_IFDIR), "a directory");
  EXPECT_EQ(file_type_name(S_IFIFO), "a FIFO");
  EXPECT_EQ(file_type_name(S_IFSOCK), "a socket");
  EXPECT_EQ(file_type_name(S_IFCHR), "a character device");
  EXPECT_EQ(file_type_name(S_IFBLK), "a block device");
  EXPECT_EQ(file_type_name(S_IFLNK), "a symbolic link");
  EXPECT_EQ(file_type_name(0), "not a file");
}

}  // namespace
}  // namespace pantopt
