#include "coral/hydro/qtf_synthesis.hpp"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "coral/core/error.hpp"
#include "coral/core/log.hpp"
#include "coral/core/text.hpp"

namespace coral::hydro {

namespace {

/// The pairwise matrix that multiplies A_i A_j^* (difference) or A_i A_j (sum) for i > j:
/// Q_ij + conj Q_ji (difference), Q_ij + Q_ji (sum); bilinear interpolation commutes with both.
CMatX pair_matrix(const CMatX& m, QtfKind kind) {
  if (kind == QtfKind::kDifference) return m + m.adjoint();
  return m + m.transpose();
}

struct FftwPlan {
  int n = 0;
  double* out = nullptr;
  fftw_complex* in = nullptr;
  fftw_plan plan = nullptr;
  explicit FftwPlan(int n_) : n(n_) {
    out = fftw_alloc_real(static_cast<size_t>(n));
    in = fftw_alloc_complex(static_cast<size_t>(n / 2 + 1));
    if (!out || !in) throw NumericalError("QTF synthesis: cannot allocate FFT buffers of length " + std::to_string(n));
    plan = fftw_plan_dft_c2r_1d(n, in, out, FFTW_ESTIMATE);
  }
  ~FftwPlan() {
    if (plan) fftw_destroy_plan(plan);
    fftw_free(out);
    fftw_free(in);
  }
  FftwPlan(const FftwPlan&) = delete;
  FftwPlan& operator=(const FftwPlan&) = delete;
  void clear() { std::fill(reinterpret_cast<double*>(in), reinterpret_cast<double*>(in) + 2 * (n / 2 + 1), 0.0); }
  void set(long m, Complex v) {
    in[m][0] = v.real();
    in[m][1] = v.imag();
  }
};

}  // namespace

QtfSynthesis::QtfSynthesis(const env::WaveComponents& waves, const QtfTable* difference, const QtfTable* sum,
                           std::vector<size_t> dofs)
    : waves_(waves), diff_(difference), sum_(sum), dofs_(std::move(dofs)) {
  const size_t n = waves_.omega.size();
  if (waves_.amplitude.size() != n || waves_.phase.size() != n || waves_.heading.size() != n)
    throw ConfigError("QTF synthesis: wave components with inconsistent sizes");
  for (const QtfTable* t : {diff_, sum_})
    if (t)
      for (size_t d : dofs_)
        if (d >= t->ndof()) throw ConfigError("QTF synthesis: DOF " + std::to_string(d + 1) + " is not in " + t->source);
  for (double b : waves_.heading) heading_deg_.push_back(b * kRadToDeg);
  for (size_t i = 0; i < n && !diagonal_heading_; ++i)
    if (std::abs(std::remainder(heading_deg_[i] - heading_deg_[0], 360.0)) > 1e-9) diagonal_heading_ = true;
  // variance outside the QTF frequency grids
  double total = 0, outside = 0;
  for (size_t i = 0; i < n; ++i) {
    const double v = 0.5 * waves_.amplitude[i] * waves_.amplitude[i];
    total += v;
    bool out = false;
    for (const QtfTable* t : {diff_, sum_})
      if (t && bracket_omega(t->omega, waves_.omega[i]).outside) out = true;
    if (out) outside += v;
  }
  out_of_range_ = total > 0 ? outside / total : 0.0;
  // check the headings against the grids once (ConfigError names the heading)
  for (const QtfTable* t : {diff_, sum_})
    if (t)
      for (size_t i = 0; i < n; ++i) (void)bracket_heading(t->headings_deg, heading_deg_[i]);
  if (waves_.record_length && waves_.index.size() == n && waves_.grid_step > 0 && n > 0) build_coefficients();
}

void QtfSynthesis::build_coefficients() {
  const size_t n = waves_.omega.size();
  for (size_t i = 1; i < n; ++i)
    if (waves_.index[i] <= waves_.index[i - 1])
      throw ConfigError("QTF synthesis: record-length components must have increasing frequency indices");
  kmin_ = waves_.index.front();
  kmax_ = waves_.index.back();
  std::vector<Complex> a(n), ac(n);
  for (size_t i = 0; i < n; ++i) {
    a[i] = std::polar(waves_.amplitude[i], waves_.phase[i]);
    ac[i] = std::conj(a[i]);
  }
  const auto ny = static_cast<Eigen::Index>(kmax_ - kmin_ + 1);
  const auto nz = static_cast<Eigen::Index>(2 * (kmax_ - kmin_) + 1);
  y_.assign(dofs_.size(), CVecX());
  z_.assign(dofs_.size(), CVecX());
  for (const QtfTable* t : {diff_, sum_}) {
    if (!t) continue;
    const bool is_diff = t == diff_;
    std::vector<OmegaBracket> br(n);
    for (size_t i = 0; i < n; ++i) br[i] = bracket_omega(t->omega, waves_.omega[i]);
    std::vector<size_t> j0(n), j1(n);
    std::vector<double> wj(n);
    for (size_t i = 0; i < n; ++i) {
      j0[i] = br[i].i0;
      j1[i] = br[i].i1;
      wj[i] = br[i].w;
    }
    for (size_t s = 0; s < dofs_.size(); ++s) {
      CVecX c = CVecX::Zero(is_diff ? ny : nz);
      const size_t dof = dofs_[s];
      if (!diagonal_heading_) {
        // one heading: rows i0 and i1 of the pair matrix are contiguous columns of its transpose
        const CMatX mt = pair_matrix(qtf_at_heading(*t, heading_deg_[0])[dof], t->kind).transpose();
        for (size_t i = 0; i < n; ++i) {
          const Complex* r0 = mt.col(static_cast<Eigen::Index>(j0[i])).data();
          const Complex* r1 = mt.col(static_cast<Eigen::Index>(j1[i])).data();
          const double u = wj[i];
          // interp2 (qtf_table.hpp) of the pair matrix at (omega_i, omega_j)
          auto q = [&](size_t j) {
            const double v = wj[j];
            if (u >= v) return (1.0 - u) * r0[j0[j]] + (u - v) * r1[j0[j]] + v * r1[j1[j]];
            return (1.0 - v) * r0[j0[j]] + (v - u) * r0[j1[j]] + u * r1[j1[j]];
          };
          const long ki = waves_.index[i];
          const Complex ai = a[i];
          if (is_diff) {
            for (size_t j = 0; j < i; ++j) c[ki - waves_.index[j]] += ai * ac[j] * q(j);
            c[0] += 0.5 * std::norm(ai) * q(i);
          } else {
            for (size_t j = 0; j < i; ++j) c[ki + waves_.index[j] - 2 * kmin_] += ai * a[j] * q(j);
            c[2 * (ki - kmin_)] += 0.5 * ai * ai * q(i);
          }
        }
      } else {
        // spread sea: QTF at the mean heading of every pair (diagonal-heading approximation)
        std::vector<CMatX> pm;
        for (size_t h = 0; h < t->headings_deg.size(); ++h) pm.push_back(pair_matrix(t->q[h][dof], t->kind));
        for (size_t i = 0; i < n; ++i)
          for (size_t j = 0; j <= i; ++j) {
            const HeadingBracket hb = bracket_heading(t->headings_deg, mean_heading_deg(heading_deg_[i], heading_deg_[j]));
            Complex q = interp2(pm[hb.i0], br[i], br[j]);
            if (hb.i0 != hb.i1) q = (1.0 - hb.w) * q + hb.w * interp2(pm[hb.i1], br[i], br[j]);
            const double f = i == j ? 0.5 : 1.0;
            if (is_diff) c[waves_.index[i] - waves_.index[j]] += f * a[i] * ac[j] * q;
            else c[waves_.index[i] + waves_.index[j] - 2 * kmin_] += f * a[i] * a[j] * q;
          }
      }
      (is_diff ? y_ : z_)[s] = std::move(c);
    }
  }
}

bool QtfSynthesis::fft_possible(double dt, size_t nt, std::string* why) const {
  auto no = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(waves_.record_length && waves_.index.size() == waves_.omega.size() && waves_.grid_step > 0))
    return no("the wave components are not on a record-length grid");
  if (waves_.omega.empty()) return no("no wave components");
  const double period = kTwoPi / waves_.grid_step;
  const double ratio = period / dt;
  const double nfft = std::round(ratio);
  if (!(dt > 0) || std::abs(ratio - nfft) > 1e-9 * ratio)
    return no("the time step " + format_number(dt) + " s does not divide the record length " + format_number(period) + " s");
  if (static_cast<double>(nt) > nfft) return no("the record is longer than the wave grid's period");
  const long top = sum_ ? 2 * kmax_ : kmax_ - kmin_;
  if (2 * top >= static_cast<long>(nfft))
    return no("the time step " + format_number(dt) + " s is too coarse for the highest second-order frequency " +
              format_number(static_cast<double>(top) * waves_.grid_step, 4) + " rad/s (Nyquist " +
              format_number(kPi / dt, 4) + " rad/s)");
  return true;
}

