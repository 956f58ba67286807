#include "pantopt/app/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <vector>

#include "pantopt/core/error.hpp"

namespace pantopt::app {
namespace fs = std::filesystem;

namespace {

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec) && !ec;
  return fs::weakly_canonical(fs::absolute(a), ec) == fs::weakly_canonical(fs::absolute(b), ec);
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

// `out` is the store or a companion file of it (-wal, -shm, -journal, .lock), by name or link.
void refuse_store_as_output(const std::string& out, const std::string& store_path,
                            const std::string& option) {
  // SQLite and the run lock name the companion files after the store's real path (links
  // resolved): a store reached through a link has them beside its target.
  std::error_code ec;
  const std::string real_store = fs::weakly_canonical(fs::absolute(store_path), ec).string();
  for (const char* suffix : {"", "-wal", "-shm", "-journal", ".lock"})
    if (same_file(out, store_path + suffix) || (!ec && same_file(out, real_store + suffix)))
      throw Error(option + " '" + out + "' is the store " + store_path +
                  (*suffix ? std::string(" (its ") + suffix + " file)" : std::string()) +
                  ": writing there would destroy its evaluations; give another file");
}

// `out` is an SQLite database (or an existing regular file that cannot be read to tell).
void refuse_database_as_output(const std::string& out, const std::string& option) {
  // The 16-byte header every SQLite 3 database file begins with (sqlite.org/fileformat.html).
  static constexpr char kSqliteHeader[] = "SQLite format 3";  // and its terminating NUL
  const auto cannot_check = [&](int error) {
    return Error("cannot check " + option + " '" + out +
                 "' (is it a results store?): " + std::strerror(error) + "; give another file");
  };
  struct stat target {};
  if (::stat(out.c_str(), &target) != 0) {
    const int error = errno;
    if (error == ENOENT || error == ENOTDIR) return;  // nothing there (a dangling link: new file)
    throw cannot_check(error);
  }
  if (!S_ISREG(target.st_mode)) return;  // a device or FIFO is written as it is, never replaced
  const int fd = ::open(out.c_str(), O_RDONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw cannot_check(errno);
  char header[sizeof kSqliteHeader] = {};
  ssize_t n = 0;
  do n = ::read(fd, header, sizeof header);
  while (n < 0 && errno == EINTR);
  const int error = errno;
  ::close(fd);
  if (n < 0) throw cannot_check(error);
  if (n == static_cast<ssize_t>(sizeof header) &&
      std::memcmp(header, kSqliteHeader, sizeof header) == 0)
    throw Error(option + " '" + out +
                "' is an SQLite database (a results store?): writing there would destroy what it "
                "holds; give another file");
}

}  // namespace

void refuse_output_over_data(const std::string& out, const std::string& store_path,
                             const std::string& option) {
  if (!store_path.empty()) refuse_store_as_output(out, store_path, option);
  refuse_database_as_output(out, option);
}

void write_replacing(const std::string& out, const std::string& text) {
  struct stat existing {};
  const bool exists = ::lstat(out.c_str(), &existing) == 0;
  if (exists && S_ISDIR(existing.st_mode)) throw Error(out + " is a directory; give a file name");
  if (exists && !S_ISREG(existing.st_mode)) {
    // A link (written through, as a shell's > would), a device, a FIFO: opened as it is, never
    // created or replaced; O_NONBLOCK so that a FIFO without a reader fails instead of hanging.
    const int fd = ::open(out.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
    if (fd < 0) throw Error("cannot write to " + out + ": " + std::strerror(errno));
    struct stat target {};
    const bool regular = ::fstat(fd, &target) == 0 && S_ISREG(target.st_mode);
    const bool written = ::fcntl(fd, F_SETFL, 0) == 0 && (!regular || ::ftruncate(fd, 0) == 0) &&
                         write_all(fd, text);
    const int error = errno;
    ::close(fd);
    if (!written) throw Error("cannot write to " + out + ": " + std::strerror(error));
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
  // mkstemp makes the file 0600: a replaced file keeps its mode, a new one gets what any new file
  // would (0666 less the umask; pantopt's commands run on one thread here).
  mode_t mode = existing.st_mode & 07777;
  if (!exists) {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }
  const bool complete = write_all(fd, text) && ::fchmod(fd, mode) == 0 && ::fsync(fd) == 0;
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
