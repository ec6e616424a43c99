// The memory limit of a query (QueryOptions::max_memory): the process's resident memory, read
// from /proc/self/statm where the time limit is checked, at most every 20 ms.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "tsep/query.hpp"

namespace tsep::detail {

// A limit hit while pieces, pair spaces or floorgraphs were built (before a search could
// report it): the query answers undecided with the reason.
struct BuildStopped {
  std::string reason;  // time_limit, memory_limit or cancelled
};

// A tick for long constructions: throws BuildStopped once the options' time limit has passed
// (counted from `start`), their memory limit is exceeded, or their progress callback cancels
// (called about every 0.2 s); empty when the options set none of these.
std::function<void()> build_tick(
    const QueryOptions& options,
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now());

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
