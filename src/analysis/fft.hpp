// Thin FFTW wrappers (real <-> half-complex) used by the spectra and the autocorrelation.
// FFTW planning is not thread-safe, so plan creation is serialised behind a mutex; the
// plans use FFTW_ESTIMATE, so the result does not depend on timing (deterministic).
#pragma once

#include <complex>
#include <span>
#include <vector>

namespace granpipe::analysis {

/// Unnormalised forward DFT X_k = sum_j x_j exp(-2 pi i j k / n), k = 0..n/2 (FFTW r2c).
std::vector<std::complex<double>> real_fft(std::span<const double> x);

/// Inverse of real_fft for a signal of length n, normalised (so that
/// inverse_real_fft(real_fft(x), n) == x). `spectrum` must hold n/2 + 1 values.
std::vector<double> inverse_real_fft(std::span<const std::complex<double>> spectrum, std::size_t n);

}  // namespace granpipe::analysis