SecondOrderRecord QtfSynthesis::synthesise(double dt, size_t nt) const {
  std::string why;
  if (fft_possible(dt, nt, &why)) return synthesise_fft(dt, nt);
  const double n = static_cast<double>(waves_.omega.size());
  if (n * n * static_cast<double>(nt) > 1e9)
    log::warning("QTF synthesis by the direct double sum (" + why + "): O(N^2 Nt) with N = " +
                 std::to_string(waves_.omega.size()) + ", Nt = " + std::to_string(nt));
  return synthesise_direct(dt, nt);
}

SecondOrderRecord QtfSynthesis::synthesise_fft(double dt, size_t nt) const {
  std::string why;
  if (!fft_possible(dt, nt, &why)) throw ConfigError("QTF synthesis by FFT impossible: " + why);
  const int nfft = static_cast<int>(std::lround(kTwoPi / waves_.grid_step / dt));
  SecondOrderRecord r;
  r.fft = true;
  r.dofs = dofs_;
  r.time.resize(nt);
  for (size_t k = 0; k < nt; ++k) r.time[k] = static_cast<double>(k) * dt;
  FftwPlan p(nfft);  // one plan for every DOF and kind
  auto run = [&](const CVecX& c, long offset) {
    p.clear();
    for (Eigen::Index m = 0; m < c.size(); ++m) {
      const long mm = m + offset;
      if (mm == 0) p.set(0, Complex(c[m].real(), 0.0));
      else p.set(mm, 0.5 * c[m]);
    }
    fftw_execute(p.plan);
    VecX v(static_cast<Eigen::Index>(nt));
    for (size_t k = 0; k < nt; ++k) v[static_cast<Eigen::Index>(k)] = p.out[k];
    return v;
  };
  for (size_t s = 0; s < dofs_.size(); ++s) {
    if (diff_) {
      r.difference.push_back(run(y_[s], 0));
      r.mean.push_back(y_[s][0].real());
    }
    if (sum_) r.sum.push_back(run(z_[s], 2 * kmin_));
  }
  if (!diff_) r.mean.assign(dofs_.size(), 0.0);
  return r;
}

