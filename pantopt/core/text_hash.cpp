#include "pantopt/core/text_hash.hpp"

#include <cstdint>
#include <cstdio>

namespace pantopt {

std::string fnv1a64_hex(const std::string& text) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

}  // namespace pantopt
