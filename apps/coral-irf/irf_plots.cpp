/// Figures of coral-irf: per body, the six diagonal kernels K_ii(t), the damping B_ii(w) with the
/// tail used (and the state-space fit when present), and A_ii(w) given vs Kramers-Kronig (and the fit's
/// A(inf) + Im K_fit / w); with a fit, a vertical line marks the end of its band.
#include <cctype>
#include <cmath>

#include "coral/core/text.hpp"
#include "common/file_names.hpp"
#include "coral/report/plot.hpp"
#include "irf_run.hpp"

namespace coral::app {

namespace {


/// Unit of a diagonal term: power 0 -> K [N/(m/s)/s], 1 -> B [N s/m], 2 -> A [N s^2/m] (rotations: N m, rad).
std::string unit_label(size_t i, int power) {
  const bool rot = is_rotation(static_cast<int>(i));
  const std::string f = rot ? "N m" : "N", x = rot ? "rad" : "m";
  if (power == 0) return f + "/(" + x + "/s)/s";
  return f + (power == 1 ? " s/" : " s^2/") + x;
}

const hydro::PairFit* find_fit(const IrfGroup& g, size_t i) {
  for (const auto& f : g.fits)
    if (f.i == i && f.j == i) return &f;
  return nullptr;
}

}  // namespace

void write_irf_plots(io::OutputSet& out, const IrfGroup& g) {
  const auto& r = g.result;
  const auto& db = *g.db;
  for (size_t b = 0; b < g.body_names.size(); ++b) {
    report::Panel pk, pb, pa;
    for (report::Panel* p : {&pk, &pb, &pa}) p->rows = 2, p->cols = 3;
    pk.title = "Retardation functions of " + g.body_names[b];
    pb.title = "Radiation damping of " + g.body_names[b];
    pa.title = "Added mass of " + g.body_names[b] + ": data vs Kramers-Kronig from K(t)";
    for (int d = 0; d < 6; ++d) {
      const size_t i = 6 * b + static_cast<size_t>(d);
      const long pi = r.pair_index(i, i);
      report::Figure fk, fb, fa;
      fk.title = fb.title = fa.title = dof_name(d);
      fk.xlabel = "Time [s]";
      fk.ylabel = "K [" + unit_label(i, 0) + "]";
      fb.xlabel = fa.xlabel = "Frequency [rad/s]";
      fb.ylabel = "B [" + unit_label(i, 1) + "]";
      fa.ylabel = "A [" + unit_label(i, 2) + "]";
      if (pi >= 0) {
        const auto& p = r.pairs[static_cast<size_t>(pi)];
        report::Series sk;
        sk.label = "K(t)";
        const size_t n = std::max<size_t>(r.samples_to_length(), 2);
        for (size_t q = 0; q < n; ++q) sk.x.push_back(r.time[q]), sk.y.push_back(r.k(static_cast<Eigen::Index>(q), pi));
        fk.series.push_back(std::move(sk));
        fk.markers.push_back({report::Marker::Orientation::kVertical, p.length, "length " + format_number(p.length, 3) + " s",
                              report::Axis::kY1, std::nullopt});
        report::Series sb, st, sa, skk;
        sb.label = "data";
        sa.label = "data";
        skk.label = "Kramers-Kronig";
        for (size_t q = 0; q < r.omega.size(); ++q) {
          sb.x.push_back(r.omega[q]), sb.y.push_back(db.damping_table()[q](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)));
          sa.x.push_back(r.omega[q]), sa.y.push_back(db.added_mass_table()[q](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)));
          skk.x.push_back(r.omega[q]), skk.y.push_back(p.a_kk[q]);
        }
        fb.series.push_back(std::move(sb));
        if (p.tail.active) {
          st.label = "tail p = " + format_number(p.tail.p, 3);
          for (double w = p.tail.omega0; w <= 1.5 * p.tail.omega0; w += 0.01 * p.tail.omega0)
            st.x.push_back(w), st.y.push_back(p.tail.value(w));
          fb.series.push_back(std::move(st));
        }
        if (const hydro::PairFit* f = find_fit(g, i)) {
          report::Series sf;
          sf.label = "state space (" + std::to_string(f->fit.order) + " states)";
          for (size_t q = 0; q < 300; ++q) {
            const double w = r.omega.front() + (1.5 * r.omega.back() - r.omega.front()) * static_cast<double>(q) / 299.0;
            sf.x.push_back(w), sf.y.push_back(f->fit.eval(w).real());
          }
          fb.series.push_back(std::move(sf));
        }
        fa.series.push_back(std::move(sa));
        fa.series.push_back(std::move(skk));
        if (const hydro::PairFit* f = find_fit(g, i)) {
          // A_fit = A(inf) + Im K_fit(i w) / w, and the end of the fit band in both frequency plots
          report::Series sf;
          sf.label = "state space";
          const double ainf = g.a_inf_fit(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i));
          for (size_t q = 0; q < 300; ++q) {
            const double w = r.omega.front() + (1.5 * r.omega.back() - r.omega.front()) * static_cast<double>(q) / 299.0;
            sf.x.push_back(w), sf.y.push_back(ainf + f->fit.eval(w).imag() / w);
          }
          fa.series.push_back(std::move(sf));
          for (report::Figure* fig : {&fb, &fa})
            fig->markers.push_back({report::Marker::Orientation::kVertical, g.ss.band.omega_max, "fit band",
                                    report::Axis::kY1, std::string("gray")});
        }
        fa.markers.push_back({report::Marker::Orientation::kHorizontal, p.a_inf, "A(inf) Ogilvie", report::Axis::kY1, std::nullopt});
        if (p.a_inf_given)
          fa.markers.push_back({report::Marker::Orientation::kHorizontal, *p.a_inf_given, "PER = 0", report::Axis::kY1, std::string("red")});
      }
      fk.legend = report::LegendPosition::kNone;
      pk.figures.push_back(std::move(fk));
      pb.figures.push_back(std::move(fb));
      pa.figures.push_back(std::move(fa));
    }
    const std::string stem = file_safe(g.body_names[b]);
    report::write_panel(pk, out.reserve("irf_" + stem + ".png"), out.reserve("irf_" + stem + ".svg"));
    report::write_panel(pb, out.reserve("damping_" + stem + ".png"), out.reserve("damping_" + stem + ".svg"));
    report::write_panel(pa, out.reserve("added_mass_" + stem + ".png"), out.reserve("added_mass_" + stem + ".svg"));
  }
}

}  // namespace coral::app
