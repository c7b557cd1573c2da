#pragma once
/// Result files written atomically: every file of a run is first written under a
/// temporary name in the output folder and renamed to its final name only by
/// `commit()`, so a failed run never leaves a result that looks complete.
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace coral::io {

class OutputSet {
 public:
  /// Creates the folder (and parents) if needed.
  explicit OutputSet(std::filesystem::path dir);
  ~OutputSet();  ///< removes uncommitted temporaries
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// Opens `name` (relative to the folder) for writing under a temporary name.
  std::ofstream& open(const std::string& name);
  /// Temporary path for a file written by someone else (e.g. gnuplot); committed like the rest.
  std::filesystem::path reserve(const std::string& name);
  /// Final path of a file in the folder.
  std::filesystem::path final_path(const std::string& name) const { return dir_ / name; }
  /// Closes and renames all files to their final names. Throws on I/O failure.
  void commit();
  /// Renames the temporaries to `<name>.incomplete` (for runs stopped by an error
  /// whose partial output is still useful).
  void keep_incomplete();
  const std::filesystem::path& dir() const { return dir_; }
  /// Names of the files written so far (final names).
  std::vector<std::string> names() const;

 private:
  struct Entry {
    std::string name;
    std::filesystem::path temp;
    std::unique_ptr<std::ofstream> stream;
  };
  std::filesystem::path dir_;
  std::vector<Entry> entries_;
  bool committed_ = false;
};

/// Writes one file atomically (temp + rename). Throws std::runtime_error on failure.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);

}  // namespace coral::io