SecondOrderRecord QtfSynthesis::synthesise_direct(double dt, size_t nt) const {
  const size_t n = waves_.omega.size();
  const auto ni = static_cast<Eigen::Index>(n);
  SecondOrderRecord r;
  r.dofs = dofs_;
  r.time.resize(nt);
  for (size_t k = 0; k < nt; ++k) r.time[k] = static_cast<double>(k) * dt;
  CVecX a(ni);
  for (size_t i = 0; i < n; ++i) a[static_cast<Eigen::Index>(i)] = std::polar(waves_.amplitude[i], waves_.phase[i]);
  for (size_t s = 0; s < dofs_.size(); ++s)
    for (const QtfTable* t : {diff_, sum_}) {
      if (!t) continue;
      CMatX q(ni, ni);
      for (size_t i = 0; i < n; ++i)
        for (size_t j = 0; j < n; ++j)
          q(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
              qtf_value(*t, dofs_[s], waves_.omega[i], waves_.omega[j], heading_deg_[i], heading_deg_[j]);
      VecX f(static_cast<Eigen::Index>(nt));
      CVecX e(ni);
      for (size_t k = 0; k < nt; ++k) {
        for (size_t i = 0; i < n; ++i)
          e[static_cast<Eigen::Index>(i)] = a[static_cast<Eigen::Index>(i)] * std::polar(1.0, waves_.omega[i] * r.time[k]);
        const Complex v = t == diff_ ? (e.transpose() * q * e.conjugate())(0, 0) : (e.transpose() * q * e)(0, 0);
        f[static_cast<Eigen::Index>(k)] = v.real();
      }
      if (t == diff_) {
        double mean = 0;
        for (Eigen::Index i = 0; i < ni; ++i) mean += std::norm(a[i]) * q(i, i).real();
        r.mean.push_back(mean);
        r.difference.push_back(std::move(f));
      } else {
        r.sum.push_back(std::move(f));
      }
    }
  if (!diff_) r.mean.assign(dofs_.size(), 0.0);
  return r;
}

}  // namespace coral::hydro
