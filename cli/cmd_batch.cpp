// tsep batch (docs/batch.md): every file through `tsep check --json` in a process of its own,
// a few at once, so that a file that crashes, runs away or exhausts memory never stops the
// others. One JSON line per file, written as it finishes; an output file is resumed.
#include "cmd_batch.hpp"

#include <fcntl.h>
#include <glob.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "exit_codes.hpp"
#include "library.hpp"
#include "validators.hpp"

namespace tsep::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;  // keys in the order written: "file" first
using Clock = std::chrono::steady_clock;

struct UsageError {
  std::string message;
};

// The signal that asks the batch to stop (Ctrl-C, SIGTERM, SIGHUP), 0 while none came.
volatile std::sig_atomic_t g_stop = 0;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// The suffixes a folder is searched for: the formats tsep check reads (docs/cli.md).
bool readable_suffix(const fs::path& p) {
  static const std::set<std::string> kSuffixes = {".json", ".step", ".stp",      ".brep", ".brp",
                                                  ".stl",  ".obj",  ".xmpuzzle", ".puz"};
  return kSuffixes.count(lower(p.extension().string())) != 0;
}

bool cad_suffix(const std::string& file) {
  const std::string s = lower(fs::path(file).extension().string());
  return s == ".step" || s == ".stp" || s == ".brep" || s == ".brp";
}

bool has_wildcard(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

// A JSON file of a folder that says it is another tsep document (a plan, a cell, a result):
// its top-level "format" or "schema", among the first 4 KB, names one that is not an assembly.
bool other_tsep_document(const fs::path& p) {
  if (lower(p.extension().string()) != ".json") return false;
  std::ifstream in(p, std::ios::binary);
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  for (const char* key : {"\"format\"", "\"schema\""}) {
    const std::size_t k = head.find(key);
    if (k == std::string::npos) continue;
    const std::size_t q = head.find('"', head.find(':', k) + 1);
    if (q == std::string::npos) continue;
    const std::size_t e = head.find('"', q + 1);
    if (e == std::string::npos) continue;
    const std::string value = head.substr(q + 1, e - q - 1);
    if (value.rfind("tsep-", 0) == 0 && value != "tsep-assembly") return true;
  }
  return false;
}

// The files of the inputs, in order, each once: a folder gives its readable files (recursively,
// sorted), "@LIST" the lines of LIST (blank lines and lines starting with # skipped), a pattern
// that names no file its glob(3) matches; anything else is a file, given as it is (a missing one
// is reported by its check, exit 66).
std::vector<std::string> collect_files(const std::vector<std::string>& inputs) {
  std::vector<std::string> out;
  std::set<std::string> seen, lists;  // by their canonical paths: ./a.json is a.json
  auto canonical = [](const std::string& f) {
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(f, ec);
    return ec ? f : p.string();
  };
  auto add = [&](const std::string& f) {
    if (seen.insert(canonical(f)).second) out.push_back(f);
  };
  std::vector<std::string> pending(inputs.rbegin(), inputs.rend());
  while (!pending.empty()) {
    const std::string in = pending.back();
    pending.pop_back();
    std::error_code ec;
    if (!in.empty() && in[0] == '@') {
      if (!lists.insert(canonical(in.substr(1))).second) continue;  // a list that names itself
      std::ifstream list(in.substr(1));
      if (!list) throw UsageError{"cannot read the list file " + in.substr(1)};
      std::vector<std::string> lines;
      for (std::string line; std::getline(list, line);) {
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        lines.push_back(line);
      }
      pending.insert(pending.end(), lines.rbegin(), lines.rend());
    } else if (fs::is_directory(in, ec)) {
      std::vector<std::string> found;
      for (fs::recursive_directory_iterator
               it(in, fs::directory_options::skip_permission_denied, ec),
           end;
           !ec && it != end; it.increment(ec)) {
        if (it->is_regular_file(ec) && readable_suffix(it->path()) &&
            !other_tsep_document(it->path()))
          found.push_back(it->path().string());
      }
      std::sort(found.begin(), found.end());
      for (const std::string& f : found) add(f);
    } else if (has_wildcard(in) && !fs::exists(in, ec)) {
      // Its matches as inputs of their own: a folder it matches gives its files.
      glob_t g{};
      std::vector<std::string> matches;
      if (::glob(in.c_str(), 0, nullptr, &g) == 0) {
        for (std::size_t k = 0; k < g.gl_pathc; ++k) matches.push_back(g.gl_pathv[k]);
      }
      globfree(&g);
      pending.insert(pending.end(), matches.rbegin(), matches.rend());
    } else {
      add(in);
    }
  }
  return out;
}

std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// The command line of one file's check.
std::vector<std::string> check_arguments(const BatchCommandOptions& o, const std::string& file) {
  std::vector<std::string> a = {"check", file, "--json"};
  if (!o.query.empty()) a.insert(a.end(), {"--query", o.query});
  if (o.time_limit > 0) a.insert(a.end(), {"--time-limit", number(o.time_limit)});
  if (o.max_memory > 0) a.insert(a.end(), {"--max-memory", number(o.max_memory)});
  if (o.tolerance >= 0) a.insert(a.end(), {"--tolerance", number(o.tolerance)});
  if (o.max_cells > 0) a.insert(a.end(), {"--max-cells", std::to_string(o.max_cells)});
  if (o.max_groups > 0) a.insert(a.end(), {"--max-groups", std::to_string(o.max_groups)});
  if (o.deflection > 0 && cad_suffix(file)) {
    a.insert(a.end(), {"--deflection", number(o.deflection)});
  }
  return a;
}

// The program each file runs: TSEP_BATCH_COMMAND when set (a wrapper, another tsep; a name
// without a slash is looked up in PATH), else this very executable.
std::string child_program() {
  if (const char* env = std::getenv("TSEP_BATCH_COMMAND"); env != nullptr && *env != '\0') {
    return env;
  }
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("tsep") : self.string();
}

struct Running {
  std::string file;
  pid_t pid = -1;
  int out = -1, err = -1;  // read ends of the child's stdout and stderr
  std::string out_text, err_text;
  Clock::time_point start;
  bool killed = false;  // by the batch, for its time
};

void set_nonblocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK); }

