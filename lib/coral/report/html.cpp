/// report.html and report.md of a study bundle.
#include <cmath>
#include <fstream>
#include <sstream>

#include "coral/report/bundle.hpp"

namespace coral::report {

namespace fs = std::filesystem;

std::string html_escape(const std::string& s) {
  std::string o;
  for (char ch : s) {
    switch (ch) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      case '\'': o += "&#39;"; break;
      default: o += ch;
    }
  }
  return o;
}

std::string base64_encode(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string o;
  o.reserve((in.size() + 2) / 3 * 4);
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
    o += t[(v >> 18) & 63], o += t[(v >> 12) & 63], o += t[(v >> 6) & 63], o += t[v & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned v = static_cast<unsigned char>(in[i]) << 16;
    o += t[(v >> 18) & 63], o += t[(v >> 12) & 63], o += "==";
  } else if (i + 2 == in.size()) {
    const unsigned v = (static_cast<unsigned char>(in[i]) << 16) | (static_cast<unsigned char>(in[i + 1]) << 8);
    o += t[(v >> 18) & 63], o += t[(v >> 12) & 63], o += t[(v >> 6) & 63], o += '=';
  }
  return o;
}

namespace {

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string axes_text(const Variant& v) {
  std::string t;
  for (const auto& [k, val] : v.axes) t += (t.empty() ? "" : ", ") + k + "=" + val;
  return t;
}

size_t count(const std::vector<VariantRecord>& rs, VariantRecord::Status s) {
  size_t n = 0;
  for (const auto& r : rs) n += r.status == s;
  return n;
}

std::string md_cell(const std::string& s) {
  std::string o;
  for (char ch : s) o += ch == '|' ? std::string("\\|") : std::string(1, ch);
  return o;
}

const char* kStyle =
    "body{font-family:'DejaVu Sans',Arial,sans-serif;margin:2em auto;max-width:1150px;color:#222}"
    "h1{font-size:1.6em}h2{border-bottom:1px solid #ccc;padding-bottom:.2em;margin-top:1.8em}"
    "table{border-collapse:collapse;margin:.6em 0 1.4em 0;font-size:.92em}"
    "th,td{border:1px solid #bbb;padding:.25em .6em}th{background:#eef}td.num{text-align:right;"
    "font-variant-numeric:tabular-nums}tr.failed td{background:#fdd}tr.missing td,tr.changed td{background:#ffe}"
    "figure{margin:1em 0 2em 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{font-size:.9em;color:#444}"
    ".warn{background:#fff3cd;border:1px solid #e0c060;padding:.6em 1em}.ok{color:#070}"
    "code{font-size:.88em}"
    ".table-scroll{overflow-x:auto;max-width:100%}@media print{.table-scroll{overflow:visible}}";

/// Marks images that failed to load (class "broken", body data-broken-images = count);
/// headless checks read the attribute from the dumped DOM.
const char* kScript =
    "window.addEventListener('load',function(){var n=0;var im=document.images;"
    "for(var i=0;i<im.length;i++){if(!(im[i].complete&&im[i].naturalWidth>0)){n++;im[i].className+=' broken';}}"
    "document.body.setAttribute('data-images',String(im.length));"
    "document.body.setAttribute('data-broken-images',String(n));"
    "if(n>0){var d=document.createElement('p');d.className='warn';d.textContent=n+' figure(s) failed to load';"
    "document.body.insertBefore(d,document.body.firstChild);}});";

}  // namespace

