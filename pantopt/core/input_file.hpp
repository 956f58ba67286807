// Reading a file the user names (a campaign file, a table to import, a parameter or geometry
// file, ...): refused before it is opened when it is not a regular file, so that a FIFO never
// blocks pantopt and a directory or device is named as what it is. Symlinks are followed.
//
// Example:
//   const std::string text = read_input_file("campaign.toml", "campaign file");
//   // mkfifo f.toml: throws pantopt::Error "campaign file 'f.toml' is a FIFO, not a regular file"
//   // a missing file: "campaign file 'f.toml' cannot be read: No such file or directory"
#pragma once

#include <string>

namespace pantopt {

// "a regular file", "a directory", "a FIFO", "a socket", "a character device", "a block device",
// "a symbolic link" or "not a file": the kind of file a stat's st_mode says.
std::string file_type_name(unsigned int mode);

// The whole of the file at `path`, opened without blocking once a stat found a regular file.
// Throws pantopt::Error "<what> '<path>' is a FIFO, not a regular file" (a directory, a device,
// ...) or "<what> '<path>' cannot be read: <reason>".
std::string read_input_file(const std::string& path, const std::string& what);

// Throws the same pantopt::Error as read_input_file() when something other than a regular file is
// at `path` ("results store 'f.db' is a FIFO, not a regular file"); returns when a regular file or
// nothing is there (a file its reader may create), or when it cannot be told (its reader says why).
void check_regular_if_present(const std::string& path, const std::string& what);

}  // namespace pantopt
