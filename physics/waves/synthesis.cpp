#include "physics/waves/synthesis.hpp"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/waves/elevation_phase.hpp"

namespace ctvsim::waves {

namespace {

// Throws unless every transfer matrix has the components' n_freq x n_dir shape.
void check_transfers(const WaveComponents& components, std::span<const Eigen::MatrixXcd> transfers) {
  for (std::size_t s = 0; s < transfers.size(); ++s) {
    if (transfers[s].rows() != components.n_frequencies() || transfers[s].cols() != components.n_directions()) {
      throw std::invalid_argument("wave transfer " + std::to_string(s) + " is " +
                                  std::to_string(transfers[s].rows()) + " x " + std::to_string(transfers[s].cols()) +
                                  ", expected n_freq x n_dir = " + std::to_string(components.n_frequencies()) +
                                  " x " + std::to_string(components.n_directions()));
    }
  }
}

// True when two record grids sample identically.
bool same_grid(const RecordGrid& a, const RecordGrid& b) {
  return a.dt_s == b.dt_s && a.n_samples == b.n_samples && a.fft_length == b.fft_length;
}

}  // namespace

Eigen::MatrixXcd elevation_transfer(const WaveComponents& components, double x_W_m, double y_W_m) {
  Eigen::MatrixXcd transfer(components.n_frequencies(), components.n_directions());
  for (Eigen::Index j = 0; j < components.n_directions(); ++j) {
    for (Eigen::Index i = 0; i < components.n_frequencies(); ++i) {
      transfer(i, j) = elevation_phase(components.k_rad_m(i), components.beta_rad(j), x_W_m, y_W_m);
    }
  }
  return transfer;
}

Eigen::MatrixXcd incident_complex_amplitudes(const WaveComponents& components) {
  Eigen::MatrixXcd incident(components.n_frequencies(), components.n_directions());
  for (Eigen::Index j = 0; j < incident.cols(); ++j) {
    for (Eigen::Index i = 0; i < incident.rows(); ++i) {
      incident(i, j) = std::polar(components.amplitude_m(i, j), components.phase_rad(i, j));
    }
  }
  return incident;
}

void sum_over_directions(const Eigen::MatrixXcd& incident_amplitudes, std::span<const Eigen::MatrixXcd> transfers,
                         Eigen::MatrixXcd& per_frequency) {
  const auto n_signals = static_cast<Eigen::Index>(transfers.size());
  per_frequency.resize(incident_amplitudes.rows(), n_signals);
  for (Eigen::Index s = 0; s < n_signals; ++s) {
    const Eigen::MatrixXcd& transfer = transfers[static_cast<std::size_t>(s)];
    if (transfer.rows() != incident_amplitudes.rows() || transfer.cols() != incident_amplitudes.cols()) {
      throw std::invalid_argument("wave transfer " + std::to_string(s) + " is " + std::to_string(transfer.rows()) +
                                  " x " + std::to_string(transfer.cols()) + ", expected " +
                                  std::to_string(incident_amplitudes.rows()) + " x " +
                                  std::to_string(incident_amplitudes.cols()));
    }
    per_frequency.col(s) = transfer.cwiseProduct(incident_amplitudes).rowwise().sum();
  }
}

// FFT plan (unscaled, half-spectrum real inverse) and the buffers it works in.
struct WaveSynthesiser::FftState {
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> half_spectrum;  // bins 0 .. N/2
  std::vector<double> period;                       // one FFT period, N samples
};

WaveSynthesiser::WaveSynthesiser(const RecordGrid& grid) : grid_(grid), fft_(std::make_unique<FftState>()) {
  if (grid.fft_length < 4 || grid.fft_length % 4 != 0 || grid.n_samples < 1 || grid.n_samples > grid.fft_length + 1) {
    throw std::invalid_argument("record grid needs fft_length a positive multiple of 4 and 1 <= n_samples <= "
                                "fft_length + 1, got fft_length " + std::to_string(grid.fft_length) +
                                ", n_samples " + std::to_string(grid.n_samples));
  }
  fft_->fft.SetFlag(Eigen::FFT<double>::Unscaled);
  fft_->fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
  fft_->half_spectrum.assign(static_cast<std::size_t>(grid.fft_length / 2 + 1), {0.0, 0.0});
  fft_->period.assign(static_cast<std::size_t>(grid.fft_length), 0.0);
}

WaveSynthesiser::~WaveSynthesiser() = default;
WaveSynthesiser::WaveSynthesiser(WaveSynthesiser&&) noexcept = default;
WaveSynthesiser& WaveSynthesiser::operator=(WaveSynthesiser&&) noexcept = default;

void WaveSynthesiser::synthesise(const WaveComponents& components, const Eigen::MatrixXcd& per_frequency,
                                 Eigen::MatrixXd& series) {
  if (!same_grid(components.grid, grid_)) {
    throw std::invalid_argument("wave components were made for another record grid (fft_length " +
                                std::to_string(components.grid.fft_length) + ", this synthesiser " +
                                std::to_string(grid_.fft_length) + ")");
  }
  if (per_frequency.rows() != components.n_frequencies()) {
    throw std::invalid_argument("per-frequency amplitudes have " + std::to_string(per_frequency.rows()) +
                                " rows, expected n_freq = " + std::to_string(components.n_frequencies()));
  }
  const Eigen::Index n_signals = per_frequency.cols();
  series.resize(grid_.n_samples, n_signals);
  const Eigen::Index n_freq = components.n_frequencies();

  if (!components.first_harmonic) {
    // Off the FFT grid (one regular wave): evaluate the few harmonics directly.
    series.setZero();
    for (Eigen::Index k = 0; k < grid_.n_samples; ++k) {
      const double t_s = static_cast<double>(k) * grid_.dt_s;
      for (Eigen::Index i = 0; i < n_freq; ++i) {
        const std::complex<double> rotation = std::polar(1.0, components.omega_rad_s(i) * t_s);
        for (Eigen::Index s = 0; s < n_signals; ++s) {
          series(k, s) += (per_frequency(i, s) * rotation).real();
        }
      }
    }
    return;
  }

  const std::int64_t first = *components.first_harmonic;
  const std::int64_t n_fft = grid_.fft_length;
  if (first < 1 || first + n_freq > n_fft / 2) {
    throw std::invalid_argument("wave harmonics " + std::to_string(first) + " .. " +
                                std::to_string(first + n_freq - 1) + " do not fit below the Nyquist bin " +
                                std::to_string(n_fft / 2));
  }
  std::vector<std::complex<double>>& half = fft_->half_spectrum;
  std::vector<double>& period = fft_->period;
  for (Eigen::Index s = 0; s < n_signals; ++s) {
    for (Eigen::Index i = 0; i < n_freq; ++i) {
      half[static_cast<std::size_t>(first + i)] = 0.5 * per_frequency(i, s);
    }
    fft_->fft.inv(period.data(), half.data(), static_cast<Eigen::Index>(n_fft));
    double* column = series.col(s).data();
    const std::int64_t direct = std::min<std::int64_t>(grid_.n_samples, n_fft);
    std::copy(period.begin(), period.begin() + direct, column);
    for (std::int64_t k = direct; k < grid_.n_samples; ++k) {
      column[k] = period[static_cast<std::size_t>(k % n_fft)];
    }
  }
  for (Eigen::Index i = 0; i < n_freq; ++i) {
    half[static_cast<std::size_t>(first + i)] = {0.0, 0.0};
  }
}

void WaveSynthesiser::synthesise(const WaveComponents& components, std::span<const Eigen::MatrixXcd> transfers,
                                 Eigen::MatrixXd& series) {
  check_transfers(components, transfers);
  incident_.resize(components.n_frequencies(), components.n_directions());
  for (Eigen::Index j = 0; j < incident_.cols(); ++j) {
    for (Eigen::Index i = 0; i < incident_.rows(); ++i) {
      incident_(i, j) = std::polar(components.amplitude_m(i, j), components.phase_rad(i, j));
    }
  }
  sum_over_directions(incident_, transfers, per_frequency_);
  synthesise(components, per_frequency_, series);
}

Eigen::MatrixXd synthesise_direct_sum(const WaveComponents& components, std::span<const Eigen::MatrixXcd> transfers) {
  check_transfers(components, transfers);
  const RecordGrid& grid = components.grid;
  Eigen::MatrixXd series = Eigen::MatrixXd::Zero(grid.n_samples, static_cast<Eigen::Index>(transfers.size()));
  for (std::size_t s = 0; s < transfers.size(); ++s) {
    const Eigen::MatrixXcd& transfer = transfers[s];
    for (Eigen::Index k = 0; k < grid.n_samples; ++k) {
      const double t_s = static_cast<double>(k) * grid.dt_s;
      double sum = 0.0;
      for (Eigen::Index j = 0; j < components.n_directions(); ++j) {
        for (Eigen::Index i = 0; i < components.n_frequencies(); ++i) {
          const double angle = components.omega_rad_s(i) * t_s + components.phase_rad(i, j);
          sum += components.amplitude_m(i, j) * (transfer(i, j) * std::polar(1.0, angle)).real();
        }
      }
      series(k, static_cast<Eigen::Index>(s)) = sum;
    }
  }
  return series;
}

double elevation_direct(const WaveComponents& components, double x_W_m, double y_W_m, double t_s) {
  double eta_m = 0.0;
  for (Eigen::Index j = 0; j < components.n_directions(); ++j) {
    const double along_m = x_W_m * std::cos(components.beta_rad(j)) + y_W_m * std::sin(components.beta_rad(j));
    for (Eigen::Index i = 0; i < components.n_frequencies(); ++i) {
      eta_m += components.amplitude_m(i, j) *
               std::cos(components.omega_rad_s(i) * t_s - components.k_rad_m(i) * along_m + components.phase_rad(i, j));
    }
  }
  return eta_m;
}

}  // namespace ctvsim::waves
