"""The synthetic ground motion: seeded, scaled, enveloped."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from springmass.fft import amplitude_spectrum
from springmass.records import synthetic_ground_motion


def test_same_seed_same_record_other_seed_other_record():
    t, a = synthetic_ground_motion()
    assert_array_equal(synthetic_ground_motion()[1], a)
    assert not np.array_equal(synthetic_ground_motion(seed=1)[1], a)
    assert t.shape == a.shape == (4000,)
    assert_allclose(t[1] - t[0], 0.01, rtol=1e-12)


def test_peak_is_the_pga_and_the_envelope_shapes_it():
    t, a = synthetic_ground_motion(pga=2.5)
    assert_allclose(np.abs(a).max(), 2.5, rtol=1e-15)
    assert a[0] == 0.0  # the envelope starts at zero
    strong = np.abs(a[(t >= 2) & (t <= 10)]).max()
    assert np.abs(a[t > 35]).max() < 1e-4 * strong  # exp(-0.5 * 25) ~ 4e-6 of it


def test_content_is_around_the_ground_frequency():
    """Kanai-Tajimi at 2.5 Hz, zeta_g = 0.6, high-passed at 0.25 Hz: the amplitude spectrum
    peaks between the two corners, and little is left below the high-pass corner."""
    t, a = synthetic_ground_motion()
    s = amplitude_spectrum(t, a)
    peak = s.frequency[np.argmax(s.amplitude)]
    assert 0.5 < peak < 5.0
    assert s.amplitude[s.frequency < 0.1].max() < 0.2 * s.amplitude.max()


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"samples": 1}, r"`samples` must be in \[2, 1,000,000\]"),
        ({"dt": 0.0}, r"`dt` must be finite and > 0"),
        ({"pga": np.nan}, r"`pga` must be finite and > 0"),
        ({"strong_end": 1.0}, r"`strong_end` must be finite and >= `rise`"),
    ],
)
def test_bad_input_names_the_parameter(kwargs, match):
    with pytest.raises(ValueError, match=match):
        synthetic_ground_motion(**kwargs)
