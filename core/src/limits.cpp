// QueryOptions::max_memory: the resident memory of the process (limits.hpp).
#include "limits.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <memory>

namespace tsep::detail {

namespace {
thread_local bool g_hit = false;
thread_local std::chrono::steady_clock::time_point g_last{};
thread_local bool g_last_answer = false;
}  // namespace

std::int64_t resident_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0;
  long long size = 0, resident = 0;
  const int read = std::fscanf(f, "%lld %lld", &size, &resident);
  std::fclose(f);
  if (read != 2) return 0;
  return static_cast<std::int64_t>(resident) * static_cast<std::int64_t>(sysconf(_SC_PAGESIZE));
}

bool memory_exceeded(std::int64_t max_memory) {
  if (max_memory <= 0) return false;
  const auto now = std::chrono::steady_clock::now();
  if (!g_hit && now - g_last < std::chrono::milliseconds(20)) return g_last_answer;
  g_last = now;
  g_last_answer = g_hit || resident_bytes() > max_memory;
  g_hit = g_hit || g_last_answer;
  return g_last_answer;
}

bool memory_limit_hit() { return g_hit; }

std::function<void()> build_tick(const QueryOptions& opt,
                                 std::chrono::steady_clock::time_point start) {
  if (!(opt.time_limit > 0.0) && !opt.progress && opt.max_memory <= 0) return {};
  // Checked about every 0.2 s of building, as the searches report progress.
  auto last = std::make_shared<std::chrono::steady_clock::time_point>(start);
  const double limit = opt.time_limit;
  const long long max_memory = opt.max_memory;
  const auto progress = opt.progress;
  return [start, last, limit, max_memory, progress] {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(200)) return;
    *last = now;
    if (limit > 0.0 && std::chrono::duration<double>(now - start).count() > limit) {
      throw BuildStopped{"time_limit"};
    }
    if (memory_exceeded(max_memory)) throw BuildStopped{"memory_limit"};
    if (progress) {
      QueryStats s;
      s.seconds = std::chrono::duration<double>(now - start).count();
      if (!progress(s)) throw BuildStopped{"cancelled"};
    }
  };
}

void reset_memory_limit() {
  g_hit = false;
  g_last_answer = false;
  g_last = {};
}

}  // namespace tsep::detail
