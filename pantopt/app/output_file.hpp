// Files the commands write at a path the user gives (--out): never the store they read, and a
// report either complete or not there at all.
//
// Example:
//   refuse_output_over_data("report.html", "study.db", "--out");  // the store, or any database
//   write_replacing("report.html", "<html></html>");  // a fresh temporary, renamed over it
#pragma once

#include <string>

namespace pantopt::app {

// Throws pantopt::Error naming `option` when `out` would destroy stored evaluations: when it is
// the store at store_path (empty: the command reads none) or one of its companion files (SQLite's
// -wal, -shm and -journal, pantopt's run lock .lock), by name or through a link; or when it (or
// what a link there points to) is any other SQLite database, such as another results store; or
// when an existing regular file there cannot be read to tell. Another store's -wal or .lock file
// carries no database header and is not recognised.
void refuse_output_over_data(const std::string& out, const std::string& store_path,
                             const std::string& option);

// Writes `text` to `out`. Into a regular file (or a new one): through a new temporary file in the
// same folder (a fresh name: nothing already there is followed or truncated) renamed over `out`
// once complete, the replaced file's mode kept; on failure the temporary is removed and `out` is
// as it was. Into a link (followed, as a shell's > would), a device (/dev/stdout) or a FIFO with
// a reader: directly, never replacing it. Throws pantopt::Error with the reason (a directory, a
// FIFO without a reader, a folder that cannot be written).
void write_replacing(const std::string& out, const std::string& text);

}  // namespace pantopt::app
