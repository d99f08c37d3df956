"""Contact-force statistics of a pantograph run by the conventions of EN 50318 / EN 50367 (SI units: N, m, s).

The force is low-pass filtered at 20 Hz, zero-phase: a 4th-order Butterworth filter run forward and backward
(``scipy.signal.sosfiltfilt``, 8th order in effect, no delay), over the whole run, so that the evaluation section's
ends see no start-up transient of the filter. The statistics are taken over the samples whose contact point lies in
the evaluation section: the mean F_m, the standard deviation σ, the statistical extremes F_m ± 3σ, the actual
extremes of the filtered force, and the share of raw samples with no force (a loss of contact)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

CUTOFF = 20.0
"""The low-pass filter's cut-off frequency [Hz] of EN 50318."""


@dataclass(frozen=True)
class ContactForceStatistics:
    """EN 50318 statistics of a contact force [N] over an evaluation section: ``mean`` F_m, ``std`` σ,
    ``statistical_max`` F_m + 3σ and ``statistical_min`` F_m − 3σ, the filtered force's ``max`` and ``min``, and
    ``loss_of_contact`` [%] of the raw samples."""

    mean: float
    std: float
    statistical_max: float
    statistical_min: float
    max: float
    min: float
    loss_of_contact: float


def filtered(t: np.ndarray, force: np.ndarray, cutoff: float = CUTOFF, order: int = 4) -> np.ndarray:
    """``force`` [N] at the equally spaced times ``t`` [s] low-pass filtered at ``cutoff`` [Hz], zero-phase (a
    Butterworth filter of ``order`` run forward and backward)."""
    from scipy.signal import butter, sosfiltfilt  # imported here: scipy takes longer to import than flexmbd

    t, force = np.asarray(t, dtype=float), np.asarray(force, dtype=float)
    steps = np.diff(t)
    if len(t) < 3 * (2 * order + 1) or not np.allclose(steps, steps[0], rtol=1e-6):
        raise ValueError("the force needs equally spaced samples (output_interval), more than 3 filter lengths")
    rate = 1.0 / steps[0]
    if not 0.0 < cutoff < rate / 2:
        raise ValueError(f"cut-off {cutoff} Hz must lie below the Nyquist frequency {rate / 2:g} Hz of the samples")
    return np.asarray(sosfiltfilt(butter(order, cutoff, fs=rate, output="sos"), force), dtype=float)


def contact_force_statistics(
    t: np.ndarray,
    force: np.ndarray,
    arc_length: np.ndarray,
    section: tuple[float, float],
    cutoff: float = CUTOFF,
) -> ContactForceStatistics:
    """The statistics of the contact ``force`` [N] recorded at times ``t`` [s] with its point at ``arc_length`` [m]
    along the wire (a contact sensor's columns), over the evaluation ``section`` (s₀, s₁) [m] of the wire."""
    raw = np.asarray(force, dtype=float)
    return statistics_of(filtered(t, raw, cutoff), raw, arc_length, section)


def statistics_of(
    smooth: np.ndarray, raw: np.ndarray, arc_length: np.ndarray, section: tuple[float, float]
) -> ContactForceStatistics:
    """The statistics over ``section`` (s₀, s₁) [m] of a force [N] already ``filtered`` (``smooth``), its
    ``raw`` samples counting the losses of contact."""
    s = np.asarray(arc_length, dtype=float)
    inside = (s >= section[0]) & (s <= section[1])
    if inside.sum() < 2:
        raise ValueError(f"no samples with the contact point in the evaluation section {section} m")
    f = smooth[inside]
    mean, std = float(f.mean()), float(f.std())
    return ContactForceStatistics(
        mean=mean,
        std=std,
        statistical_max=mean + 3 * std,
        statistical_min=mean - 3 * std,
        max=float(f.max()),
        min=float(f.min()),
        loss_of_contact=100.0 * float(np.mean(np.asarray(raw)[inside] <= 0.0)),
    )