// Forks and execs the check of one file, its stdout and stderr on pipes, stdin /dev/null, in a
// process group of its own (so that a kill reaches whatever it starts).
Running start_child(const std::string& program, const std::vector<std::string>& args,
                    const std::string& file, double max_memory_mb) {
  // Close-on-exec: no child inherits another's pipes or the results file (dup2 clears the flag
  // on the child's own stdout and stderr).
  int out[2], err[2];
  if (::pipe2(out, O_CLOEXEC) != 0) {
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  if (::pipe2(err, O_CLOEXEC) != 0) {
    ::close(out[0]);
    ::close(out[1]);
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int e = errno;
    for (const int fd : {out[0], out[1], err[0], err[1]}) ::close(fd);
    throw std::runtime_error(std::string("fork: ") + std::strerror(e));
  }
  if (pid == 0) {
    ::setpgid(0, 0);
    // Killed with the batch, however it ends (kill -9 included); and if it ended already.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(kInternal);
    ::signal(SIGPIPE, SIG_DFL);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::signal(SIGHUP, SIG_DFL);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0) {
      ::dup2(null, STDIN_FILENO);
      ::close(null);
    }
    ::dup2(out[1], STDOUT_FILENO);
    ::dup2(err[1], STDERR_FILENO);
    ::close(out[0]);
    ::close(out[1]);
    ::close(err[0]);
    ::close(err[1]);
    if (max_memory_mb > 0) {
      // A backstop under the check's own --max-memory, which it tests where it tests the time:
      // an address space of four times the limit (at least 4 GB more) ends a runaway allocation.
      const double bytes = std::max(4 * max_memory_mb, max_memory_mb + 4096) * 1024 * 1024;
      if (bytes < 1e18) {  // beyond: no limit
        rlimit r{};
        r.rlim_cur = r.rlim_max = static_cast<rlim_t>(bytes);
        ::setrlimit(RLIMIT_AS, &r);
      }
    }
    ::execvp(program.c_str(), argv.data());
    std::fprintf(stderr, "tsep: error: cannot run %s: %s\n", program.c_str(), std::strerror(errno));
    ::_exit(kInternal);
  }
  ::setpgid(pid, pid);  // also here, so that a kill right after the fork finds the group
  ::close(out[1]);
  ::close(err[1]);
  set_nonblocking(out[0]);
  set_nonblocking(err[0]);
  Running r;
  r.file = file;
  r.pid = pid;
  r.out = out[0];
  r.err = err[0];
  r.start = Clock::now();
  return r;
}

