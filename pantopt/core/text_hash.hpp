// Text hash: FNV-1a 64 as 16 lowercase hex digits, the same on every platform and build (unlike
// std::hash), for fingerprints and campaign-file hashes that are stored and compared across runs.
//
// Example:
//   std::string h = fnv1a64_hex("model:component-aero");  // 16 hex digits
#pragma once

#include <string>

namespace pantopt {

std::string fnv1a64_hex(const std::string& text);

}  // namespace pantopt
