// Tests of physics/waves/realisation.cpp: determinism of the keyed phases and the statistics of the
// synthesised elevation. References: ensemble variance = m0 within its sampling error
// (docs/design/PHYSICS.md section 7; bounds derived in each case), and a Welch (1967) spectral
// estimate against S(w).
#include "physics/waves/realisation.hpp"

#include <doctest/doctest.h>

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <numbers>
#include <vector>

#include "physics/waves/spectrum.hpp"
#include "physics/waves/synthesis.hpp"

using namespace ctvsim::waves;

namespace {

WaveDiscretisation case_discretisation(const RecordGrid& grid, double gamma, double spreading_s, bool random_amplitudes) {
  SeaState sea;
  sea.hs_m = 2.0;
  sea.tp_s = 8.0;
  sea.gamma = gamma;
  sea.spreading_s = spreading_s;
  sea.heading_deg = 15.0;
  WaveSettings settings;
  settings.n_directions = 7;
  settings.random_amplitudes = random_amplitudes;
  return discretise(sea, settings, Water{}, grid);
}

// Bit-level equality of two components' phases and amplitudes.
bool identical(const WaveComponents& a, const WaveComponents& b) {
  return (a.phase_rad.array() == b.phase_rad.array()).all() && (a.amplitude_m.array() == b.amplitude_m.array()).all();
}

}  // namespace

TEST_CASE("realisation: same key, same bits; any other key field gives other phases") {
  const RecordGrid grid = make_record_grid(200.0, 0.1);
  const WaveDiscretisation d = case_discretisation(grid, 3.3, 10.0, true);
  const PhaseKey key{99, 1, 15.0, 42};
  const WaveComponents a = realise(d, key);
  const WaveComponents b = realise(d, key);
  CHECK(identical(a, b));
  CHECK((a.phase_rad.array() >= 0.0).all());
  CHECK((a.phase_rad.array() < 2.0 * std::numbers::pi).all());
  for (const PhaseKey other : {PhaseKey{100, 1, 15.0, 42}, PhaseKey{99, 2, 15.0, 42}, PhaseKey{99, 1, 30.0, 42},
                               PhaseKey{99, 1, 15.0, 43}}) {
    const WaveComponents c = realise(d, other);
    CHECK((c.phase_rad.array() != a.phase_rad.array()).count() == a.phase_rad.size());
  }
  // Component (i, j) keeps its phase whatever the number of directions or frequencies.
  CHECK(a.phase_rad(3, 2) == phase_from_bits(component_random_words(key, 3, 2)[0]));
  // Realising into reused storage gives the same bits as a fresh realisation.
  WaveComponents reused = realise(d, PhaseKey{1, 1, 1.0, 1});
  realise(d, key, reused);
  CHECK(identical(reused, a));
}

TEST_CASE("realisation: ensemble variance of the synthesised elevation equals m0 within 4 sigma") {
  // Deterministic amplitudes, random phases. Estimator: mean of eta^2 over R realisations and K
  // instants t_q. Its variance is (1 / (R K^2)) sum_{q,q'} Cov(eta_q^2, eta_q'^2) with
  // Cov <= 2 rho(t_q - t_q')^2, rho(tau) = sum a^2/2 cos(w tau) (Gaussian bound; the finite sum of
  // cosines has slightly lighter tails). Tested bound: |estimate - m0| <= 4 sigma.
  const RecordGrid grid = make_record_grid(600.0, 0.2);
  const WaveDiscretisation d = case_discretisation(grid, 3.3, 10.0, false);
  const double m0 = 2.0 * 2.0 / 16.0;
  constexpr int kRealisations = 200;
  constexpr int kInstants = 60;
  constexpr Eigen::Index kStride = 50;  // 10 s between instants
  WaveSynthesiser synthesiser(grid);
  Eigen::MatrixXd series;
  double sum = 0.0;
  for (int r = 0; r < kRealisations; ++r) {
    const WaveComponents c = realise(d, PhaseKey{7, 0, 15.0, static_cast<std::uint64_t>(r)});
    synthesiser.synthesise(c, std::vector<Eigen::MatrixXcd>{elevation_transfer(c, 0.0, 0.0)}, series);
    for (int q = 0; q < kInstants; ++q) {
      sum += series(q * kStride, 0) * series(q * kStride, 0);
    }
  }
  const double estimate = sum / (kRealisations * kInstants);
  double covariance_sum = 0.0;
  for (int q = 0; q < kInstants; ++q) {
    for (int p = 0; p < kInstants; ++p) {
      const double tau = static_cast<double>((q - p) * kStride) * grid.dt_s;
      double rho = 0.0;
      for (Eigen::Index i = 0; i < d.omega_rad_s.size(); ++i) {
        rho += 0.5 * d.amplitude_m.row(i).squaredNorm() * std::cos(d.omega_rad_s(i) * tau);
      }
      covariance_sum += 2.0 * rho * rho;
    }
  }
  const double sigma = std::sqrt(covariance_sum / kRealisations) / kInstants;
  MESSAGE("ensemble variance " << estimate << " m^2 vs m0 " << m0 << ", 4 sigma = " << 4.0 * sigma);
  CHECK(sigma < 0.05 * m0);
  CHECK(std::abs(estimate - m0) <= 4.0 * sigma);
}