// Appends what is there to `into`; at end of file the descriptor is closed and set to -1.
void drain(int& fd, std::string& into) {
  if (fd < 0) return;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n > 0) {
      into.append(buffer, static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
    if (n < 0 && errno == EINTR) continue;
    ::close(fd);
    fd = -1;
    return;
  }
}

// "SIGSEGV", ... (glibc's abbreviations); empty for a number it does not know.
std::string signal_name(int s) {
  const char* abbrev = ::sigabbrev_np(s);
  return abbrev != nullptr ? std::string("SIG") + abbrev : std::string();
}

std::string last_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  const std::size_t nl = text.rfind('\n');
  std::string line = nl == std::string::npos ? text : text.substr(nl + 1);
  const std::string prefix = "tsep: error: ";
  if (line.rfind(prefix, 0) == 0) line = line.substr(prefix.size());
  return line;
}

// The JSON line of a finished file.
json finished_line(const Running& r, int status, const rusage& usage, double seconds) {
  json line = {
      {"file", r.file},        {"status", "ok"},     {"exit_code", nullptr},
      {"signal", nullptr},     {"verdict", nullptr}, {"seconds", std::round(seconds * 1000) / 1000},
      {"max_rss_mb", nullptr}, {"error", nullptr},   {"result", nullptr}};
  line["max_rss_mb"] = std::round(static_cast<double>(usage.ru_maxrss) / 1024.0 * 10) / 10;
  if (WIFSIGNALED(status)) {
    const int s = WTERMSIG(status);
    const std::string name = signal_name(s);
    line["signal"] = !name.empty() ? json(name) : json(s);
    line["status"] = r.killed ? "timeout" : "crashed";
    line["error"] = r.killed ? "killed after the batch's time for one file (--kill-after)"
                             : std::string("the check ended on signal ") +
                                   (!name.empty() ? name : std::to_string(s));
    return line;
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  line["exit_code"] = code;
  if (code == kSeparable || code == kNotSeparable || code == kUndecided) {
    json doc = json::parse(r.out_text, nullptr, false);
    if (!doc.is_discarded() && doc.is_object() && doc.contains("schema") &&
        doc["schema"] == "tsep-result") {
      line["verdict"] = doc.contains("verdict") ? doc["verdict"] : json();
      line["result"] = std::move(doc);
      return line;
    }
    line["status"] = "internal_error";
    line["error"] = "the check printed no result document";
    return line;
  }
  switch (code) {
    case kUsage:
      line["status"] = "usage_error";
      break;
    case kBadInput:
      line["status"] = "bad_input";
      break;
    case kNoInput:
      line["status"] = "no_input";
      break;
    default:
      line["status"] = "internal_error";
      break;
  }
  const std::string message = last_line(r.err_text);
  line["error"] = message.empty() ? json("exit code " + std::to_string(code)) : json(message);
  return line;
}

// The files an output already holds (one JSON line each, as written by a batch; lines that do
// not parse, such as one cut off by a killed batch, are skipped).
std::set<std::string> files_done(const std::string& path, bool& ends_in_newline, int& bad) {
  std::set<std::string> done;
  ends_in_newline = true;
  bad = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) return done;
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ends_in_newline = all.empty() || all.back() == '\n';
  std::istringstream lines(all);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    const json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("file") || !j["file"].is_string()) {
      ++bad;
      continue;
    }
    done.insert(j["file"].get<std::string>());
  }
  return done;
}

