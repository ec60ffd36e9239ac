"""The statistics of granpipe as functions of numbers (analysis/ of the C++ sources).

Each function returns a dict holding the numbers the CLI prints or a run's analysis.json
holds for the same input: the same code computes them.

powerlaw        the Clauset-Shalizi-Newman assessment of ``granpipe stats powerlaw``:
                MLE fit with x_min by KS, bootstrap p-value, Vuong tests against the
                exponential and the log-normal, the truncated power law, a verdict
powerlaw_fit    the fit alone (alpha, its error, x_min, KS distance, tail size)
log_histogram   logarithmically binned density (for plots, never for fits)
welch_psd       Welch-averaged one-sided power spectral density of a series
spectral_slope  the 1/f^alpha slope of a spectrum, over a given or automatic range
four_thirds     a slope against the 4/3 law (Moriyama et al. 1998)
series          mean, fluctuation, autocorrelation time and standard errors of a series
"""

import numpy as np

from . import _granpipe

_s = _granpipe._stats


def _values(values):
    return np.ascontiguousarray(values, dtype=np.float64).ravel()


def _check_range(name, value, low, high):
    if not low <= value <= high:
        raise _granpipe.InputError(f"{name}={value}: must be in [{low}, {high}]")


def powerlaw(values, xmax=None, xmin=None, bootstrap=1000, min_tail=50, seed=20090661):
    """The complete power-law assessment of ``values`` (CSN, SIAM Rev. 51, 661 (2009)).

    The same as ``granpipe stats powerlaw FILE [--xmax X] [--xmin X] [--bootstrap N]
    [--min-tail N] [--seed S]`` on a file of these numbers: a dict with the keys of its
    JSON but "file": power_law {alpha, alpha_error, xmin, ks_distance, n_tail, n_total,
    log_likelihood}, goodness_of_fit {p_value, p_value_error, n_bootstrap, rejected},
    exponential, lognormal, truncated_power_law, vs_exponential, vs_lognormal
    (Vuong: R > 0 favours the power law, p), truncated_vs_plain, tail_decades, verdict,
    n_values, n_positive, log_histogram.

    xmax      upper bound of the truncated power law (None: the largest value)
    xmin      fix x_min instead of the KS scan (None: scan)
    bootstrap replicates of the goodness-of-fit bootstrap (1 .. 1,000,000)
    min_tail  smallest tail (2 .. 100,000,000); fewer positive values raise InputError
    seed      of the bootstrap (replicate i uses seed + i: any thread count, same p)
    Non-positive values are ignored. The bootstrap releases the GIL.
    """
    _check_range("bootstrap", bootstrap, 1, 1_000_000)
    _check_range("min_tail", min_tail, 2, 100_000_000)
    for name, v in (("xmax", xmax), ("xmin", xmin)):
        if v is not None and not v >= 0:
            raise _granpipe.InputError(f"{name}={v}: must be >= 0")
    return _s.powerlaw(_values(values), float(xmax or 0.0), float(xmin or 0.0),
                       int(bootstrap), int(min_tail), int(seed))


def powerlaw_fit(values, xmin=None, min_tail=50):
    """The continuous power-law fit alone: {alpha, alpha_error, xmin, ks_distance, n_tail,
    n_total, log_likelihood}; x_min by the KS scan unless given (CSN section 3)."""
    _check_range("min_tail", min_tail, 2, 100_000_000)
    return _s.powerlaw_fit(_values(values), float(xmin or 0.0), int(min_tail))


def log_histogram(values, bins_per_decade=10.0):
    """{edges, centres, counts, density} of the positive values in geometric bins (for
    plotting heavy tails; density integrates to 1). Lists become numpy arrays."""
    h = _s.log_histogram(_values(values), float(bins_per_decade))
    return {k: np.asarray(v) for k, v in h.items()}


def welch_psd(x, dt_s, segment_length=0):
    """Welch periodogram of a series sampled every dt_s seconds: Hann window, 50 %
    overlap, mean removed per segment, one-sided, sum P df = variance.

    segment_length 0: the largest power of two <= n/4. Returns {frequency_hz, power
    (numpy arrays), df_hz, segment_length, n_segments}."""
    p = _s.welch_psd(_values(x), float(dt_s), int(segment_length))
    p["frequency_hz"] = np.asarray(p["frequency_hz"])
    p["power"] = np.asarray(p["power"])
    return p


def spectral_slope(psd, f_lo_hz=None, f_hi_hz=None, bins_per_decade=10.0):
    """The slope alpha of P ~ f^-alpha of a welch_psd() result, fitted on log-binned
    ordinates: over [f_lo_hz, f_hi_hz] when both are given ("given"), else over the
    automatic range that excludes the high-frequency floor ("automatic"). Returns
    {alpha, alpha_error, f_lo_hz, f_hi_hz, decades, range_ok, n_frequencies,
    range_method, fit}."""
    if (f_lo_hz is None) != (f_hi_hz is None):
        raise _granpipe.InputError("spectral_slope: give both f_lo_hz and f_hi_hz, or "
                                   "neither (the automatic range)")
    return _s.spectral_slope(psd, f_lo_hz, f_hi_hz, float(bins_per_decade))


def four_thirds(slope):
    """A spectral_slope() result against the 4/3 law: {tested, z, consistent_2sigma,
    reason}; tested only when the fit spans the decade a slope needs."""
    return _s.four_thirds(slope)


def series(x):
    """Statistics of a time series: {n, mean, stddev, relative_fluctuation,
    tau_int_samples, standard_error (from tau_int), blocking_standard_error}."""
    return _s.series(_values(x))