std::string report_html(const Study& study, const std::vector<VariantRecord>& records,
                        const std::vector<TableResult>& tables, const std::vector<FigureResult>& figures,
                        const BundleSummary& summary, const std::string& command) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << html_escape(study.title)
    << "</title>\n<style>" << kStyle << "</style>\n<script>" << kScript << "</script>\n</head>\n<body>\n";
  h << "<h1>" << html_escape(study.title) << "</h1>\n";
  if (!study.description.empty()) h << "<p>" << html_escape(study.description) << "</p>\n";
  const size_t done = count(records, VariantRecord::Status::kDone);
  h << "<p>Study <code>" << html_escape(study.name) << "</code>: " << records.size() << " variants, " << done
    << " done";
  if (done < records.size()) h << ", " << records.size() - done << " not done";
  h << ". " << tables.size() << " tables, " << figures.size() << " figures. Every number is also in "
    << "<a href=\"summary.json\">summary.json</a>; tables as CSV in <a href=\"tables/\">tables/</a>.</p>\n";
  if (!summary.complete) {
    h << "<div class=\"warn\"><strong>Incomplete report.</strong><ul>\n";
    for (const auto& p : summary.problems) h << "<li>" << html_escape(p) << "</li>\n";
    h << "</ul></div>\n";
  } else {
    h << "<p class=\"ok\">Complete: every variant finished and every table value is present.</p>\n";
  }
  h << "<h2>Tables</h2>\n";
  for (const auto& t : tables) {
    h << "<h3 id=\"table-" << html_escape(t.spec->name) << "\">" << html_escape(t.spec->title) << "</h3>\n";
    // wide tables (the tensioner storm table has 26 columns) scroll inside the page instead of overflowing it
    h << "<div class=\"table-scroll\">\n<table class=\"study-table\" data-table=\"" << html_escape(t.spec->name)
      << "\">\n<tr><th>Variant</th>";
    if (!t.spec->reference.empty()) h << "<th>Reference</th>";
    for (const auto& c : t.columns) h << "<th>" << html_escape(c.header) << "</th>";
    h << "</tr>\n";
    for (const auto& r : t.rows) {
      h << "<tr><td>" << html_escape(r.variant) << "</td>";
      if (!t.spec->reference.empty()) h << "<td>" << html_escape(r.reference) << "</td>";
      for (const auto& c : r.cells) h << "<td class=\"num\">" << html_escape(c.text) << "</td>";
      h << "</tr>\n";
    }
    h << "</table>\n</div>\n<p><a href=\"tables/" << html_escape(t.spec->name) << ".csv\">tables/" << html_escape(t.spec->name)
      << ".csv</a></p>\n";
  }
  h << "<h2>Figures</h2>\n";
  for (const auto& f : figures) {
    h << "<figure id=\"figure-" << html_escape(f.spec->name) << "\">\n<img alt=\"" << html_escape(f.spec->title)
      << "\" data-figure=\"" << html_escape(f.spec->name) << "\" src=\"data:image/png;base64,"
      << base64_encode(read_bytes(f.png_temp)) << "\">\n<figcaption>" << html_escape(f.spec->title) << " — "
      << "<a href=\"" << f.png << "\">" << f.png << "</a>, <a href=\"" << f.svg << "\">" << f.svg
      << "</a></figcaption>\n</figure>\n";
  }
  h << "<h2>Variants</h2>\n<p>Each variant folder holds <code>case.yaml</code> (the case with the overrides "
       "applied), <code>command.txt</code> (the command that was run), <code>out/</code> (the tool's outputs, "
       "incl. <code>summary.json</code>) and <code>log.txt</code>.</p>\n";
  h << "<table class=\"variants\">\n<tr><th>#</th><th>Variant</th><th>Tool</th><th>Axes</th><th>Status</th>"
       "<th>Wall time [s]</th><th>Files</th></tr>\n";
  for (size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    const std::string dir = "variants/" + r.variant->name + "/";
    h << "<tr class=\"" << to_string(r.status) << "\"><td>" << i + 1 << "</td><td>" << html_escape(r.variant->name)
      << "</td><td>" << html_escape(r.variant->tool) << "</td><td>" << html_escape(axes_text(*r.variant))
      << "</td><td>" << to_string(r.status) << (r.message.empty() ? "" : ": " + html_escape(r.message))
      << "</td><td class=\"num\">" << (std::isfinite(r.wall_s) ? format_significant(r.wall_s, 3) : "")
      << "</td><td><a href=\"" << dir << "case.yaml\">case.yaml</a> <a href=\"" << dir
      << "command.txt\">command</a> <a href=\"" << dir << "out/summary.json\">summary.json</a> <a href=\"" << dir
      << "log.txt\">log</a></td></tr>\n";
  }
  h << "</table>\n<p>Report built by: <code>" << html_escape(command) << "</code></p>\n</body>\n</html>\n";
  return h.str();
}

std::string report_markdown(const Study& study, const std::vector<VariantRecord>& records,
                            const std::vector<TableResult>& tables, const std::vector<FigureResult>& figures,
                            const BundleSummary& summary, const std::string& command) {
  std::ostringstream m;
  m << "# " << study.title << "\n\n";
  if (!study.description.empty()) m << study.description << "\n\n";
  const size_t done = count(records, VariantRecord::Status::kDone);
  m << "Study `" << study.name << "`: " << records.size() << " variants, " << done << " done. Every number is also "
    << "in `summary.json`; tables as CSV in `tables/`.\n\n";
  if (!summary.complete) {
    m << "**Incomplete report.**\n\n";
    for (const auto& p : summary.problems) m << "- " << p << "\n";
    m << "\n";
  }
  m << "## Tables\n\n";
  for (const auto& t : tables) {
    m << "### " << t.spec->title << "\n\n| Variant |";
    if (!t.spec->reference.empty()) m << " Reference |";
    for (const auto& c : t.columns) m << ' ' << md_cell(c.header) << " |";
    m << "\n|---|";
    if (!t.spec->reference.empty()) m << "---|";
    for (size_t i = 0; i < t.columns.size(); ++i) m << "---:|";
    m << "\n";
    for (const auto& r : t.rows) {
      m << "| " << md_cell(r.variant) << " |";
      if (!t.spec->reference.empty()) m << ' ' << md_cell(r.reference) << " |";
      for (const auto& c : r.cells) m << ' ' << c.text << " |";
      m << "\n";
    }
    m << "\n(`tables/" << t.spec->name << ".csv`)\n\n";
  }
  m << "## Figures\n\n";
  for (const auto& f : figures) m << "![" << f.spec->title << "](" << f.png << ")\n\n(SVG: `" << f.svg << "`)\n\n";
  m << "## Variants\n\n| # | Variant | Tool | Axes | Status | Case | Command |\n|---:|---|---|---|---|---|---|\n";
  for (size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    const std::string dir = "variants/" + r.variant->name + "/";
    m << "| " << i + 1 << " | " << md_cell(r.variant->name) << " | " << r.variant->tool << " | "
      << md_cell(axes_text(*r.variant)) << " | " << to_string(r.status) << " | `" << dir << "case.yaml` | `" << dir
      << "command.txt` |\n";
  }
  m << "\nReport built by: `" << command << "`\n";
  return m.str();
}

}  // namespace coral::report
