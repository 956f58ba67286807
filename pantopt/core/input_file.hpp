// Reading a file the user names (a campaign file, a table to import, a parameter or geometry
// file, ...): a directory or device is refused before it is opened, named as what it is; a pipe
// or FIFO a writer holds (`pantopt import --store s.db <(ssh host cat t.csv)`) is read to its end,
// and a FIFO nobody writes to is refused at once, so that pantopt never blocks on one. Symlinks
// are followed.
//
// Example:
//   const std::string text = read_input_file("campaign.toml", "campaign file");
//   // mkfifo f.toml: throws pantopt::Error
//   //   "campaign file 'f.toml' is a FIFO that nobody writes to (nothing to read)"
//   // a missing file: "campaign file 'f.toml' cannot be read: No such file or directory"
#pragma once

#include <string>

namespace pantopt {

// "a regular file", "a directory", "a FIFO", "a socket", "a character device", "a block device",
// "a symbolic link" or "not a file": the kind of file a stat's st_mode says.
std::string file_type_name(unsigned int mode);

// The whole of the file at `path`: a regular file, opened without blocking once a stat found
// one, or a FIFO that a writer holds (given 0.2 s to appear), read to its end. Throws
// pantopt::Error "<what> '<path>' is a directory, not a regular file" (a device, a socket),
// "<what> '<path>' is a FIFO that nobody writes to (nothing to read)" or "<what> '<path>' cannot
// be read: <reason>".
std::string read_input_file(const std::string& path, const std::string& what);

// Throws the same pantopt::Error as read_input_file() when something other than a regular file is
// at `path` ("results store 'f.db' is a FIFO, not a regular file"); returns when a regular file or
// nothing is there (a file its reader may create), or when it cannot be told (its reader says why).
void check_regular_if_present(const std::string& path, const std::string& what);

}  // namespace pantopt