struct Tally {
  std::map<std::string, int> status, verdict;
  std::vector<std::pair<double, std::string>> times;          // seconds, file
  std::vector<std::pair<std::string, std::string>> failures;  // file, status: error
  double sum_seconds = 0;
  void add(const json& line) {
    const std::string s = line["status"].get<std::string>();
    ++status[s];
    if (line["verdict"].is_string()) ++verdict[line["verdict"].get<std::string>()];
    const double t = line["seconds"].get<double>();
    sum_seconds += t;
    times.emplace_back(t, line["file"].get<std::string>());
    if (s != "ok") {
      failures.emplace_back(line["file"].get<std::string>(),
                            s + (line["error"].is_string() ? ": " + line["error"].get<std::string>()
                                                           : std::string()));
    }
  }
};

std::string seconds_text(double v) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(v < 10 ? 2 : 1);
  s << v << " s";
  return s.str();
}

std::string summary_text(const Tally& t, int files, int skipped, double wall, int jobs) {
  std::ostringstream s;
  s << "batch: " << files << " file" << (files == 1 ? "" : "s") << " checked";
  if (skipped > 0) s << ", " << skipped << " already in the output (skipped)";
  s << "; " << jobs << " at once, " << seconds_text(wall) << " in all, "
    << seconds_text(t.sum_seconds) << " of checks\n";
  s << "  status:";
  if (t.status.empty()) s << " none";
  for (const auto& [k, n] : t.status) s << ' ' << k << ' ' << n;
  s << "\n  verdict:";
  if (t.verdict.empty()) s << " none";
  for (const auto& [k, n] : t.verdict) s << ' ' << k << ' ' << n;
  s << '\n';
  std::vector<std::pair<double, std::string>> slow = t.times;
  std::sort(slow.begin(), slow.end(), [](const auto& a, const auto& b) { return a > b; });
  if (!slow.empty()) {
    s << "  slowest:";
    for (std::size_t k = 0; k < slow.size() && k < 3; ++k) {
      s << (k ? ", " : " ") << slow[k].second << " " << seconds_text(slow[k].first);
    }
    s << '\n';
  }
  if (!t.failures.empty()) {
    s << "  not checked (" << t.failures.size() << "):\n";
    for (std::size_t k = 0; k < t.failures.size() && k < 20; ++k) {
      s << "    " << t.failures[k].first << ": " << t.failures[k].second << '\n';
    }
    if (t.failures.size() > 20) s << "    ... and " << t.failures.size() - 20 << " more\n";
  }
  return s.str();
}

}  // namespace

