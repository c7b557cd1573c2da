#include "sim_record.hpp"

#include <charconv>
#include <limits>
#include <sstream>

#include "coral/core/error.hpp"

namespace coral::app {

namespace {

void put_number(std::string& s, double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  s.append(buf, r.ptr);
}

double read_number(const std::string& cell, const std::string& file, int line) {
  double v = 0.0;
  const auto r = std::from_chars(cell.data(), cell.data() + cell.size(), v);
  if (r.ec != std::errc() || r.ptr != cell.data() + cell.size()) {
    if (cell == "nan" || cell == "-nan") return std::numeric_limits<double>::quiet_NaN();
    throw InputError({file, line, ""}, "not a number: '" + cell + "'");
  }
  return v;
}

}  // namespace

SimRecord::SimRecord(std::filesystem::path dir, std::vector<sim::Channel> channels)
    : dir_(std::move(dir)), channels_(std::move(channels)), data_(channels_.size()) {}

std::string SimRecord::header() const {
  std::string h = "time";
  for (const sim::Channel& c : channels_) h += "," + c.name;
  return h;
}

void SimRecord::start() {
  std::filesystem::create_directories(dir_);
  out_.open(incomplete_path(), std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write " + incomplete_path().string());
  out_ << header() << '\n';
}

void SimRecord::resume(double t_end, const std::filesystem::path& source_dir) {
  std::filesystem::path src = source_dir / "timeseries.incomplete.csv";
  if (!std::filesystem::exists(src)) src = source_dir / "timeseries.csv";
  const std::string file = src.string();
  std::ifstream in(file);
  if (!in) throw InputError({file, 0, "--restart"}, "the restart needs the partial time series of the interrupted run");
  std::string l;
  std::getline(in, l);
  if (l != header())
    throw InputError({file, 1, "--restart"}, "the columns of the partial time series do not match this case");
  std::vector<std::string> rows;
  int line = 1;
  while (std::getline(in, l)) {
    ++line;
    std::stringstream ss(l);
    std::string cell;
    std::getline(ss, cell, ',');
    const double t = read_number(cell, file, line);
    if (t > t_end + 1e-9) break;
    time_.push_back(t);
    for (size_t k = 0; k < channels_.size(); ++k) {
      if (!std::getline(ss, cell, ',')) throw InputError({file, line, ""}, "short row");
      data_[k].push_back(read_number(cell, file, line));
    }
    rows.push_back(l);
  }
  in.close();
  std::filesystem::create_directories(dir_);
  out_.open(incomplete_path(), std::ios::trunc);
  out_ << header() << '\n';
  for (const std::string& r : rows) out_ << r << '\n';
}

void SimRecord::append(double t, const double* v) {
  line_.clear();
  put_number(line_, t);
  time_.push_back(t);
  for (size_t k = 0; k < channels_.size(); ++k) {
    line_ += ',';
    put_number(line_, v[k]);
    data_[k].push_back(v[k]);
  }
  line_ += '\n';
  out_ << line_;
}

void SimRecord::flush() { out_.flush(); }

void SimRecord::finish() {
  out_.close();
  if (!out_) throw std::runtime_error("cannot write " + incomplete_path().string());
  std::filesystem::rename(incomplete_path(), final_path());
}

}  // namespace coral::app
