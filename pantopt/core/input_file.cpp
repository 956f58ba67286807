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

// Appends what is left to read on `fd` to `text`; returns the errno that stopped it, 0 at its end.
int read_to_end(int fd, std::string& text) {
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return errno;
    if (n == 0) return 0;
    text.append(buffer, static_cast<std::size_t>(n));
  }
}

// Reads the regular file open as `fd` into `text`; returns what went wrong, or "".
std::string read_all(int fd, std::string& text) {
  struct stat info {};
  if (::fstat(fd, &info) != 0) return std::string("cannot be read: ") + std::strerror(errno);
  if (!S_ISREG(info.st_mode)) return not_regular(info.st_mode);
  const int error = read_to_end(fd, text);
  return error ? std::string("cannot be read: ") + std::strerror(error) : std::string();
}

// A pipe (`<(cmd)`, `/dev/stdin` of `cmd | pantopt ...`) or a named FIFO open as `fd` (without
// blocking) into `text`: read to its end when a writer holds it; a FIFO that nobody writes to is
// refused at once instead of read as empty (or, opened blocking, waited on for good). A writer may
// still be opening a named FIFO as this opens it: 0.2 s is given for it to appear. Returns what
// went wrong, or "".
std::string read_pipe(int fd, std::string& text) {
  char byte;
  ssize_t n = ::read(fd, &byte, 1);  // -1 with EAGAIN: a writer holds it, with nothing written yet
  if (n == 0) {                      // no writer yet, or one that wrote nothing and closed
    pollfd ready{fd, POLLIN, 0};
    if (::poll(&ready, 1, 200) > 0) n = ::read(fd, &byte, 1);
    if (n == 0 && !(ready.revents & (POLLIN | POLLHUP)))
      return "is a FIFO that nobody writes to (nothing to read)";
  }
  if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK)
    return std::string("cannot be read: ") + std::strerror(errno);
  if (n == 0) return "";
  if (n > 0) text.push_back(byte);
  // A writer holds it: read on, blocking, to its end.
  const int flags = ::fcntl(fd, F_GETFL);
  const int error =
      flags < 0 || ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK) != 0 ? errno : read_to_end(fd, text);
  return error ? std::string("cannot be read: ") + std::strerror(error) : std::string();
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
  const bool pipe = S_ISFIFO(info.st_mode);
  if (!pipe && !S_ISREG(info.st_mode)) refuse(path, what, not_regular(info.st_mode));
  // O_NONBLOCK: a FIFO's open returns without a writer; were a regular file replaced by a FIFO
  // since the stat, its open still returns (fstat tells).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) refuse_errno(path, what, errno);
  std::string text;
  const std::string problem = pipe ? read_pipe(fd, text) : read_all(fd, text);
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
