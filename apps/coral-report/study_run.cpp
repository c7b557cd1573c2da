#include "study_run.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cerrno>
#include <cstring>
#include <chrono>
#include <ctime>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "coral/core/log.hpp"
#include "coral/io/json.hpp"
#include "coral/io/output_set.hpp"
#include "coral/report/bundle.hpp"
#include "coral/report/study.hpp"
#include "section_derrick.hpp"  // derrick tie-down section (variants with derrick.json)

extern char** environ;

namespace coral::app {

namespace fs = std::filesystem;
using report::Variant;
using report::VariantRecord;

namespace {

std::mutex g_log_mutex;

/// Interruption: SIGINT/SIGTERM are forwarded to the running tools (each runs in its own process
/// group, so a Ctrl-C reaches coral-report only and it forwards the signal), no further variant starts,
/// and the interrupted variants are recorded as failed (so the next run does them again).
constexpr int kMaxChildren = 256;
std::atomic<pid_t> g_children[kMaxChildren];
volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_signal(int sig) {
  g_stop = sig;
  for (auto& c : g_children) {
    const pid_t pid = c.load();
    if (pid > 0) ::kill(-pid, sig);  // the tool's process group
  }
}

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

/// Slot of a running child in g_children (-1 when all are taken: then it is not forwarded).
int register_child(pid_t pid) {
  for (int i = 0; i < kMaxChildren; ++i) {
    pid_t expected = 0;
    if (g_children[i].compare_exchange_strong(expected, pid)) return i;
  }
  return -1;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

/// Message to stderr (info) and appended to <dir>/study.log.
void note(const fs::path& dir, const std::string& msg) {
  std::lock_guard<std::mutex> lock(g_log_mutex);
  log::info(msg);
  std::error_code ec;
  fs::create_directories(dir, ec);
  std::ofstream(dir / "study.log", std::ios::app) << utc_now() << " " << msg << "\n";
}

fs::path self_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

std::string tool_stamp(const fs::path& exe) {
  std::error_code ec;
  if (!fs::is_regular_file(exe, ec)) return "";
  const auto size = fs::file_size(exe, ec);
  const auto mtime = fs::last_write_time(exe, ec).time_since_epoch().count();
  return "size=" + std::to_string(size) + " mtime=" + std::to_string(mtime);
}

std::string quote_arg(const std::string& a) {
  if (!a.empty() && a.find_first_of(" \t\n'\"\\$`*?[]{}()<>|&;#~") == std::string::npos) return a;
  std::string o = "'";
  for (char ch : a) o += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return o + "'";
}

/// Everything needed to decide about and run one variant.
struct Plan {
  const Variant* v = nullptr;
  fs::path folder, exe;
  std::string resolved, hash, inputs_hash, error;  ///< hash: inputs + tool build; inputs_hash: inputs alone
  std::vector<std::string> argv;
};

Plan make_plan(const Variant& v, const fs::path& dir, const fs::path& tool_dir) {
  Plan p;
  p.v = &v;
  p.folder = dir / "variants" / v.name;
  p.exe = tool_dir / v.tool;
  try {
    p.resolved = report::resolved_case_text(v);
  } catch (const Error& e) {
    p.error = std::string("case could not be resolved: ") + e.what();
  }
  p.hash = report::variant_hash(v, p.resolved, tool_stamp(p.exe));
  p.inputs_hash = report::variant_hash(v, p.resolved, "");
  p.argv = {p.exe.string(), v.case_file.string()};
  for (const auto& o : v.overrides) p.argv.insert(p.argv.end(), {"--set", o});
  p.argv.insert(p.argv.end(), {"-o", (p.folder / "out").string()});
  p.argv.insert(p.argv.end(), v.arguments.begin(), v.arguments.end());
  return p;
}

std::string command_of(const Plan& p) {
  std::string s;
  for (const auto& a : p.argv) s += (s.empty() ? "" : " ") + quote_arg(a);
  return s;
}

/// The record of a variant as its folder shows it now. accept_older_tool (--collect): a finished run
/// whose inputs are unchanged but whose tool was rebuilt since counts as done, with a message saying
/// so (a run would repeat it).
VariantRecord status_of(const Plan& p, bool accept_older_tool = false) {
  VariantRecord r;
  r.variant = p.v;
  r.folder = p.folder;
  const fs::path vj = p.folder / "variant.json";
  if (!fs::exists(vj)) {
    r.status = VariantRecord::Status::kMissing;
    r.message = p.error.empty() ? "not run yet" : p.error;
    return r;
  }
  try {
    const io::Json j = io::read_json_file(vj.string());
    r.hash = j.at("hash").string();
    r.command = j.at("command").string();
    r.exit_code = static_cast<int>(j.at("exit_code").number());
    if (j.contains("wall_s") && j.at("wall_s").is_number()) r.wall_s = j.at("wall_s").number();
    const std::string st = j.at("status").string();
    const bool same_inputs = j.contains("inputs_hash") && j.at("inputs_hash").string() == p.inputs_hash;
    const bool finished = st == "ok" && fs::exists(p.folder / "out" / "summary.json");
    if (r.hash != p.hash && same_inputs && finished && accept_older_tool) {
      r.status = VariantRecord::Status::kDone;
      r.message = "produced by an earlier build of " + p.v->tool + " (rebuilt since; a run without --collect repeats it)";
    } else if (r.hash != p.hash) {
      r.status = VariantRecord::Status::kChanged;
      r.message = (same_inputs ? p.v->tool + " was rebuilt since the last run (" : "inputs changed since the last run (") + st + ")";
    } else if (finished) {
      r.status = VariantRecord::Status::kDone;
    } else {
      r.status = VariantRecord::Status::kFailed;
      r.message = j.contains("message") ? j.at("message").string() : "failed";
    }
  } catch (const std::exception& e) {
    r.status = VariantRecord::Status::kMissing;
    r.message = std::string("unreadable variant.json: ") + e.what();
  }
  return r;
}

std::string last_lines(const fs::path& file, size_t n) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) lines.push_back(l);
  std::string s;
  for (size_t i = lines.size() > n ? lines.size() - n : 0; i < lines.size(); ++i) s += (s.empty() ? "" : " | ") + lines[i];
  return s;
}

void write_record(const Plan& p, const std::string& status, int exit_code, double wall, const std::string& message) {
  io::Json j = io::Json::object();
  j["name"] = p.v->name;
  j["tool"] = p.v->tool;
  j["status"] = status;
  j["hash"] = p.hash;
  j["inputs_hash"] = p.inputs_hash;
  j["exit_code"] = exit_code;
  j["wall_s"] = wall;
  j["command"] = command_of(p);
  j["tool_stamp"] = tool_stamp(p.exe);
  j["finished"] = utc_now();
  if (!message.empty()) j["message"] = message;
  io::write_file_atomic(p.folder / "variant.json", j.dump(2) + "\n");
}

/// Runs one variant as a child process; returns true when it succeeded.
bool run_variant(const Plan& p, const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(p.folder, ec);
  fs::remove(p.folder / "variant.json", ec);  // an interrupted run must not look done
  fs::remove_all(p.folder / "out", ec);
  if (!p.error.empty()) {
    write_record(p, "failed", 1, 0.0, p.error);
    note(dir, "variant " + p.v->name + ": FAILED: " + p.error);
    return false;
  }
  io::write_file_atomic(p.folder / "case.yaml",
                        "# " + p.v->name + ": " + p.v->case_file.string() + " with the overrides of the study applied\n"
                        "# (relative file paths in it refer to " + p.v->case_file.parent_path().string() + ")\n" +
                            p.resolved);
  io::write_file_atomic(p.folder / "command.txt", command_of(p) + "\n");
  if (tool_stamp(p.exe).empty()) {
    const std::string msg = p.v->tool + " not found at " + p.exe.string() + " (not built yet?)";
    write_record(p, "failed", 127, 0.0, msg);
    note(dir, "variant " + p.v->name + ": FAILED: " + msg);
    return false;
  }
  note(dir, "variant " + p.v->name + ": running " + command_of(p));
  const auto t0 = std::chrono::steady_clock::now();
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log_file = (p.folder / "log.txt").string();
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> args;
  for (const auto& a : p.argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  // each tool in its own process group, so that a forwarded signal reaches its children too
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
  posix_spawnattr_setpgroup(&attr, 0);
  const int err = posix_spawn(&pid, p.argv[0].c_str(), &fa, &attr, args.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&fa);
  int status = 0, code = 127;
  if (err == 0) {
    const int slot = register_child(pid);
    if (g_stop) ::kill(-pid, SIGTERM);  // interrupted between the check and the spawn
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (slot >= 0) g_children[slot].store(0);
    code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const bool ok = err == 0 && code == 0 && fs::exists(p.folder / "out" / "summary.json");
  std::string msg;
  if (err != 0) msg = "could not start " + p.exe.string() + ": " + std::strerror(err);
  else if (g_stop && code != 0) msg = "interrupted (signal " + std::to_string(static_cast<int>(g_stop)) + ")";
  else if (code != 0) msg = "exit code " + std::to_string(code) + ": " + last_lines(log_file, 2);
  else if (!ok) msg = "the tool wrote no summary.json";
  write_record(p, ok ? "ok" : "failed", code, wall, msg);
  note(dir, "variant " + p.v->name + (ok ? ": done" : ": FAILED: " + msg) + " (" + std::to_string(wall).substr(0, 6) +
                " s)");
  return ok;
}

/// Runs the plans with `jobs` workers; returns how many failed.
size_t run_plans(const std::vector<const Plan*>& todo, unsigned jobs, const fs::path& dir) {
  std::atomic<size_t> next{0}, failed{0};
  auto worker = [&] {
    for (size_t i; !g_stop && (i = next++) < todo.size();)
      if (!run_variant(*todo[i], dir)) ++failed;
  };
  std::vector<std::thread> pool;
  const size_t n = std::min<size_t>(jobs, todo.size());
  for (size_t k = 1; k < n; ++k) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return failed;
}

}  // namespace

int run_study(const CommonOptions& common, const StudyRunOptions& opt) {
  install_signal_handlers();
  const report::Study study = report::parse_study(common.case_file, common.overrides);
  const fs::path dir = fs::absolute(opt.output_given ? common.output_dir : fs::path(study.name)).lexically_normal();
  const fs::path tool_dir = opt.tool_dir.empty() ? self_dir() : fs::absolute(opt.tool_dir);
  std::vector<Plan> plans;
  for (const auto& v : study.variants) plans.push_back(make_plan(v, dir, tool_dir));

  if (opt.list) {
    for (size_t i = 0; i < plans.size(); ++i)
      std::cout << i + 1 << '\t' << plans[i].v->name << '\t' << plans[i].v->tool << '\t'
                << report::to_string(status_of(plans[i]).status) << '\n';
    return 0;
  }
  if (!opt.variant.empty()) {
    const Plan* p = nullptr;
    char* end = nullptr;
    const long k = std::strtol(opt.variant.c_str(), &end, 10);
    if (end && *end == '\0' && k >= 1 && static_cast<size_t>(k) <= plans.size()) p = &plans[static_cast<size_t>(k - 1)];
    for (const auto& q : plans)
      if (q.v->name == opt.variant) p = &q;
    if (!p)
      throw InputError({"--variant", 0, ""}, "'" + opt.variant + "' is neither a variant name nor an index 1.." +
                                                 std::to_string(plans.size()) + " (see --list-variants)");
    if (!opt.force && status_of(*p).status == VariantRecord::Status::kDone) {
      note(dir, "variant " + p->v->name + ": unchanged, skipped");
      return 0;
    }
    return run_variant(*p, dir) ? 0 : 2;
  }
  if (!opt.collect) {
    std::vector<const Plan*> todo;
    size_t skipped = 0;
    for (const auto& p : plans) {
      if (!opt.force && status_of(p).status == VariantRecord::Status::kDone) {
        note(dir, "variant " + p.v->name + ": unchanged, skipped");
        ++skipped;
        continue;
      }
      todo.push_back(&p);
    }
    note(dir, "study " + study.name + ": " + std::to_string(todo.size()) + " to run, " + std::to_string(skipped) +
                  " unchanged, " + std::to_string(std::min<size_t>(opt.jobs, std::max<size_t>(todo.size(), 1))) +
                  " at a time");
    run_plans(todo, opt.jobs, dir);
    if (g_stop) {
      note(dir, "study " + study.name + ": interrupted (signal " + std::to_string(static_cast<int>(g_stop)) +
                    "); finished variants stay done, run the same command again to resume");
      return 2;
    }
  }
  std::vector<VariantRecord> records;
  for (const auto& p : plans) records.push_back(status_of(p, opt.collect));
  {
    std::ifstream in(common.case_file);
    std::ostringstream s;
    s << in.rdbuf();
    io::write_file_atomic(dir / "study.yaml", s.str());
  }
  const report::BundleSummary s = report::write_bundle(study, records, dir, command_line(common), opt.plots);
  for (const auto& p : add_derrick_section(study, records, dir, opt.plots).problems) log::warning(p);
  size_t done = 0;
  for (const auto& r : records) done += r.status == VariantRecord::Status::kDone;
  note(dir, "report " + (dir / "report.html").string() + ": " + std::to_string(done) + "/" +
                std::to_string(records.size()) + " variants done, " + std::to_string(s.tables) + " tables, " +
                std::to_string(s.figures) + " figures" + (s.complete ? "" : ", INCOMPLETE (see report)"));
  for (const auto& p : s.problems) log::warning(p);
  std::cout << (dir / "report.html").string() << "\n";
  return s.complete ? 0 : 2;
}

}  // namespace coral::app
