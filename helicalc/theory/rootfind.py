"""A vectorised bracketed root finder (Chandrupatla's method).

T. R. Chandrupatla, "A new hybrid quadratic/bisection algorithm for finding
the zero of a nonlinear function without using derivatives", Advances in
Engineering Software 28 (1997) 145-149; the form follows P. O. J. Scherer,
Computational Physics (Springer, 2013), sec. 6.1.7. It keeps a sign-changing
bracket at every step, so it cannot leave it or diverge, and uses inverse
quadratic interpolation where that is safe and bisection otherwise.

All roots are solved at once: the function receives the trial abscissae of
the elements still running and their indices, so a caller with per-element
parameters evaluates only those elements. Elements drop out as they converge.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

_EPS = np.finfo(float).eps


@dataclass(frozen=True)
class RootResult:
    """x [same unit as the bracket]: the roots; converged: bracket shrunk to tolerance
    (or f = 0 exactly) within max_iterations; iterations: count used per element."""

    x: np.ndarray
    converged: np.ndarray
    iterations: np.ndarray


def find_roots(
    f: Callable[[np.ndarray, np.ndarray], np.ndarray],
    lower: np.ndarray,
    upper: np.ndarray,
    f_lower: np.ndarray,
    f_upper: np.ndarray,
    xtol: float = 1e-12,
    rtol: float = 4 * _EPS,
    ftol: float = 0.0,
    max_iterations: int = 100,
) -> RootResult:
    """Roots of f in [lower, upper] for 1-D arrays of brackets with f_lower * f_upper <= 0.

    f(x, index) returns f at x for the elements index (integer array into the
    bracket arrays). Elements whose bracket does not change sign are returned
    unconverged with x = NaN. Converged when the bracket is within
    xtol + rtol |x|, or |f| <= ftol at the best point. The first step is the
    secant of the bracket (clipped to its inner 98%) rather than the bisection
    of Chandrupatla's paper, which saves steps when the root sits near one end.
    """
    lower = np.asarray(lower, dtype=float)
    upper = np.asarray(upper, dtype=float)
    n = lower.size
    x_out = np.full(n, np.nan)
    converged = np.zeros(n, dtype=bool)
    iterations = np.zeros(n, dtype=np.int64)

    f_lower = np.asarray(f_lower, dtype=float)
    f_upper = np.asarray(f_upper, dtype=float)
    valid = np.isfinite(f_lower) & np.isfinite(f_upper) & (np.sign(f_lower) * np.sign(f_upper) <= 0)
    exact_lower = valid & (f_lower == 0)
    exact_upper = valid & (f_upper == 0) & ~exact_lower
    exact = exact_lower | exact_upper
    if np.count_nonzero(exact):
        x_out[exact_lower] = lower[exact_lower]
        x_out[exact_upper] = upper[exact_upper]
        converged[exact] = True

    # Scherer's naming: a newest estimate, b the bracket's other end, c the one before (_iterate
    # writes into none of them, so where every bracket runs they are the arrays given, not copies)
    running = valid & ~exact
    if np.count_nonzero(running) == n:
        idx = np.arange(n)
        b, fb, a, fa = lower, f_lower, upper, f_upper
    else:
        idx = np.flatnonzero(running)
        b, fb, a, fa = lower[idx], f_lower[idx], upper[idx], f_upper[idx]
    c, fc = a, fa  # replaced in the first iteration
    with np.errstate(divide="ignore", invalid="ignore"):  # once for the whole loop: it is not free
        return _iterate(f, idx, a, b, c, fa, fb, fc, x_out, converged, iterations, xtol, rtol, ftol,
                        max_iterations)


_DROP_SHARE = 0.25  # [-] finished elements are dropped from _iterate's arrays once they are this share
# of them; until then they are carried along, frozen at their last point (dropping copies every array
# and turns the next evaluation's views into gathers; carrying costs their share of an evaluation)


def _iterate(f, idx, a, b, c, fa, fb, fc, x_out, converged, iterations, xtol, rtol, ftol, max_iterations):
    """Chandrupatla's iterations on the running elements idx (find_roots). An element that has
    finished is carried along (finished: its mask) until _DROP_SHARE of the elements have, its
    trial point its newest estimate a again (t = 0), its answer kept as it was when it finished."""
    t = np.minimum(np.maximum(fa / (fa - fb), 0.01), 0.99)  # np.clip's numbers, without its wrapper
    t = np.where(np.isfinite(t), t, 0.5)
    finished = None  # the elements of the arrays that have finished, when any is carried

    for iteration in range(1, max_iterations + 1):
        if idx.size == 0:
            break
        xt = b - a  # a + t (b - a), in place
        xt *= t
        xt += a
        ft = np.asarray(f(xt, idx), dtype=float)
        # the sign test of the bracket; an exact zero or a NaN ends the element below anyway
        same = (ft > 0) == (fa > 0)
        c, fc, b, fb = _select(same, (a, b), (fa, fb), (b, a), (fb, fa))
        a = xt
        fa = ft

        xm, fm = _select(np.abs(fa) < np.abs(fb), (a, b), (fa, fb))
        tlim = np.abs(xm)  # (rtol |xm| + xtol) / |b - c|, the tolerance over the bracket's width, in place
        tlim *= rtol
        tlim += xtol
        tlim /= np.abs(b - c)
        finite = np.isfinite(ft)
        done = (np.abs(fm) <= ftol) | (tlim > 0.5) | ~finite
        if finished is not None:
            done &= ~finished
        if np.count_nonzero(done):
            ended = idx[done]
            x_out[ended] = xm[done]
            converged[ended] = finite[done]
            iterations[ended] = iteration
            finished = done if finished is None else finished | done
            if np.count_nonzero(finished) >= _DROP_SHARE * finished.size:
                keep = ~finished
                idx, a, b, c, fa, fb, fc, tlim = (v[keep] for v in (idx, a, b, c, fa, fb, fc, tlim))
                finished = None
                if idx.size == 0:
                    break

        ab, fab, fcb = a - b, fa - fb, fc - fb
        xi = ab / (c - b)
        ph = fab / fcb
        use_iqi = (ph * ph < xi) & ((1.0 - ph) ** 2 < 1.0 - xi)
        # Scherer's fa / (fb - fa) * fc / (fb - fc) + (c - a) / (b - a) * fa / (fc - fa) * fb / (fc - fb)
        # with the differences above: each sign change cancels exactly (IEEE rounding is symmetric), and
        # where a difference is zero use_iqi is False. fa / fab * fc / fcb - (c - a) / ab * fa / (fc - fa)
        # * fb / fcb, in place in that order:
        t_iqi = fa / fab
        t_iqi *= fc
        t_iqi /= fcb
        second = c - a
        second /= ab
        second *= fa
        second /= fc - fa
        second *= fb
        second /= fcb
        t_iqi -= second
        t, = _select(use_iqi, (t_iqi, 0.5))
        t = np.minimum(np.maximum(t, tlim), 1.0 - tlim)  # np.clip's numbers, without its wrapper
        if finished is not None:
            t[finished] = 0.0

    if finished is not None:
        keep = ~finished
        idx, a, b, fa, fb = (v[keep] for v in (idx, a, b, fa, fb))
    if idx.size:  # ran out of iterations: report the best point, unconverged
        x_out[idx] = np.where(np.abs(fa) < np.abs(fb), a, b)
        iterations[idx] = max_iterations
    return RootResult(x=x_out, converged=converged, iterations=iterations)


def _select(mask, *pairs):
    """np.where(mask, x, y) for each pair (x, y); the xs or the ys themselves where mask is all True or
    all False (the common case: every element of a block on the same branch), without the copies.
    Nothing in _iterate writes into its arrays, so returning them as they are is safe."""
    count = np.count_nonzero(mask)  # (a third of the cost of .all() and .any() on small arrays)
    if count == mask.size:
        return [x for x, _ in pairs]
    if count == 0:
        return [y for _, y in pairs]
    return [np.where(mask, x, y) for x, y in pairs]
