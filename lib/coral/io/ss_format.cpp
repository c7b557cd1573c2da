#include "coral/io/ss_format.hpp"

#include <charconv>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "coral/core/error.hpp"

namespace coral::io {

namespace {

struct Token {
  std::string text;
  int line = 0;
};

/// Lines 2.. as tokens with their line numbers, comments (after '%') removed.
std::vector<std::vector<Token>> tokenise(const std::string& text, std::string& header) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::vector<Token>> lines;
  int no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (no == 1) {
      header = line;
      continue;
    }
    const auto pct = line.find('%');
    if (pct != std::string::npos) line.erase(pct);
    std::istringstream ls(line);
    std::vector<Token> toks;
    std::string t;
    while (ls >> t) toks.push_back({t, no});
    lines.push_back(std::move(toks));
  }
  return lines;
}

double to_number(const Token& t, const std::string& name, const char* what) {
  double v = 0;
  const char* b = t.text.data();
  const char* e = b + t.text.size();
  if (*b == '+') ++b;
  auto [p, ec] = std::from_chars(b, e, v);
  if (ec != std::errc() || p != e)
    throw InputError({name, t.line, ""}, std::string("expected a number for ") + what + " (got '" + t.text + "')");
  return v;
}

int to_int(const Token& t, const std::string& name, const char* what) {
  const double v = to_number(t, name, what);
  if (v != static_cast<double>(static_cast<int>(v)) || v < 0)
    throw InputError({name, t.line, ""}, std::string("expected a non-negative integer for ") + what + " (got '" + t.text + "')");
  return static_cast<int>(v);
}

}  // namespace

SsFile parse_ss(const std::string& text, const std::string& name) {
  SsFile f;
  auto lines = tokenise(text, f.header);
  size_t li = 0;
  auto next_line = [&](const char* what) -> const std::vector<Token>& {
    while (li < lines.size() && lines[li].empty()) ++li;
    if (li >= lines.size()) throw InputError({name, 0, ""}, std::string("file ends before ") + what);
    return lines[li++];
  };
  for (const Token& t : next_line("the enabled-DoF flags")) {
    const int v = to_int(t, name, "an enabled-DoF flag");
    if (v > 1) throw InputError({name, t.line, ""}, "enabled-DoF flags must be 0 or 1 (got " + t.text + ")");
    f.enabled.push_back(v);
  }
  const auto& nline = next_line("the number of states");
  const int n = to_int(nline.front(), name, "the number of states");
  const auto& sline = next_line("the states per DoF");
  for (const Token& t : sline) f.states_per_dof.push_back(to_int(t, name, "states per DoF"));
  const size_t m = f.enabled.size();
  if (f.states_per_dof.size() != m)
    throw InputError({name, sline.front().line, ""}, "states per DoF: " + std::to_string(f.states_per_dof.size()) +
                                                         " values for " + std::to_string(m) + " DoFs");
  if (std::accumulate(f.states_per_dof.begin(), f.states_per_dof.end(), 0) != n)
    throw InputError({name, sline.front().line, ""}, "states per DoF do not add up to the number of states " + std::to_string(n));
  // the matrices as one token stream
  std::vector<Token> nums;
  for (; li < lines.size(); ++li) nums.insert(nums.end(), lines[li].begin(), lines[li].end());
  const size_t need = static_cast<size_t>(n) * n + 2 * static_cast<size_t>(n) * m;
  if (nums.size() != need)
    throw InputError({name, nums.empty() ? 0 : nums.back().line, ""},
                     "expected " + std::to_string(need) + " numbers for A (" + std::to_string(n) + "x" + std::to_string(n) +
                         "), B (" + std::to_string(n) + "x" + std::to_string(m) + ") and C (" + std::to_string(m) + "x" +
                         std::to_string(n) + "), found " + std::to_string(nums.size()));
  const Eigen::Index ni = n, mi = static_cast<Eigen::Index>(m);
  f.a.resize(ni, ni);
  f.b.resize(ni, mi);
  f.c.resize(mi, ni);
  size_t k = 0;
  for (Eigen::Index r = 0; r < ni; ++r)
    for (Eigen::Index c = 0; c < ni; ++c) f.a(r, c) = to_number(nums[k++], name, "matrix A");
  for (Eigen::Index r = 0; r < ni; ++r)
    for (Eigen::Index c = 0; c < mi; ++c) f.b(r, c) = to_number(nums[k++], name, "matrix B");
  for (Eigen::Index r = 0; r < mi; ++r)
    for (Eigen::Index c = 0; c < ni; ++c) f.c(r, c) = to_number(nums[k++], name, "matrix C");
  return f;
}

SsFile read_ss_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, ""}, "cannot open the state-space file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_ss(ss.str(), path);
}

void write_ss(std::ostream& out, const SsFile& f) {
  const Eigen::Index n = f.a.rows(), m = static_cast<Eigen::Index>(f.enabled.size());
  if (f.a.cols() != n || f.b.rows() != n || f.b.cols() != m || f.c.rows() != m || f.c.cols() != n ||
      static_cast<Eigen::Index>(f.states_per_dof.size()) != m ||
      std::accumulate(f.states_per_dof.begin(), f.states_per_dof.end(), 0L) != static_cast<long>(n))
    throw std::invalid_argument("write_ss: inconsistent sizes of A, B, C, enabled DoFs and states per DoF");
  std::string header = f.header;
  for (char& ch : header)
    if (ch == '\n' || ch == '\r') ch = ' ';
  out << header << '\n';
  for (int e : f.enabled) out << e << "  ";
  out << "  %Enabled DoFs\n" << n << "                  %Radiation states\n";
  for (int s : f.states_per_dof) out << s << "  ";
  out << "  %Radiation states per DOFs\n";
  char buf[32];
  auto rows = [&](const MatX& x) {
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
      for (Eigen::Index c = 0; c < x.cols(); ++c) {
        std::snprintf(buf, sizeof buf, "%.6e ", x(r, c));
        out << buf;
      }
      out << '\n';
    }
  };
  rows(f.a);
  rows(f.b);
  rows(f.c);
}

}  // namespace coral::io
