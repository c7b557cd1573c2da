#include "coral/report/bundle.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "coral/core/log.hpp"
#include "coral/io/csv.hpp"
#include "coral/io/output_set.hpp"
#include "coral/report/gnuplot.hpp"
#include "coral/report/plot.hpp"

namespace coral::report {

namespace fs = std::filesystem;

std::string to_string(VariantRecord::Status s) {
  switch (s) {
    case VariantRecord::Status::kDone: return "done";
    case VariantRecord::Status::kFailed: return "failed";
    case VariantRecord::Status::kMissing: return "missing";
    case VariantRecord::Status::kChanged: return "changed";
  }
  return "missing";
}

void read_values(const Study& study, std::vector<VariantRecord>& records) {
  for (auto& r : records) {
    r.values.assign(study.quantities.size(), QuantityValue{});
    for (size_t q = 0; q < study.quantities.size(); ++q) {
      const auto& spec = study.quantities[q];
      if (!selected(spec.variants, r.variant->name)) {
        r.values[q].error = "not selected for this variant";
        continue;
      }
      if (r.status != VariantRecord::Status::kDone) {
        r.values[q].error = "variant " + to_string(r.status);
        continue;
      }
      r.values[q] = read_quantity(spec, r.folder / "out");
    }
  }
}

namespace {

size_t quantity_index(const Study& s, const std::string& name) {
  for (size_t i = 0; i < s.quantities.size(); ++i)
    if (s.quantities[i].name == name) return i;
  throw Error("internal: quantity '" + name + "' not in the study");
}

const VariantRecord* record_of(const std::vector<VariantRecord>& records, const std::string& name) {
  for (const auto& r : records)
    if (r.variant->name == name) return &r;
  return nullptr;
}

std::string header_of(const QuantitySpec& q) { return q.label + (q.unit.empty() ? "" : " [" + q.unit + "]"); }

}  // namespace

std::vector<TableResult> compute_tables(const Study& study, const std::vector<VariantRecord>& records,
                                        std::vector<std::string>& problems) {
  std::vector<TableResult> out;
  for (const auto& t : study.tables) {
    TableResult res;
    res.spec = &t;
    for (const auto& qn : t.quantities) {
      const auto& q = study.quantities[quantity_index(study, qn)];
      res.columns.push_back({header_of(q), qn, false});
      if (!t.reference.empty()) res.columns.push_back({q.label + " Δ% vs reference", qn, true});
    }
    for (const auto& r : records) {
      if (!selected(t.variants, r.variant->name)) continue;
      TableRow row;
      row.variant = r.variant->name;
      const VariantRecord* ref = nullptr;
      if (!t.reference.empty()) {
        try {
          row.reference = substitute(t.reference, r.variant->axes, t.where);
        } catch (const InputError& e) {
          problems.push_back("table " + t.name + ", row " + row.variant + ": " + e.message());
        }
        ref = record_of(records, row.reference);
        if (!row.reference.empty() && !ref)
          problems.push_back("table " + t.name + ", row " + row.variant + ": reference variant '" + row.reference +
                             "' does not exist");
      }
      for (const auto& col : res.columns) {
        const size_t qi = quantity_index(study, col.quantity);
        const auto& q = study.quantities[qi];
        const QuantityValue& v = r.values[qi];
        TableCell cell;
        if (!col.difference) {
          if (v.ok) {
            cell.text = format_significant(v.value, q.precision);
            cell.value = round_significant(v.value, q.precision);
          } else {
            cell.text = "—";
            if (r.status == VariantRecord::Status::kDone)  // not-done variants are reported once, not per cell
              problems.push_back("table " + t.name + ", " + row.variant + ", " + q.name + ": " + v.error);
          }
        } else if (v.ok && ref && ref->values[qi].ok) {
          const double base = ref->values[qi].value;
          if (base != 0.0) {
            const double pct = 100.0 * (v.value - base) / std::abs(base);
            cell.text = format_percent(pct, t.difference_decimals);
            cell.value = std::strtod(cell.text.c_str(), nullptr);
          } else {
            cell.text = "n/a";
          }
        } else {
          cell.text = "—";
        }
        row.cells.push_back(cell);
      }
      res.rows.push_back(std::move(row));
    }
    out.push_back(std::move(res));
  }
  return out;
}

namespace {

std::string assemble(const std::string& data, const std::string& body, const fs::path& png, const fs::path& svg,
                     ImageSize size) {
  const GnuplotSetup& gs = gnuplot_setup();
  const std::string dims = std::to_string(size.width) + "," + std::to_string(size.height);
  std::string s = "set encoding utf8\n" + data;
  if (gs.has_pngcairo)
    s += "set terminal pngcairo size " + dims + " noenhanced font " + gnuplot_quote(gs.font + ",11") +
         " background rgb 'white'\n";
  else
    s += "set terminal png size " + dims + " noenhanced font " + gnuplot_quote(gs.font + ",10") + "\n";
  s += "set output " + gnuplot_quote(png.string()) + "\n" + body + "set output\n";
  s += "set terminal svg size " + dims + " noenhanced font " + gnuplot_quote(gs.font + ",11") +
       " background rgb 'white'\n";
  s += "set output " + gnuplot_quote(svg.string()) + "\n" + body + "set output\n";
  return s;
}

/// Clustered bar chart of quantities (one cluster per variant) through gnuplot.
void write_bar_chart(const FigureSpec& f, const Study& study, const std::vector<VariantRecord>& records,
                     const std::vector<const VariantRecord*>& drawn, const fs::path& png, const fs::path& svg) {
  std::ostringstream data;
  data << "$bars << EOD\n";
  for (const auto* r : drawn) {
    data << '"' << r->variant->name << '"';
    for (const auto& qn : f.quantities) {
      const auto& v = r->values[quantity_index(study, qn)];
      data << ' ' << (v.ok ? format_significant(v.value, 10) : "?");
    }
    data << '\n';
  }
  data << "EOD\n";
  (void)records;
  std::ostringstream b;
  b << "set datafile missing '?'\nset style data histograms\nset style histogram clustered gap 1\n"
       "set style fill solid 0.85 border -1\nset boxwidth 0.9 relative\nset xtics rotate by -30 left nomirror\n"
       "set ytics mirror\nset tics out\nset grid ytics\nset key top right inside\n";
  b << "set title " << gnuplot_quote(f.title) << " font ',13'\n";
  b << "set xlabel " << gnuplot_quote(f.xlabel) << "\nset ylabel " << gnuplot_quote(f.ylabel) << "\n";
  if (f.y_range) b << "set yrange [" << f.y_range->first << ":" << f.y_range->second << "]\n";
  else b << "set yrange [0:*]\n";
  b << "plot ";
  for (size_t i = 0; i < f.quantities.size(); ++i) {
    const auto& q = study.quantities[quantity_index(study, f.quantities[i])];
    b << (i ? ", " : "") << "$bars using " << (i + 2) << (i == 0 ? ":xtic(1)" : "") << " title "
      << gnuplot_quote(header_of(q));
  }
  b << "\n";
  const int width = std::max(900, 120 + 60 * static_cast<int>(drawn.size() * f.quantities.size()));
  run_gnuplot(assemble(data.str(), b.str(), png, svg, {std::min(width, 2400), 650}), {png, svg},
              "bar chart " + f.name);
}

io::Json table_json(const TableResult& t) {
  io::Json j = io::Json::object();
  j["name"] = t.spec->name;
  j["title"] = t.spec->title;
  j["csv"] = "tables/" + t.spec->name + ".csv";
  j["reference"] = t.spec->reference;
  io::Json cols = io::Json::array();
  for (const auto& c : t.columns) {
    io::Json o = io::Json::object();
    o["header"] = c.header;
    o["quantity"] = c.quantity;
    o["kind"] = c.difference ? "percent_difference" : "value";
    cols.push_back(o);
  }
  j["columns"] = cols;
  io::Json rows = io::Json::array();
  for (const auto& r : t.rows) {
    io::Json o = io::Json::object();
    o["variant"] = r.variant;
    if (!r.reference.empty()) o["reference"] = r.reference;
    io::Json vals = io::Json::array();
    for (const auto& c : r.cells) vals.push_back(std::isfinite(c.value) ? io::Json(c.value) : io::Json());
    o["values"] = vals;
    rows.push_back(o);
  }
  j["rows"] = rows;
  return j;
}

io::Json summary_json(const Study& study, const std::vector<VariantRecord>& records,
                      const std::vector<TableResult>& tables, const std::vector<FigureResult>& figures,
                      const BundleSummary& s, const std::string& command) {
  io::Json j = io::Json::object();
  j["tool"] = "coral-report";
  j["study"] = study.name;
  j["title"] = study.title;
  j["study_file"] = fs::absolute(study.file).lexically_normal().string();
  j["command"] = command;
  j["complete"] = s.complete;
  io::Json vs = io::Json::array();
  io::Json missing = io::Json::array();
  for (const auto& r : records) {
    io::Json o = io::Json::object();
    o["name"] = r.variant->name;
    o["tool"] = r.variant->tool;
    o["status"] = to_string(r.status);
    if (!r.message.empty()) o["message"] = r.message;
    o["folder"] = "variants/" + r.variant->name;
    o["case_file"] = r.variant->case_file.string();
    io::Json ov = io::Json::array();
    for (const auto& x : r.variant->overrides) ov.push_back(x);
    o["overrides"] = ov;
    io::Json axes = io::Json::object();
    for (const auto& [k, v] : r.variant->axes) axes[k] = v;
    o["axes"] = axes;
    o["hash"] = r.hash;
    o["command"] = r.command;
    if (r.exit_code >= 0) o["exit_code"] = r.exit_code;
    if (std::isfinite(r.wall_s)) o["wall_s"] = r.wall_s;
    io::Json q = io::Json::object();
    for (size_t i = 0; i < study.quantities.size(); ++i) {
      const auto& v = r.values[i];
      if (v.ok) q[study.quantities[i].name] = round_significant(v.value, study.quantities[i].precision);
    }
    o["quantities"] = q;
    vs.push_back(o);
    if (r.status != VariantRecord::Status::kDone) missing.push_back(r.variant->name);
  }
  j["variants"] = vs;
  j["missing_variants"] = missing;
  io::Json qs = io::Json::array();
  for (const auto& q : study.quantities) {
    io::Json o = io::Json::object();
    o["name"] = q.name;
    o["label"] = q.label;
    o["unit"] = q.unit;
    o["from"] = q.file;
    o["precision"] = q.precision;
    qs.push_back(o);
  }
  j["quantities"] = qs;
  io::Json ts = io::Json::array();
  for (const auto& t : tables) ts.push_back(table_json(t));
  j["tables"] = ts;
  io::Json fs_ = io::Json::array();
  for (const auto& f : figures) {
    io::Json o = io::Json::object();
    o["name"] = f.spec->name;
    o["title"] = f.spec->title;
    o["png"] = f.png;
    o["svg"] = f.svg;
    io::Json dv = io::Json::array();
    for (const auto& v : f.variants) dv.push_back(v);
    o["variants"] = dv;
    fs_.push_back(o);
  }
  j["figures"] = fs_;
  io::Json pr = io::Json::array();
  for (const auto& p : s.problems) pr.push_back(p);
  j["problems"] = pr;
  return j;
}

}  // namespace

BundleSummary write_bundle(const Study& study, std::vector<VariantRecord>& records, const fs::path& dir,
                           const std::string& command, bool plots) {
  BundleSummary s;
  read_values(study, records);
  for (const auto& r : records)
    if (r.status != VariantRecord::Status::kDone)
      s.problems.push_back("variant " + r.variant->name + " is " + to_string(r.status) +
                           (r.message.empty() ? "" : ": " + r.message));
  const std::vector<TableResult> tables = compute_tables(study, records, s.problems);
  io::OutputSet out(dir);
  for (const auto& t : tables) {
    std::vector<std::string> header{"variant"};
    if (!t.spec->reference.empty()) header.push_back("reference");
    for (const auto& c : t.columns) header.push_back(c.header);
    io::CsvWriter w(out.open("tables/" + t.spec->name + ".csv"), header);
    for (const auto& r : t.rows) {
      std::vector<io::CsvWriter::Cell> cells{r.variant};
      if (!t.spec->reference.empty()) cells.emplace_back(r.reference);
      for (const auto& c : r.cells) cells.emplace_back(std::isfinite(c.value) ? c.text : std::string());
      w.row(cells);
    }
  }
  std::vector<FigureResult> figures;
  for (const auto& f : study.figures) {
    if (!plots) break;
    FigureResult fr;
    fr.spec = &f;
    fr.png = "figures/" + f.name + ".png";
    fr.svg = "figures/" + f.name + ".svg";
    try {
      if (f.kind == FigureSpec::Kind::kOverlay) {
        Figure fig;
        fig.title = f.title;
        fig.xlabel = f.xlabel;
        fig.ylabel = f.ylabel;
        fig.log_x = f.log_x;
        fig.log_y = f.log_y;
        if (f.x_range) fig.x_range = Range{f.x_range->first, f.x_range->second};
        if (f.y_range) fig.y_range = Range{f.y_range->first, f.y_range->second};
        for (const auto& [y, label] : f.hlines) {
          Marker m;
          m.orientation = Marker::Orientation::kHorizontal;
          m.value = y;
          m.label = label;
          fig.markers.push_back(m);
        }
        for (const auto& r : records) {
          if (!selected(f.variants, r.variant->name) || r.status != VariantRecord::Status::kDone) continue;
          Series ser;
          ser.label = r.variant->name;
          try {
            read_overlay(f, r.folder / "out", ser.x, ser.y);
          } catch (const Error& e) {
            s.problems.push_back("figure " + f.name + ", " + r.variant->name + ": " + e.what());
            continue;
          }
          fig.series.push_back(std::move(ser));
          fr.variants.push_back(r.variant->name);
        }
        if (fig.series.empty()) throw Error("no variant has data for it");
        fig.legend = fig.series.size() > 8 ? LegendPosition::kOutsideRight : LegendPosition::kTopRight;
        fr.png_temp = out.reserve(fr.png);
        write_figure(fig, fr.png_temp, out.reserve(fr.svg));
      } else {
        std::vector<const VariantRecord*> drawn;
        for (const auto& r : records)
          if (selected(f.variants, r.variant->name) && r.status == VariantRecord::Status::kDone) {
            drawn.push_back(&r);
            fr.variants.push_back(r.variant->name);
          }
        if (drawn.empty()) throw Error("no variant is done");
        fr.png_temp = out.reserve(fr.png);
        write_bar_chart(f, study, records, drawn, fr.png_temp, out.reserve(fr.svg));
      }
      figures.push_back(fr);
    } catch (const ConfigError&) {
      throw;  // gnuplot missing: the whole bundle cannot be made
    } catch (const Error& e) {
      s.problems.push_back("figure " + f.name + " not drawn: " + e.what());
    }
  }
  s.figures = figures.size();
  s.tables = tables.size();
  bool all_done = true;
  for (const auto& r : records) all_done = all_done && r.status == VariantRecord::Status::kDone;
  s.complete = all_done && s.problems.empty();
  out.open("summary.json") << summary_json(study, records, tables, figures, s, command).dump(2) << "\n";
  out.open("report.md") << report_markdown(study, records, tables, figures, s, command);
  out.open("report.html") << report_html(study, records, tables, figures, s, command);
  out.commit();
  return s;
}

}  // namespace coral::report
