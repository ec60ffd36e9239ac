"""granpipe.stats on synthetic data with known answers, and against `granpipe stats`."""

import json
import math

import numpy as np
import pytest

from conftest import cli, granpipe


def power_law_sample(alpha, xmin, n, seed):
    u = np.random.default_rng(seed).random(n)
    return xmin * (1.0 - u) ** (-1.0 / (alpha - 1.0))


def same(a, b):
    """Equal, with JSON's null standing for a NaN."""
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
    if isinstance(a, list):
        return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
    if isinstance(a, float) and math.isnan(a):
        return b is None or (isinstance(b, float) and math.isnan(b))
    return a == b


def test_powerlaw_fit_finds_the_exponent():
    x = power_law_sample(2.5, 1.0, 5000, seed=1)
    fit = granpipe.stats.powerlaw_fit(x, xmin=1.0)
    assert fit["n_tail"] == 5000 and fit["xmin"] == 1.0
    # CSN eq. (3.2): the error is (alpha - 1) / sqrt(n); 3 of them.
    assert abs(fit["alpha"] - 2.5) < 3 * fit["alpha_error"]
    assert fit["alpha_error"] == pytest.approx(1.5 / math.sqrt(5000), rel=0.05)


def test_powerlaw_is_what_granpipe_stats_prints(tmp_path):
    x = power_law_sample(2.2, 0.5, 800, seed=2)
    path = tmp_path / "values.txt"
    path.write_text("".join(f"{v!r}\n" for v in x))
    printed = json.loads(cli("stats", "powerlaw", path, "--bootstrap", 40, "--seed", 9).stdout)
    got = granpipe.stats.powerlaw(x, bootstrap=40, seed=9)
    assert printed.pop("file") == str(path)
    assert same(got, printed)
    assert got["goodness_of_fit"]["n_bootstrap"] == 40
    assert got["verdict"] in {"rejected", "insufficient_range", "alternative_favoured",
                              "power_law_favoured", "plausible_but_not_unique"}


def test_powerlaw_bad_input():
    with pytest.raises(granpipe.InputError):
        granpipe.stats.powerlaw([1.0, 2.0, 3.0])  # fewer than min_tail values
    with pytest.raises(granpipe.InputError, match="bootstrap=0"):
        granpipe.stats.powerlaw(np.ones(100), bootstrap=0)


def test_spectral_slope_of_power_law_noise():
    # Noise with P(f) ~ f^-1.5, made in Fourier space.
    n, dt, alpha = 2**15, 0.01, 1.5
    rng = np.random.default_rng(3)
    f = np.fft.rfftfreq(n, dt)
    amplitude = np.zeros_like(f)
    amplitude[1:] = f[1:] ** (-alpha / 2)
    phases = np.exp(2j * np.pi * rng.random(len(f)))
    x = np.fft.irfft(amplitude * phases * rng.rayleigh(1.0, len(f)), n)
    psd = granpipe.stats.welch_psd(x, dt)
    assert psd["frequency_hz"][1] == pytest.approx(1.0 / (psd["segment_length"] * dt))
    white = rng.normal(0.0, 2.0, 2**14)  # sum P df = the variance, 4
    w = granpipe.stats.welch_psd(white, dt)
    assert np.sum(w["power"]) * w["df_hz"] == pytest.approx(4.0, rel=0.05)
    slope = granpipe.stats.spectral_slope(psd, 0.1, 20.0)
    assert slope["range_method"] == "given" and slope["range_ok"]
    assert slope["alpha"] == pytest.approx(alpha, abs=0.1)
    auto = granpipe.stats.spectral_slope(psd)
    assert auto["range_method"] == "automatic"
    assert auto["alpha"] == pytest.approx(alpha, abs=0.15)
    test = granpipe.stats.four_thirds(slope)
    assert test["tested"]
    with pytest.raises(granpipe.InputError):
        granpipe.stats.spectral_slope(psd, 0.1)


def test_series_and_log_histogram():
    rng = np.random.default_rng(4)
    x = 3.0 + rng.normal(0.0, 0.5, 20000)
    s = granpipe.stats.series(x)
    assert s["n"] == 20000
    assert s["mean"] == pytest.approx(3.0, abs=5 * 0.5 / math.sqrt(20000))
    assert s["stddev"] == pytest.approx(0.5, rel=0.05)
    assert s["tau_int_samples"] == pytest.approx(0.5, abs=0.2)  # independent samples
    h = granpipe.stats.log_histogram(power_law_sample(2.0, 1.0, 5000, seed=5))
    widths = np.diff(h["edges"])
    assert np.sum(h["density"] * widths) == pytest.approx(1.0)
    assert h["counts"].sum() == 5000
