#include "pantopt/app/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

#include "pantopt/core/error.hpp"

namespace pantopt::app {
namespace fs = std::filesystem;

namespace {

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec) && !ec;
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

// Writes all of text to fd; false with errno set on failure.
bool write_all(int fd, const std::string& text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    written += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

void refuse_store_as_output(const std::string& out, const std::string& store_path,
                            const std::string& option) {
  for (const char* suffix : {"", "-wal", "-shm", "-journal", ".lock"})
    if (same_file(out, store_path + suffix))
      throw Error(option + " '" + out + "' is the store " + store_path +
                  (*suffix ? std::string(" (its ") + suffix + " file)" : std::string()) +
                  ": writing there would destroy its evaluations; give another file");
}

void write_replacing(const std::string& out, const std::string& text) {
  struct stat existing {};
  if (::stat(out.c_str(), &existing) == 0 && !S_ISREG(existing.st_mode)) {
    if (S_ISDIR(existing.st_mode)) throw Error(out + " is a directory; give a file name");
    std::ofstream direct(out, std::ios::binary);
    direct << text;
    direct.close();
    if (!direct) throw Error("cannot write to " + out + ": " + std::strerror(errno));
    return;
  }
  const fs::path target(out);
  const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string name = (folder / ("." + target.filename().string() + ".XXXXXX")).string();
  std::vector<char> buffer(name.begin(), name.end());
  buffer.push_back('\0');
  const int fd = ::mkstemp(buffer.data());
  if (fd < 0)
    throw Error("cannot write " + out + ": cannot create a file in " + folder.string() + ": " +
                std::strerror(errno));
  const std::string temporary(buffer.data());
  // mkstemp makes the file 0600; a report gets the permissions any new file would.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const bool complete = write_all(fd, text) && ::fchmod(fd, 0666 & ~mask) == 0 && ::fsync(fd) == 0;
  const int error = errno;
  ::close(fd);
  std::error_code ec;
  if (!complete) {
    fs::remove(temporary, ec);
    throw Error("cannot write " + out + ": " + std::strerror(error));
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    const std::string reason = ec.message();
    fs::remove(temporary, ec);
    throw Error("cannot write " + out + ": " + reason);
  }
}

}  // namespace pantopt::app
