#pragma once
/// Report bundles of a study: report.html (self-contained: PNG figures embedded as
/// base64, tables as HTML), report.md, figures/ (PNG + SVG), tables/ (CSV) and
/// summary.json holding every number of the tables with the printed precision.
/// The variant folders (case.yaml, command.txt, out/summary.json, log.txt) are
/// written by the runner; the bundle links them.
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "coral/io/json.hpp"
#include "coral/report/study.hpp"
#include "coral/report/study_data.hpp"

namespace coral::report {

/// What is known of one variant when the report is built.
struct VariantRecord {
  enum class Status { kDone, kFailed, kMissing, kChanged };
  const Variant* variant = nullptr;
  Status status = Status::kMissing;
  std::string message;          ///< failure reason / why it is missing
  std::filesystem::path folder; ///< <study dir>/variants/<name>; tool outputs in folder/out
  std::string hash;             ///< inputs hash of the finished run
  std::string command;          ///< command line that produced folder/out
  int exit_code = -1;
  double wall_s = std::numeric_limits<double>::quiet_NaN();
  std::vector<QuantityValue> values;  ///< per study quantity (filled by compute_tables)
};
std::string to_string(VariantRecord::Status s);

/// One printed cell: the text and the number it stands for (NaN when blank).
struct TableCell {
  std::string text;
  double value = std::numeric_limits<double>::quiet_NaN();
};
struct TableColumn {
  std::string header;    ///< "Heave period [s]" or "Heave period Δ% vs reference"
  std::string quantity;  ///< quantity name
  bool difference = false;
};
struct TableRow {
  std::string variant;
  std::string reference;  ///< resolved reference variant ("" when none)
  std::vector<TableCell> cells;
};
struct TableResult {
  const TableSpec* spec = nullptr;
  std::vector<TableColumn> columns;
  std::vector<TableRow> rows;
};

/// Reads every quantity of every done variant into records[i].values.
void read_values(const Study& study, std::vector<VariantRecord>& records);
/// Tables of the study from the values (percentage differences 100 (v - v_ref) / |v_ref|).
/// Problems (missing values, unknown reference) are appended to `problems`.
std::vector<TableResult> compute_tables(const Study& study, const std::vector<VariantRecord>& records,
                                        std::vector<std::string>& problems);

/// A figure as written into the bundle.
struct FigureResult {
  const FigureSpec* spec = nullptr;
  std::string png, svg;          ///< names relative to the bundle folder ("figures/x.png")
  std::filesystem::path png_temp; ///< where the PNG is until commit (for embedding)
  std::vector<std::string> variants;  ///< variants drawn
};

struct BundleSummary {
  bool complete = false;  ///< every variant done and every table value present
  size_t figures = 0, tables = 0;
  std::vector<std::string> problems;
};

/// Writes the bundle into `dir` (atomically: nothing is replaced unless all is written).
/// `command` is coral-report's command line (recorded).
BundleSummary write_bundle(const Study& study, std::vector<VariantRecord>& records, const std::filesystem::path& dir,
                           const std::string& command, bool plots = true);

/// HTML/Markdown pages (html.cpp).
std::string report_html(const Study& study, const std::vector<VariantRecord>& records,
                        const std::vector<TableResult>& tables, const std::vector<FigureResult>& figures,
                        const BundleSummary& summary, const std::string& command);
std::string report_markdown(const Study& study, const std::vector<VariantRecord>& records,
                            const std::vector<TableResult>& tables, const std::vector<FigureResult>& figures,
                            const BundleSummary& summary, const std::string& command);
std::string html_escape(const std::string& s);
std::string base64_encode(const std::string& bytes);

}  // namespace coral::report
