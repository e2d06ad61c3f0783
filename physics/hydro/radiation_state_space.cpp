#include "physics/hydro/radiation_state_space.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

namespace ctvsim::hydro {
namespace {

using cd = std::complex<double>;

// Continuous poles (one per real pole or conjugate pair, Im >= 0) of the order-R balanced
// realisation from the SVD of the Hankel matrix; DT is the Hankel sample interval.
std::vector<cd> realisation_poles(const Eigen::BDCSVD<Eigen::MatrixXd>& svd, const Eigen::MatrixXd& h1, int r,
                                  double dt) {
  const Eigen::VectorXd s_inv_sqrt = svd.singularValues().head(r).cwiseSqrt().cwiseInverse();
  const Eigen::MatrixXd a = s_inv_sqrt.asDiagonal() * (svd.matrixU().leftCols(r).transpose() * h1 *
                                                       svd.matrixV().leftCols(r)) *
                            s_inv_sqrt.asDiagonal();
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(a, false);
  std::vector<cd> poles;
  for (const cd z : eig.eigenvalues()) {
    const double mag = std::abs(z);
    if (!(mag > 1e-8)) continue;
    if (z.imag() < -1e-12 * mag) continue;  // the conjugate of a kept pole
    cd p;
    if (std::abs(z.imag()) <= 1e-12 * mag) {
      if (z.real() < 0.0) continue;  // negative real axis: no continuous pole
      p = cd(std::log(z.real()) / dt, 0.0);
    } else {
      p = std::log(z) / dt;
    }
    // Stability: reflect into the left half plane, at least a small decay.
    const double min_decay = 1e-6 / dt;
    p = cd(-std::max(std::abs(p.real()), min_decay), p.imag());
    poles.push_back(p);
  }
  return poles;
}

// Least-squares residues of POLES fitting Y on times k DT; returns them and the relative RMS error.
std::pair<std::vector<cd>, double> fit_residues(const std::vector<cd>& poles, const Eigen::VectorXd& y, double dt) {
  int cols = 0;
  for (const cd p : poles) cols += p.imag() == 0.0 ? 1 : 2;
  Eigen::MatrixXd basis(y.size(), cols);
  for (Eigen::Index k = 0; k < y.size(); ++k) {
    const double t = static_cast<double>(k) * dt;
    int c = 0;
    for (const cd p : poles) {
      const double e = std::exp(p.real() * t);
      if (p.imag() == 0.0) {
        basis(k, c++) = e;
      } else {
        basis(k, c++) = e * std::cos(p.imag() * t);
        basis(k, c++) = e * std::sin(p.imag() * t);
      }
    }
  }
  const Eigen::VectorXd coef = basis.colPivHouseholderQr().solve(y);
  std::vector<cd> residues;
  int c = 0;
  for (const cd p : poles) {
    if (p.imag() == 0.0) {
      residues.emplace_back(coef(c++), 0.0);
    } else {
      residues.emplace_back(coef(c), -coef(c + 1));
      c += 2;
    }
  }
  const double norm = y.norm();
  const double err = norm > 0.0 ? (basis * coef - y).norm() / norm : 0.0;
  return {residues, err};
}

// Fits one pair from its fine samples Y (interval DT_FINE), Hankel on every STRIDE-th sample.
PairFit fit_pair(const Eigen::VectorXd& y, double dt_fine, int stride, const StateSpaceFitOptions& options) {
  const Eigen::Index n_h = (y.size() - 1) / stride + 1;
  Eigen::VectorXd yh(n_h);
  for (Eigen::Index k = 0; k < n_h; ++k) yh(k) = y(k * stride);
  const double dt_h = dt_fine * stride;
  const Eigen::Index rows = n_h / 2, cols = n_h - rows - 1;
  if (rows < 2 || cols < 2) throw std::runtime_error("state-space fit: memory too short for the Hankel interval");
  Eigen::MatrixXd h0(rows, cols), h1(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    for (Eigen::Index c = 0; c < cols; ++c) {
      h0(r, c) = yh(r + c);
      h1(r, c) = yh(r + c + 1);
    }
  }
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(h0, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& sv = svd.singularValues();
  const int max_r = static_cast<int>(std::min<Eigen::Index>(options.max_order, std::min(rows, cols)));
  PairFit best;
  best.relative_rms_error = std::numeric_limits<double>::infinity();
  for (int r = 1; r <= max_r; ++r) {
    if (!(sv(r - 1) > 1e-13 * sv(0))) break;
    const auto poles = realisation_poles(svd, h1, r, dt_h);
    if (poles.empty()) continue;
    const auto [res, err] = fit_residues(poles, yh, dt_h);
    if (err < best.relative_rms_error) {
      best.poles = poles;
      best.residues = res;
      best.relative_rms_error = err;
      best.order = 0;
      for (const cd p : poles) best.order += p.imag() == 0.0 ? 1 : 2;
    }
    if (err <= options.tolerance) break;
  }
  if (best.poles.empty()) throw std::runtime_error("state-space fit: no stable realisation found");
  // Final residues on every fine sample.
  const auto [res, err] = fit_residues(best.poles, y, dt_fine);
  best.residues = res;
  best.relative_rms_error = err;
  return best;
}

// (e^z - 1) / z and (e^z - 1 - z) / z^2, by series near 0.
std::pair<cd, cd> hold_integrals(cd z) {
  if (std::abs(z) < 0.5) {
    cd e1 = 0.0, e2 = 0.0, term = 1.0;  // term = z^n / (n+1)!
    for (int n = 0; n < 24; ++n) {
      e1 += term;
      const cd term2 = term / static_cast<double>(n + 2);  // z^n / (n+2)!
      e2 += term2;
      term = term * z / static_cast<double>(n + 2);
    }
    return {e1, e2};
  }
  const cd ez = std::exp(z);
  return {(ez - 1.0) / z, (ez - 1.0 - z) / (z * z)};
}

// Advances the states FIRST .. END - 1 of one pair (input velocity UP at the previous step, UC now)
// and writes each one's share Re(c x) of the memory integral into TERM. The per-run arrays are
// apart from the model's and from each other (restrict: the loop vectorises).
void update_pair_states(const RadiationStateSpace& m, int first, int end, double up, double uc,
                        double* __restrict x_re, double* __restrict x_im, double* __restrict term) {
  const double* pr = m.phi_re.data();
  const double* pi = m.phi_im.data();
  const double* gpr = m.g_prev_re.data();
  const double* gpi = m.g_prev_im.data();
  const double* gcr = m.g_curr_re.data();
  const double* gci = m.g_curr_im.data();
  const double* cr = m.c_re.data();
  const double* ci = m.c_im.data();
  for (int s = first; s < end; ++s) {
    const double nr = pr[s] * x_re[s] - pi[s] * x_im[s] + gpr[s] * up + gcr[s] * uc;
    const double ni = pr[s] * x_im[s] + pi[s] * x_re[s] + gpi[s] * up + gci[s] * uc;
    x_re[s] = nr;
    x_im[s] = ni;
    term[s] = cr[s] * nr - ci[s] * ni;
  }
}

}  // namespace

StateSpaceFit fit_state_space(const RetardationFunctions& k, const StateSpaceFitOptions& options,
                              const std::vector<bool>& active) {
  if (!(options.hankel_dt_s > 0.0) || !(options.tolerance > 0.0) || options.max_order < 1) {
    throw std::invalid_argument("state-space fit: hankel_dt_s and tolerance must be > 0, max_order >= 1");
  }
  const int stride = std::max(1, static_cast<int>(std::lround(options.hankel_dt_s / k.dt_s)));
  StateSpaceFit fit;
  fit.n_modes = k.n_modes;
  for (const auto& [i, j] : significant_pairs(k, options.pair_threshold, active)) {
    PairFit p = fit_pair(k.values.col(i * k.n_modes + j), k.dt_s, stride, options);
    p.i = i;
    p.j = j;
    fit.pairs.push_back(std::move(p));
  }
  return fit;
}

double fitted_retardation(const PairFit& fit, double t_s) {
  double sum = 0.0;
  for (std::size_t r = 0; r < fit.poles.size(); ++r) sum += (fit.residues[r] * std::exp(fit.poles[r] * t_s)).real();
  return sum;
}

Eigen::MatrixXcd fitted_transfer(const StateSpaceFit& fit, double omega_rad_s) {
  Eigen::MatrixXcd h = Eigen::MatrixXcd::Zero(fit.n_modes, fit.n_modes);
  const cd s(0.0, omega_rad_s);
  for (const auto& pair : fit.pairs) {
    for (std::size_t r = 0; r < pair.poles.size(); ++r) {
      const cd p = pair.poles[r], c = pair.residues[r];
      if (p.imag() == 0.0) h(pair.i, pair.j) += c / (s - p);
      else h(pair.i, pair.j) += 0.5 * c / (s - p) + 0.5 * std::conj(c) / (s - std::conj(p));
    }
  }
  return h;
}

double max_pole_real_part(const StateSpaceFit& fit) {
  double m = -std::numeric_limits<double>::infinity();
  for (const auto& pair : fit.pairs) {
    for (const cd p : pair.poles) m = std::max(m, p.real());
  }
  return m;
}

double passivity_margin(const StateSpaceFit& fit, std::span<const double> omega_rad_s) {
  const int n = fit.n_modes;
  std::vector<Eigen::MatrixXcd> h;
  Eigen::VectorXd peak = Eigen::VectorXd::Zero(n);
  for (const double w : omega_rad_s) {
    h.push_back(fitted_transfer(fit, w));
    for (int i = 0; i < n; ++i) peak(i) = std::max(peak(i), h.back()(i, i).real());
  }
  // Modes without a positive diagonal do not take part (locked, or noise-only, not fitted).
  std::vector<int> modes;
  for (int i = 0; i < n; ++i) {
    if (peak(i) > 0.0) modes.push_back(i);
  }
  double margin = std::numeric_limits<double>::infinity();
  const auto m = static_cast<Eigen::Index>(modes.size());
  for (const auto& hw : h) {
    Eigen::MatrixXcd s(m, m);
    for (Eigen::Index a = 0; a < m; ++a) {
      for (Eigen::Index b = 0; b < m; ++b) {
        const int i = modes[static_cast<std::size_t>(a)], j = modes[static_cast<std::size_t>(b)];
        s(a, b) = 0.5 * (hw(i, j) + std::conj(hw(j, i))) / std::sqrt(peak(i) * peak(j));
      }
    }
    if (m > 0) margin = std::min(margin, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(s, Eigen::EigenvaluesOnly).eigenvalues().minCoeff());
  }
  return margin;
}

RadiationStateSpace discretise(const StateSpaceFit& fit, double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("state-space discretisation: dt must be > 0");
  std::size_t n = 0;
  for (const auto& pair : fit.pairs) n += pair.poles.size();
  RadiationStateSpace m;
  m.dt_s = dt_s;
  m.n_modes = fit.n_modes;
  const auto size = static_cast<Eigen::Index>(n);
  for (Eigen::ArrayXd* a : {&m.phi_re, &m.phi_im, &m.g_prev_re, &m.g_prev_im, &m.g_curr_re, &m.g_curr_im, &m.c_re, &m.c_im}) {
    a->resize(size);
  }
  m.input.resize(size);
  m.output.resize(size);
  m.pair_begin.resize(static_cast<Eigen::Index>(fit.pairs.size()) + 1);
  Eigen::Index s = 0;
  for (std::size_t p = 0; p < fit.pairs.size(); ++p) {
    const PairFit& pair = fit.pairs[p];
    m.pair_begin(static_cast<Eigen::Index>(p)) = static_cast<int>(s);
    for (std::size_t r = 0; r < pair.poles.size(); ++r, ++s) {
      const cd z = pair.poles[r] * dt_s;
      const cd phi = std::exp(z);
      if (!(std::abs(phi) < 1.0)) {
        throw std::runtime_error("state-space discretisation: pole " + std::to_string(pair.poles[r].real()) + " + " +
                                 std::to_string(pair.poles[r].imag()) + "i of pair (" + std::to_string(pair.i + 1) +
                                 ", " + std::to_string(pair.j + 1) + ") is not stable");
      }
      const auto [e1, e2] = hold_integrals(z);
      const cd g0 = dt_s * e1, g1 = dt_s * e2;
      m.phi_re(s) = phi.real();
      m.phi_im(s) = phi.imag();
      m.g_prev_re(s) = (g0 - g1).real();
      m.g_prev_im(s) = (g0 - g1).imag();
      m.g_curr_re(s) = g1.real();
      m.g_curr_im(s) = g1.imag();
      m.c_re(s) = pair.residues[r].real();
      m.c_im(s) = pair.residues[r].imag();
      m.input(s) = pair.j;
      m.output(s) = pair.i;
    }
  }
  m.pair_begin(static_cast<Eigen::Index>(fit.pairs.size())) = static_cast<int>(s);
  return m;
}

RadiationStateSpaceState make_state(const RadiationStateSpace& model) {
  RadiationStateSpaceState st;
  st.x_re = Eigen::ArrayXd::Zero(model.n_states());
  st.x_im = Eigen::ArrayXd::Zero(model.n_states());
  st.v_prev = Eigen::VectorXd::Zero(model.n_modes);
  st.term = Eigen::ArrayXd::Zero(model.n_states());
  return st;
}

void advance(const RadiationStateSpace& model, RadiationStateSpaceState& state, const Eigen::Ref<const Eigen::VectorXd>& v,
             Eigen::Ref<Eigen::VectorXd> f_rad) {
  f_rad.setZero();
  const int* begin = model.pair_begin.data();
  const auto n_pairs = static_cast<int>(model.pair_begin.size()) - 1;
  for (int p = 0; p < n_pairs; ++p) {
    const int j = model.input(begin[p]);
    update_pair_states(model, begin[p], begin[p + 1], state.v_prev[j], v[j], state.x_re.data(), state.x_im.data(),
                       state.term.data());
  }
  // The shares subtracted from their output in state order (the bits of a plain loop over the
  // states), each pair's sum in a register.
  const double* term = state.term.data();
  for (int p = 0; p < n_pairs; ++p) {
    const int i = model.output(begin[p]);
    double f = f_rad[i];
    for (int s = begin[p]; s < begin[p + 1]; ++s) {
      f -= term[s];
    }
    f_rad[i] = f;
  }
  state.v_prev = v;
}

}  // namespace ctvsim::hydro
