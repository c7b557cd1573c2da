#include "coral/io/output_set.hpp"

#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include "coral/core/error.hpp"

namespace coral::io {

namespace {
std::filesystem::path temp_name(const std::filesystem::path& final_path) {
  return final_path.parent_path() / ("." + final_path.filename().string() + ".tmp" + std::to_string(::getpid()));
}
}  // namespace

OutputSet::OutputSet(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  // a folder that cannot be created is a usage problem (exit code 1), not an internal error
  if (ec || !std::filesystem::is_directory(dir_))
    throw InputError({dir_.string(), 0, ""},
                     "cannot create output folder" + (ec ? ": " + ec.message() : std::string(" (a file of that name exists)")));
}

OutputSet::~OutputSet() {
  if (committed_) return;
  for (auto& e : entries_) {
    if (e.stream) e.stream->close();
    std::error_code ec;
    std::filesystem::remove(e.temp, ec);
  }
}

std::ofstream& OutputSet::open(const std::string& name) {
  std::filesystem::path fin = dir_ / name;
  std::error_code ec;
  std::filesystem::create_directories(fin.parent_path(), ec);
  Entry e{name, temp_name(fin), std::make_unique<std::ofstream>()};
  e.stream->open(e.temp);
  if (!*e.stream) throw std::runtime_error("cannot write " + e.temp.string());
  e.stream->precision(10);
  entries_.push_back(std::move(e));
  return *entries_.back().stream;
}

std::filesystem::path OutputSet::reserve(const std::string& name) {
  std::filesystem::path fin = dir_ / name;
  std::error_code ec;
  std::filesystem::create_directories(fin.parent_path(), ec);
  entries_.push_back(Entry{name, temp_name(fin), nullptr});
  return entries_.back().temp;
}

void OutputSet::commit() {
  for (auto& e : entries_) {
    if (e.stream) {
      e.stream->flush();
      if (!*e.stream) throw std::runtime_error("write failed for " + (dir_ / e.name).string());
      e.stream->close();
    }
  }
  for (auto& e : entries_) {
    std::error_code ec;
    if (!std::filesystem::exists(e.temp)) continue;  // a reserved file that was never produced
    std::filesystem::rename(e.temp, dir_ / e.name, ec);
    if (ec) throw std::runtime_error("cannot rename " + e.temp.string() + ": " + ec.message());
  }
  committed_ = true;
}

void OutputSet::keep_incomplete() {
  for (auto& e : entries_) {
    if (e.stream) e.stream->close();
    std::error_code ec;
    if (std::filesystem::exists(e.temp)) std::filesystem::rename(e.temp, dir_ / (e.name + ".incomplete"), ec);
  }
  committed_ = true;
}

std::vector<std::string> OutputSet::names() const {
  std::vector<std::string> v;
  for (const auto& e : entries_) v.push_back(e.name);
  return v;
}

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  auto tmp = temp_name(path);
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
    out << content;
    if (!out) throw std::runtime_error("write failed for " + tmp.string());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot rename " + tmp.string() + ": " + ec.message());
}

}  // namespace coral::io
