#include "pantopt/core/input_file.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <thread>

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
  EXPECT_EQ(
      refusal(dir.file("fifo"), "geometry"),
      "geometry '" + dir.file("fifo") + "' is a FIFO that nobody writes to (nothing to read)");
  std::filesystem::create_symlink(dir.file("fifo"), dir.file("to-fifo"));
  EXPECT_EQ(
      refusal(dir.file("to-fifo"), "geometry"),
      "geometry '" + dir.file("to-fifo") + "' is a FIFO that nobody writes to (nothing to read)");
  EXPECT_EQ(
      refusal(dir.file("missing.toml"), "campaign file"),
      "campaign file '" + dir.file("missing.toml") + "' cannot be read: No such file or directory");
}

// A FIFO a writer holds (as `<(cmd)` or `cmd | pantopt import ... /dev/stdin` give): read to its
// end, whether the writer opens it before the reader or after, and writes at once or later.
TEST(InputFile, ReadsAFifoThatAWriterHoldsToItsEnd) {
  TempDir dir;
  const std::string fifo = dir.file("pipe.csv");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const std::string text(100000, 'y');  // past the first read and the pipe's buffer
  for (const int delay_ms : {0, 50}) {
    std::thread writer([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
      const int fd = ::open(fifo.c_str(), O_WRONLY | O_CLOEXEC);  // waits for the reader
      ASSERT_GE(fd, 0);
      std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
      for (std::size_t at = 0; at < text.size();) {
        const ssize_t n = ::write(fd, text.data() + at, text.size() - at);
        ASSERT_GT(n, 0);
        at += static_cast<std::size_t>(n);
      }
      ::close(fd);
    });
    EXPECT_EQ(read_input_file(fifo, "evaluations table"), text) << delay_ms << " ms";
    writer.join();
  }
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