CLI::App* setup_batch(CLI::App& app, BatchCommandOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "batch",
      "Run 'tsep check --json' on many files, each in its own process; one JSON line per file "
      "(docs/batch.md)");
  cmd->footer(
      "Exit codes: 0 every file gave its result document (whatever its verdict), 1 some file\n"
      "did not (bad input, timeout, crash), 64 usage error, 66 the output cannot be written.\n");
  cmd->add_option("INPUT", options.inputs,
                  "Files, folders (their readable files, recursively), @LIST (one path per line) "
                  "or quoted glob patterns")
      ->required();
  cmd->add_option("--output,-o", options.output,
                  "JSON lines file, appended to and resumed: files already in it are skipped "
                  "(default: stdout, nothing resumed)")
      ->type_name("FILE");
  cmd->add_option("--jobs,-j", options.jobs, "Files checked at once (default: one per core)")
      ->check(CLI::Range(1, 1024))
      ->type_name("N");
  cmd->add_option("--time-limit", options.time_limit,
                  "Per file, passed to check: undecided after SECONDS (0: none)")
      ->check(finite_number(false))
      ->type_name("SECONDS")
      ->capture_default_str();
  cmd->add_option("--max-memory", options.max_memory,
                  "Per file, passed to check: undecided above MB of resident memory (0: none)")
      ->check(finite_number(false))
      ->type_name("MB");
  cmd->add_option("--kill-after", options.kill_after,
                  "Per file: kill its process after SECONDS, status timeout (default: the time "
                  "limit plus a quarter, at least 10 s more; 0: never)")
      ->check(finite_number(false))
      ->type_name("SECONDS");
  cmd->add_flag("--restart", options.restart, "Truncate the output instead of resuming it");
  cmd->add_option("--query", options.query, "Passed to check (default: its default, disassemble)")
      ->check(CLI::IsMember({"single", "oneshot", "sequence", "disassemble", "expand", "overlap"}))
      ->type_name("QUERY");
  cmd->add_option("--tolerance", options.tolerance, "Passed to check")
      ->check(finite_number(false, true))
      ->type_name("T");
  cmd->add_option("--max-cells", options.max_cells, "Passed to check")
      ->check(CLI::NonNegativeNumber)
      ->type_name("N");
  cmd->add_option("--max-groups", options.max_groups, "Passed to check")
      ->check(CLI::Range(1, 1 << 30))
      ->type_name("N");
  cmd->add_option("--deflection", options.deflection,
                  "Passed to check for STEP and BREP files (by suffix)")
      ->check(finite_number(true))
      ->type_name("MM");
  return cmd;
}

