#include "pantopt/core/input_file.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "pantopt/core/error.hpp"

namespace pantopt {
namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& what,
                         const std::string& problem) {
  throw Error(what + " '" + path + "' " + problem);
}

std::string not_regular(unsigned int mode) {
  return "is " + file_type_name(mode) + ", not a regular file";
}

[[noreturn]] void refuse_errno(const std::string& path, const std::string& what, int error) {
  refuse(path, what, std::string("cannot be read: ") + std::strerror(error));
}

// Reads the regular file open as `fd` into `text`; returns what went wrong, or "".
std::string read_all(int fd, std::string& text) {
  struct stat info {};
  if (::fstat(fd, &info) != 0) return std::string("cannot be read: ") + std::strerror(errno);
  if (!S_ISREG(info.st_mode)) return not_regular(info.st_mode);
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return std::string("cannot be read: ") + std::strerror(errno);
    if (n == 0) return "";
    text.append(buffer, static_cast<std::size_t>(n));
  }
}

// A pipe (`<(cmd)`, `/dev/stdin` of `cmd | pantopt ...`) or a named FIFO: read to its end when a
// writer holds it; a FIFO that nobody writes to is refused at once instead of read as empty (or,
// opened blocking, waited on for good). A writer may still be opening a named FIFO as this
// opens it: 0.2 s is given for it to appear.
std::string read_pipe(const std::string& path, const std::string& what) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) refuse_errno(path, what, errno);
  std::string text;
  char buffer[65536];
  ssize_t n = ::read(fd, buffer, sizeof buffer);
  if (n == 0) {  // no writer yet, or one that wrote nothing and closed
    pollfd ready{fd, POLLIN, 0};
    if (::poll(&ready, 1, 200) > 0) n = ::read(fd, buffer, sizeof buffer);
    if (n == 0 && !(ready.revents & (POLLIN | POLLHUP))) {
      ::close(fd);
      refuse(path, what, "is a FIFO that nobody writes to (nothing to read)");
    }
  }
  if (n > 0) text.append(buffer, static_cast<std::size_t>(n));
  if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
    const int error = errno;
    ::close(fd);
    refuse_errno(path, what, error);
  }
  // A writer holds it: read on, blocking, to its end.
  const int flags = ::fcntl(fd, F_GETFL);
  if (n != 0 && (flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0)) {
    const int error = errno;
    ::close(fd);
    refuse_errno(path, what, error);
  }
  for (; n != 0;) {
    n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int error = errno;
      ::close(fd);
      refuse_errno(path, what, error);
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

}  // namespace

std::string file_type_name(unsigned int mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISLNK(mode)) return "a symbolic link";
  return "not a file";
}

std::string read_input_file(const std::string& path, const std::string& what) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) refuse_errno(path, what, errno);
  if (S_ISFIFO(info.st_mode)) return read_pipe(path, what);
  if (!S_ISREG(info.st_mode)) refuse(path, what, not_regular(info.st_mode));
  // O_NONBLOCK: were it replaced by a FIFO since the stat, the open still returns (fstat tells).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) refuse_errno(path, what, errno);
  std::string text;
  const std::string problem = read_all(fd, text);
  ::close(fd);
  if (!problem.empty()) refuse(path, what, problem);
  return text;
}

void check_regular_if_present(const std::string& path, const std::string& what) {
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0 && !S_ISREG(info.st_mode))
    refuse(path, what, not_regular(info.st_mode));
}

}  // namespace pantopt
