"""Part 2 Fig. 2 from Python: the forced response with the high-spin contact model.

Four groups, each as amplitude and phase against frequency (as ``wheelrail reproduce``
draws ``fig2``): (a) contact forces P', Q'x, Q'y; (b) rail displacements w3 (vertical),
w2 (lateral) and rotation phi; (c) the lateral oscillation r theta of the contact point;
(d) the fluctuating frictional power W'. Input: the deck's ripple Delta = 5 um and
psi = 0.33 mrad together; phases relative to the input.

    python examples/fig2.py [--out fig2.png]
"""

from __future__ import annotations

import argparse
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import wheelrail  # noqa: E402


def _unwrapped_gaps(phase_deg: np.ndarray) -> np.ndarray:
    """The phase with a gap (NaN) where it wraps between -180 and 180 degrees."""
    p = phase_deg.astype(float).copy()
    p[1:][np.abs(np.diff(phase_deg)) > 180.0] = np.nan
    return p


def main(out: str = "fig2.png") -> float:
    """Compute, plot and save Fig. 2; return the time of the wheelrail call (s)."""
    t0 = time.perf_counter()
    r = wheelrail.response("high-spin", freq_hz=np.geomspace(20, 2500, 400))
    elapsed = time.perf_counter() - t0

    f = r.frequency_hz  # Hz
    c = r.response  # complex amplitudes, relative to the input
    groups = [
        (
            "(a) contact forces",
            "force (N)",
            [("P′", "-", c.p_n), ("Q′$_x$", "--", c.qx_n), ("Q′$_y$", "-.", c.qy_n)],
            1.0,
            "log",
        ),
        (
            "(b) rail displacements and rotation",
            "|w| (m), |ϕ| (rad)",
            [
                ("$w_3$ vertical (m)", "-", c.w3_m),
                ("$w_2$ lateral (m)", "--", c.w2_m),
                ("ϕ (rad)", "-.", c.phi_rad),
            ],
            1.0,
            "log",
        ),
        ("(c) contact displacement rθ", "rθ (mm)", [("rθ", "-", c.r_theta_m)], 1e3, "linear"),
        ("(d) frictional power W′", "W′ (W)", [("W′", "-", c.w_w)], 1.0, "log"),
    ]
    fig, axes = plt.subplots(len(groups), 2, figsize=(12, 13), sharex=True)
    for row, (title, ylabel, curves, scale, yscale) in zip(axes, groups):
        amp, ph = row
        for label, style, z in curves:
            amp.plot(f, np.abs(z) * scale, style, color="k", label=label, lw=1)
            ph.plot(f, _unwrapped_gaps(np.degrees(np.angle(z))), style, color="k", lw=1)
        amp.set(xscale="log", yscale=yscale, ylabel=ylabel, title=f"{title}: amplitude")
        ph.set(xscale="log", ylim=(-180, 180), yticks=range(-180, 181, 90),
               ylabel="phase (°)", title=f"{title}: phase")
        amp.legend(fontsize=8)
        for ax in row:
            ax.grid(True, which="both", lw=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("frequency (Hz)")
    fig.suptitle("Fig. 2 — high-spin contact model, reference state")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    plt.close(fig)
    return elapsed


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="fig2.png", help="PNG file to write")
    args = ap.parse_args()
    t = main(args.out)
    print(f"wheelrail.response('high-spin', freq_hz=np.geomspace(20, 2500, 400)): {t * 1e3:.1f} ms")
    print(f"wrote {args.out}")
