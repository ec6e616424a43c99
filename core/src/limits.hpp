// The memory limit of a query (QueryOptions::max_memory): the process's resident memory, read
// from /proc/self/statm where the time limit is checked, at most every 20 ms.
#pragma once

#include <cstdint>

#include "tsep/query.hpp"

namespace tsep::detail {

// Resident memory of this process in bytes; 0 when it cannot be read.
std::int64_t resident_bytes();

// Whether max_memory > 0 and the resident memory exceeds it (read again at most every 20 ms on
// this thread). Once true, memory_limit_hit() stays true until reset_memory_limit().
bool memory_exceeded(std::int64_t max_memory);
inline bool memory_exceeded(const QueryOptions& o) { return memory_exceeded(o.max_memory); }

// Whether memory_exceeded has answered true on this thread since the last reset (which
// check_assembly does when a query starts): the reason of an undecided answer.
bool memory_limit_hit();
void reset_memory_limit();

}  // namespace tsep::detail