int run_batch(const BatchCommandOptions& options) {
  std::vector<std::string> files;
  try {
    files = collect_files(options.inputs);
  } catch (const UsageError& e) {
    print_error(e.message);
    return kUsage;
  }
  if (files.empty()) {
    print_error("no files to check in the inputs given");
    return kUsage;
  }
  const bool to_file = !options.output.empty();
  std::set<std::string> done;
  bool ends_in_newline = true;
  int bad_lines = 0;
  if (to_file && !options.restart) done = files_done(options.output, ends_in_newline, bad_lines);
  std::FILE* out = stdout;
  if (to_file) {
    out = std::fopen(options.output.c_str(), options.restart ? "we" : "ae");  // e: close-on-exec
    if (out == nullptr) {
      print_error(options.output + ": cannot be written: " + std::strerror(errno));
      return kNoInput;
    }
    if (!ends_in_newline) std::fputc('\n', out);  // after a line cut off by a killed batch
  }
  std::vector<std::string> todo;
  for (const std::string& f : files) {
    if (done.count(f) == 0) todo.push_back(f);
  }
  const int skipped = static_cast<int>(files.size() - todo.size());
  if (bad_lines > 0) {
    std::fprintf(stderr,
                 "tsep: batch: %d line(s) of %s are not result lines; their files run "
                 "again\n",
                 bad_lines, options.output.c_str());
  }
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const double kill_after =
      options.kill_after >= 0
          ? options.kill_after
          : (options.time_limit > 0 ? options.time_limit + std::max(10.0, options.time_limit / 4)
                                    : 0.0);
  const std::string program = child_program();
  const bool progress = isatty(STDERR_FILENO) == 1;
  // SIGPIPE on a closed stdout is reported as a write error, not died of; Ctrl-C, SIGTERM and
  // SIGHUP stop the batch after its running files' processes are killed and reaped (those
  // files have no line, so a resumed batch checks them).
  ::signal(SIGPIPE, SIG_IGN);
  struct sigaction stop {};
  stop.sa_handler = [](int s) { g_stop = s; };
  sigemptyset(&stop.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &stop, nullptr);

  Tally tally;
  std::vector<Running> running;
  std::size_t next = 0;
  int finished = 0;
  const auto t0 = Clock::now();
  auto last_progress = Clock::now() - std::chrono::seconds(10);
  int result = -1;  // set when the batch stops early
  auto kill_all = [&] {
    for (Running& r : running) {
      ::kill(-r.pid, SIGKILL);
      if (r.out >= 0) ::close(r.out);
      if (r.err >= 0) ::close(r.err);
      int status = 0;
      while (::waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    running.clear();
  };
  try {
    while ((next < todo.size() || !running.empty()) && result < 0) {
      while (next < todo.size() && static_cast<int>(running.size()) < jobs && g_stop == 0) {
        running.push_back(start_child(program, check_arguments(options, todo[next]), todo[next],
                                      options.max_memory));
        ++next;
      }
      if (g_stop != 0) {
        kill_all();
        print_error("batch: stopped by " + signal_name(g_stop) + "; " + std::to_string(finished) +
                    " of " + std::to_string(todo.size()) +
                    " files checked (run it again to go on)");
        result = 128 + g_stop;
        break;
      }
      std::vector<pollfd> fds;
      for (const Running& r : running) {
        if (r.out >= 0) fds.push_back({r.out, POLLIN, 0});
        if (r.err >= 0) fds.push_back({r.err, POLLIN, 0});
      }
      // Also a pause when no pipe is open: processes that closed theirs are waited for below.
      ::poll(fds.empty() ? nullptr : fds.data(), fds.size(), fds.empty() ? 20 : 100);
      const auto now = Clock::now();
      for (std::size_t k = 0; k < running.size();) {
        Running& r = running[k];
        drain(r.out, r.out_text);
        drain(r.err, r.err_text);
        const double seconds = std::chrono::duration<double>(now - r.start).count();
        if (!r.killed && kill_after > 0 && seconds > kill_after) {
          ::kill(-r.pid, SIGKILL);
          r.killed = true;
        }
        // Reaped when it has exited (never waited for: a process that closed its pipes and
        // runs on is still killed at its time); its output is complete once both pipes are at
        // their end, or when it was killed (what it started may hold them).
        if ((r.out >= 0 || r.err >= 0) && !r.killed) {
          ++k;
          continue;
        }
        int status = 0;
        rusage usage{};
        const pid_t w = ::wait4(r.pid, &status, WNOHANG, &usage);
        if (w == 0 || (w < 0 && errno == EINTR)) {
          ++k;
          continue;
        }
        if (r.out >= 0) ::close(r.out);
        if (r.err >= 0) ::close(r.err);
        r.out = r.err = -1;
        json line = finished_line(r, status, usage, seconds);
        if (w < 0) {  // lost (SIGCHLD ignored by whoever started the batch): no exit status
          line["status"] = "internal_error";
          line["exit_code"] = nullptr;
          line["verdict"] = nullptr;
          line["result"] = nullptr;
          line["error"] =
              std::string("the exit status of the check was lost: ") + std::strerror(errno);
        }
        tally.add(line);
        // Invalid UTF-8 (a file name, a message) is replaced, never a reason to stop.
        const std::string text = line.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
        ++finished;
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
        if (std::fwrite(text.data(), 1, text.size(), out) != text.size() || std::fflush(out) != 0) {
          print_error("batch: the results cannot be written: " + std::string(std::strerror(errno)));
          kill_all();
          result = kNoInput;
          break;
        }
      }
      if (progress && (now - last_progress > std::chrono::milliseconds(500) ||
                       (next == todo.size() && running.empty()))) {
        last_progress = now;
        const int failed = finished - (tally.status.count("ok") ? tally.status["ok"] : 0);
        std::fprintf(stderr, "\r[%d/%zu] %zu running, %d not checked, %.0f s   ", finished,
                     todo.size(), running.size(), failed,
                     std::chrono::duration<double>(now - t0).count());
        std::fflush(stderr);
      }
    }
  } catch (const std::exception& e) {
    kill_all();
    print_error(std::string("batch: ") + e.what());
    result = kInternal;
  }
  if (progress) std::fputc('\n', stderr);
  if (to_file) std::fclose(out);
  const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
  const std::string summary = summary_text(tally, finished, skipped, wall, jobs);
  std::fputs(summary.c_str(), to_file ? stdout : stderr);
  if (result >= 0) return result;
  return tally.failures.empty() ? 0 : 1;
}

}  // namespace tsep::cli
