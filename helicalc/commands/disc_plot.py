"""The disc map as a polar contour plot (the plot extra: matplotlib)."""

from __future__ import annotations

import numpy as np


def plot_disc(solution, path) -> None:
    """Incidence over the disc of each converged point, seen from above with the advancing
    side (psi = 90 deg) on the right and the tail (psi = 0) at the bottom; reversed flow
    hatched, stalled elements outlined. path: the image file (helicalc.output.files.save_figure:
    written whole or not at all)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    el = solution.elements
    ok = np.flatnonzero(solution.converged)
    fig, axes = plt.subplots(1, max(ok.size, 1), subplot_kw={"projection": "polar"},
                             figsize=(4.2 * max(ok.size, 1), 4.4), squeeze=False)
    psi = el["azimuth"]
    psi_closed = np.append(psi, 2 * np.pi)
    x = el["r_over_r"]
    for ax, k in zip(axes[0], ok):
        alpha = np.degrees(el["alpha"][k])
        alpha = np.vstack([alpha, alpha[:1]])
        shown = np.clip(alpha, -10, 25)
        mesh = ax.contourf(psi_closed, x, shown.T, levels=np.arange(-10, 26, 2.5), cmap="RdYlBu_r")
        stalled = np.vstack([el["stalled"][k], el["stalled"][k][:1]]).astype(float)
        if stalled.any():
            ax.contour(psi_closed, x, stalled.T, levels=[0.5], colors="k", linewidths=1.5)
        reversed_ = np.vstack([el["reversed"][k], el["reversed"][k][:1]]).astype(float)
        if reversed_.any():
            ax.contourf(psi_closed, x, reversed_.T, levels=[0.5, 1.5], colors="none", hatches=["///"])
        ax.set_theta_zero_location("S")  # psi = 0 over the tail, at the bottom
        ax.set_theta_direction(1)  # counter-clockwise seen from above: advancing side on the right
        ax.set_rticks([0.25, 0.5, 0.75, 1.0])
        ax.set_title(f"V = {solution.speed[k]:.0f} m/s, mu = {solution.advance_ratio[k]:.3f}\n"
                     "advancing side right; stall outlined, reversed flow hatched", fontsize=9)
        fig.colorbar(mesh, ax=ax, shrink=0.7, pad=0.14, label="incidence [deg]")
    fig.tight_layout()
    from helicalc.output.files import save_figure

    try:
        save_figure(fig, path, dpi=110)
    finally:
        plt.close(fig)
