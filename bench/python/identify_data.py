"""The records of bench/identify.sh: 10⁶ samples × 8 channels of an 8-DOF
fixed–fixed chain (masses 1 kg, springs 4000 N/m: 3.5 … 19.7 Hz) at
200 Hz, damping ratios 0.5 … 2 %, white noise at 40 dB SNR per channel,
seeded (numpy's default_rng).

- free.npy: the closed-form free decay Σ_r φ_r e^{−ζ_r ω_r t} cos(ω_dr t + 0.3 r);
- ambient.npy: the response to a white random force on every mass: each
  modal coordinate an AR(2) process with the mode's exact discrete poles
  e^{λ/f_s} (scipy.signal.lfilter), driven by φ_rᵀ F_k;
- truth.json: the frequencies (Hz), damping ratios and unit shapes.

    python3 identify_data.py DIR [--samples N]
"""
import json
import os
import sys

import numpy as np
import scipy.linalg
import scipy.signal

RATE_HZ = 200.0
CHANNELS = 8


def chain_modes():
    n = CHANNELS
    k = 4000.0
    K = np.diag(np.full(n, 2 * k)) - np.diag(np.full(n - 1, k), 1) - np.diag(np.full(n - 1, k), -1)
    w2, phi = scipy.linalg.eigh(K, np.eye(n))
    f = np.sqrt(w2) / (2 * np.pi)
    zeta = np.linspace(0.005, 0.02, n)
    shapes = phi / phi[np.argmax(np.abs(phi), axis=0), np.arange(n)]
    return f, zeta, shapes


def main():
    out = sys.argv[1]
    samples = int(sys.argv[sys.argv.index("--samples") + 1]) if "--samples" in sys.argv else 10**6
    os.makedirs(out, exist_ok=True)
    f, zeta, shapes = chain_modes()
    rng = np.random.default_rng(30)
    t = np.arange(samples) / RATE_HZ
    w = 2 * np.pi * f
    wd = w * np.sqrt(1 - zeta**2)

    def noisy(y):
        rms = np.sqrt(np.mean(y**2, axis=0))
        return y + rng.standard_normal(y.shape) * rms * 10 ** (-40 / 20)

    q = np.exp(-np.outer(t, zeta * w)) * np.cos(np.outer(t, wd) + 0.3 * np.arange(CHANNELS))
    np.save(os.path.join(out, "free.npy"), noisy(q @ shapes.T))
    force = rng.standard_normal((samples, CHANNELS))
    decay = np.exp(-zeta * w / RATE_HZ)
    modal = np.empty((samples, CHANNELS))
    for r in range(CHANNELS):
        a = [1.0, -2 * decay[r] * np.cos(wd[r] / RATE_HZ), decay[r] ** 2]
        modal[:, r] = scipy.signal.lfilter([1.0], a, force @ shapes[:, r])
    np.save(os.path.join(out, "ambient.npy"), noisy(modal @ shapes.T))
    with open(os.path.join(out, "truth.json"), "w") as fh:
        json.dump({"rate_hz": RATE_HZ, "frequency_hz": f.tolist(), "damping_ratio": zeta.tolist(),
                   "shapes": shapes.T.tolist()}, fh)


if __name__ == "__main__":
    main()
