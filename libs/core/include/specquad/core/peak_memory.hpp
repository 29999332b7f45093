#pragma once
#include <cstdint>

namespace specquad {

/// Peak resident set size of this process so far, in bytes (getrusage ru_maxrss).
std::int64_t peak_memory_bytes();

}  // namespace specquad
