// pantopt::Error: the one exception type the library throws for conditions a user can act on
// (bad input files, impossible settings, a store that cannot be opened). Its message is meant to be
// printed as it is, so it names the file, line, key or value at fault.
//
// Example:
//   #include <iostream>
//   try {
//     throw Error("study.db: not a pantopt results store");
//   } catch (const pantopt::Error& e) {
//     std::cerr << "pantopt: error: " << e.what() << "\n";
//   }
#pragma once

#include <stdexcept>
#include <string>

namespace pantopt {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace pantopt