TEST_CASE("realisation: Rayleigh amplitudes have mean variance m0 within 4 sigma; records obey Parseval") {
  // With a_ij^2 exponential of mean a_det^2, the variance sum a^2/2 has mean m0 and standard deviation
  // sqrt(sum (a_det^2/2)^2). Over one FFT period the record's mean square at the origin equals
  // sum_i |sum_j a_ij e^{i phi_ij}|^2 / 2 (Parseval; directions at one frequency interfere).
  const RecordGrid grid = make_record_grid(400.0, 0.2);
  const WaveDiscretisation d = case_discretisation(grid, 1.0, 2.0, true);
  const double m0 = 0.25;
  constexpr int kRealisations = 100;
  const double sigma_one = std::sqrt((0.5 * d.amplitude_m.array().square()).square().sum());
  WaveSynthesiser synthesiser(grid);
  Eigen::MatrixXd series;
  double sum = 0.0;
  for (int r = 0; r < kRealisations; ++r) {
    const WaveComponents c = realise(d, PhaseKey{3, 1, 15.0, static_cast<std::uint64_t>(r)});
    const double variance = component_variance_m2(c);
    sum += variance;
    if (r < 3) {
      synthesiser.synthesise(c, std::vector<Eigen::MatrixXcd>{elevation_transfer(c, 0.0, 0.0)}, series);
      const double record_mean_square = series.col(0).head(grid.fft_length).squaredNorm() / grid.fft_length;
      const double parseval = 0.5 * incident_complex_amplitudes(c).rowwise().sum().squaredNorm();
      CHECK(record_mean_square == doctest::Approx(parseval).epsilon(1e-12));
    }
  }
  const double sigma = sigma_one / std::sqrt(kRealisations);
  MESSAGE("Rayleigh mean variance " << sum / kRealisations << " vs m0 " << m0 << ", 4 sigma = " << 4.0 * sigma);
  CHECK(std::abs(sum / kRealisations - m0) <= 4.0 * sigma);
}

TEST_CASE("realisation: a Welch estimate of the synthesised elevation follows S(w) around the peak") {
  // Pierson-Moskowitz (gamma = 1, broad peak, so the Hann window's smoothing bias is below 2 %),
  // long-crested, 20 realisations x 2048 s records at 0.25 s, Hann segments of 512 samples (128 s)
  // with 50 % overlap: about 600 segments, so a bin's relative standard error is about 6 % and the
  // band mean's about 1.5 %. Tested: each bin in [0.75 wp, 1.6 wp] within 25 %, the band mean within 5 %.
  const RecordGrid grid = make_record_grid(2048.0, 0.25);
  const WaveDiscretisation d = case_discretisation(grid, 1.0, std::numeric_limits<double>::infinity(), false);
  const JonswapSpectrum spectrum(2.0, 8.0, 1.0);
  constexpr int kRealisations = 20;
  constexpr int kSegment = 512;
  const double dt = grid.dt_s;
  std::vector<double> window(kSegment);
  double window_power = 0.0;
  for (int n = 0; n < kSegment; ++n) {
    window[static_cast<std::size_t>(n)] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * n / kSegment));
    window_power += window[static_cast<std::size_t>(n)] * window[static_cast<std::size_t>(n)];
  }
  Eigen::FFT<double> fft;
  std::vector<double> segment(kSegment);
  std::vector<std::complex<double>> transform;
  std::vector<double> psd(kSegment / 2 + 1, 0.0);
  int n_segments = 0;
  WaveSynthesiser synthesiser(grid);
  Eigen::MatrixXd series;
  for (int r = 0; r < kRealisations; ++r) {
    const WaveComponents c = realise(d, PhaseKey{5, 0, 15.0, static_cast<std::uint64_t>(r)});
    synthesiser.synthesise(c, std::vector<Eigen::MatrixXcd>{elevation_transfer(c, 0.0, 0.0)}, series);
    for (Eigen::Index start = 0; start + kSegment <= series.rows(); start += kSegment / 2) {
      for (int n = 0; n < kSegment; ++n) {
        segment[static_cast<std::size_t>(n)] = window[static_cast<std::size_t>(n)] * series(start + n, 0);
      }
      fft.fwd(transform, segment);
      for (std::size_t m = 0; m < psd.size(); ++m) {
        // One-sided density per rad/s: 2 |X|^2 dt / (2 pi sum w^2).
        psd[m] += 2.0 * std::norm(transform[m]) * dt / (2.0 * std::numbers::pi * window_power);
      }
      ++n_segments;
    }
  }
  const double d_omega_segment = 2.0 * std::numbers::pi / (kSegment * dt);
  const double wp = spectrum.omega_peak_rad_s();
  double ratio_sum = 0.0;
  int n_bins = 0;
  for (std::size_t m = 1; m < psd.size(); ++m) {
    const double omega = static_cast<double>(m) * d_omega_segment;
    if (omega < 0.75 * wp || omega > 1.6 * wp) {
      continue;
    }
    const double ratio = psd[m] / n_segments / spectrum.density_m2_s(omega);
    CHECK(ratio == doctest::Approx(1.0).epsilon(0.25));
    ratio_sum += ratio;
    ++n_bins;
  }
  MESSAGE("Welch/S mean over " << n_bins << " bins near the peak: " << ratio_sum / n_bins << " (" << n_segments
                               << " segments)");
  CHECK(n_bins >= 10);
  CHECK(ratio_sum / n_bins == doctest::Approx(1.0).epsilon(0.05));
}
