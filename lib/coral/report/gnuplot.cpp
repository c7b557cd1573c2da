#include "coral/report/gnuplot.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include <gnuplot-iostream.h>

#include "coral/core/error.hpp"
#include "coral/core/log.hpp"

namespace coral::report {
namespace fs = std::filesystem;
namespace {

constexpr const char* kExitTag = "coral-gnuplot-exit ";

/// `s` quoted for /bin/sh: '...' with embedded ' written as '\''.
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

/// Output (stdout) of a shell command, empty when it cannot be run.
std::string capture(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    pclose(p);
  }
  return out;
}

GnuplotSetup probe(const fs::path& exe) {
  GnuplotSetup s;
  s.executable = exe;
  // `print` writes to stderr; GPVAL_TERMINALS lists every compiled-in terminal.
  const std::string terms = " " + capture(shell_quote(exe.string()) + " -e 'print GPVAL_TERMINALS' 2>&1") + " ";
  auto has = [&](const char* t) { return terms.find(std::string(" ") + t + " ") != std::string::npos; };
  s.has_pngcairo = has("pngcairo");
  s.has_svg = has("svg");
  if (!s.has_pngcairo && !has("png"))
    throw ConfigError("gnuplot at " + exe.string() + " has neither the pngcairo nor the png terminal; "
                      "install gnuplot-nox (make deps)");
  if (!s.has_svg)
    throw ConfigError("gnuplot at " + exe.string() + " has no svg terminal; install gnuplot-nox (make deps)");
  // Prefer fonts with full Latin/Greek/symbol coverage (², °, ω, β, ·) so no glyph is missing.
  const std::string families = capture("fc-list : family 2>/dev/null");
  s.font = families.find("DejaVu Sans") != std::string::npos       ? "DejaVu Sans"
           : families.find("Liberation Sans") != std::string::npos ? "Liberation Sans"
                                                                   : "Sans";
  return s;
}

/// Removes a file, ignoring errors.
void remove_quietly(const fs::path& p) {
  std::error_code ec;
  fs::remove(p, ec);
}

/// Unique empty temporary file for gnuplot's stderr.
fs::path make_stderr_file() {
  std::string templ = (fs::temp_directory_path() / "coral-gnuplot-XXXXXX").string();
  const int fd = mkstemp(templ.data());
  if (fd < 0) throw Error("cannot create a temporary file for gnuplot messages in " +
                          fs::temp_directory_path().string());
  close(fd);
  return templ;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

fs::path find_gnuplot() {
  const char* path_env = std::getenv("PATH");
  std::string_view dirs = path_env ? path_env : "";
  while (true) {
    const size_t colon = dirs.find(':');
    const std::string_view dir = dirs.substr(0, colon);
    if (!dir.empty()) {
      const fs::path cand = fs::path(dir) / "gnuplot";
      std::error_code ec;
      if (fs::is_regular_file(cand, ec) && access(cand.c_str(), X_OK) == 0) return fs::absolute(cand, ec);
    }
    if (colon == std::string_view::npos) break;
    dirs.remove_prefix(colon + 1);
  }
  throw ConfigError("gnuplot not found: install gnuplot-nox (make deps)");
}

const GnuplotSetup& gnuplot_setup() {
  const fs::path exe = find_gnuplot();  // every call, so a changed PATH is noticed
  static std::mutex mutex;
  static std::map<fs::path, GnuplotSetup> cache;
  std::lock_guard lock(mutex);
  auto it = cache.find(exe);
  if (it == cache.end()) it = cache.emplace(exe, probe(exe)).first;
  return it->second;
}

std::string gnuplot_quote(std::string_view text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'')
      out += "''";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      out += ' ';
    else
      out += c;
  }
  return out + "'";
}

void run_gnuplot(const std::string& script, const std::vector<fs::path>& outputs, const std::string& what) {
  const GnuplotSetup& setup = gnuplot_setup();
  if (log::level() >= log::Level::kDebug) log::debug("gnuplot script for " + what + ":\n" + script);
  for (const auto& p : outputs) remove_quietly(p);  // so a stale file cannot pass the check
  const fs::path err_file = make_stderr_file();
  // sh runs gnuplot with the pipe as stdin, then appends gnuplot's exit status to the message file.
  const std::string cmd = shell_quote(setup.executable.string()) + " 2>" + shell_quote(err_file.string()) +
                          "; echo \"" + kExitTag + "$?\" >>" + shell_quote(err_file.string());

  // If gnuplot dies early, writing to the pipe raises SIGPIPE: block it in this thread
  // while writing and discard a pending one afterwards, leaving the process state untouched.
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  std::string write_error;
  try {
    gnuplotio::Gnuplot gp(cmd);
    gp << script << "\nexit\n";
    gp.flush();
    if (!gp) write_error = "writing the script to gnuplot failed";
  } catch (const std::exception& e) {  // ~Gnuplot has closed the pipe and waited (pclose)
    write_error = e.what();
  }
  sigset_t pending;
  sigpending(&pending);
  if (sigismember(&pending, SIGPIPE)) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);

  // Split gnuplot's messages from the exit-status line.
  const std::string all = read_text(err_file);
  remove_quietly(err_file);
  std::string messages;
  int status = -1;
  std::istringstream lines(all);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(kExitTag, 0) == 0)
      status = std::atoi(line.c_str() + std::char_traits<char>::length(kExitTag));
    else if (line.find_first_not_of(" \t") != std::string::npos)
      messages += line + "\n";
  }
  if (!messages.empty() && messages.back() == '\n') messages.pop_back();

  std::string problem;
  if (!write_error.empty())
    problem = write_error;
  else if (status != 0)
    problem = status < 0 ? "gnuplot did not report an exit status" : "gnuplot exited with status " + std::to_string(status);
  for (const auto& p : outputs) {
    if (!problem.empty()) break;
    std::error_code ec;
    if (!fs::exists(p, ec))
      problem = "gnuplot did not write " + p.string();
    else if (fs::file_size(p, ec) == 0 || ec)
      problem = "gnuplot wrote an empty " + p.string();
  }
  if (!problem.empty()) {
    for (const auto& p : outputs) remove_quietly(p);
    throw Error("plotting " + what + ": " + problem + (messages.empty() ? "" : "; gnuplot says:\n" + messages));
  }
  if (!messages.empty()) log::warning("gnuplot, " + what + ": " + messages);
}

}  // namespace coral::report
