"""Bracket and root solve of every element, block by block of operating points.

R > 0 at phi0 = atan2(U_P, U_T) (the angle with no induced flow) means the
element carries positive thrust and its root lies towards +pi/2; otherwise
towards -pi/2. The root rule: where R has several roots, the first one out
from phi0, the root connected to the no-inflow angle by continuation in the
blade loading from zero (docs/method.md, "Solver: which root"; derived there).
It depends on the element's own condition only, and the root chosen moves
continuously with the operating condition except at a fold, where two roots
meet. Found by samples every _SEARCH_STEP out from phi0 (one array evaluation
of all elements per stage; two roots closer than a step, about to meet, are
not told apart), after the bracket search of A. Ning, "A simple solution
method for the blade element momentum equations with guaranteed convergence",
*Wind Energy* 17, 2014; elements with more than one sign change are flagged
(multiple_roots). Where that branch has no sign change, the other is searched.
A small-angle first guess gives the bracket directly where R is monotone
between phi0 and it (_first_guess). The root is then found by Chandrupatla's
bracketed method (helicalc.theory.rootfind), which never leaves its bracket.
The search runs stage by stage, so on a few elements its cost is per call: where
it serves a few elements of each block (a climb sweep's stalled root stations),
those of several blocks are solved together. Every element is its own root
problem, so how the elements are grouped does not change a bit of the answer.

An element is converged when the bracket closed to the tolerance, the
residual at the root is small (no jump was mistaken for a root) and the
inflow model's swirl balance is regular there. An operating point is
converged when all its elements are; otherwise its totals are NaN.
"""

from __future__ import annotations

import dataclasses

from collections.abc import Callable

import numpy as np

from helicalc.results import OperatingConditions, RotorSolution
from helicalc.rotor import Rotor, stations_of
from helicalc.theory.bemt.grid import axial_grid, grid_subset, grids_joined
from helicalc.theory.bemt.integrate import integrate
from helicalc.theory.bemt.options import BemtOptions
from helicalc.theory.bemt.residual import ElementProblem, element_loads
from helicalc.theory.elements import axial_mach
from helicalc.theory.rootfind import find_roots

ALL = slice(None)  # the element index of "every element": a view, not a copy
_HALF_PI = 0.5 * np.pi
_PHI_LIMIT = _HALF_PI * (1.0 - 1e-9)  # [rad] bracket ends, just inside +-pi/2
_SEARCH_STEP = np.radians(0.5)  # [rad] spacing of the search samples out from phi0
_SEARCH_WINDOW = np.radians(20.0)  # [rad] how far out from phi0 they go at that spacing
_SEARCH_TAIL = (0.45, 1.0)  # [-] then these fractions of the way to the far end
_LOSS_SAMPLES = np.array([0.25, 0.5, 1.0, 2.0, 4.0])  # [-] extra samples at these multiples of a small loss constant
_STAGE_SAMPLES = 8  # [-] search samples evaluated per residual call
_FLAG_STRIDE = 4  # [-] past the first sign change, every this many samples of the window (other roots: the flag)
_FLAG_REACH = np.radians(8.0)  # [rad] ... for this far past it (the other roots met lie within 7 deg of the first)
_DEFER_SHARE = 0.25  # [-] a block's search elements up to this share of it are solved with other blocks'
# (solve; a climb sweep has a few per block, at the stalled root stations with negative thrust; a
# descent block is all search and is solved as it is)
_DEFERRED_ELEMENTS = 4096  # [-] ... once this many are gathered (or at the end): the search evaluates
# _STAGE_SAMPLES per element in one call, so this keeps its arrays near a block's size (measured
# 1024 to 15360: within 3 % in time; 4096 adds 10 MB to the peak of a streamed climb sweep, 15360 47 MB)
_TOTALS_BLOCKS = 8  # [-] blocks per solve when only the totals are kept (spanwise=False): enough to
# gather their search elements, few enough that the spanwise arrays of one solve stay small

def solve(
    rotor: Rotor,
    conditions: OperatingConditions,
    options: BemtOptions | None = None,
    progress: Callable[[int, int], None] | None = None,
    spanwise: bool = True,
) -> RotorSolution:
    """Solve the BEMT for every operating point of conditions.

    rotor: geometry and polar (SI, radians); conditions: OperatingConditions
    (collective [rad], climb_rate [m/s], omega [rad/s], density [kg/m^3],
    speed_of_sound [m/s]); options: BemtOptions; progress(done, total) is
    called after each block of points; spanwise=False keeps the totals only
    (the stations of _TOTALS_BLOCKS blocks at a time are integrated and dropped:
    memory grows with neither the points nor the stations; progress is called
    after each such group). Returns a RotorSolution, the same numbers either way.
    """
    if not spanwise:
        parts = []
        step = _TOTALS_BLOCKS * (options or BemtOptions()).block_points(conditions.size)
        for block in solve_blocks(rotor, conditions, options, block_points=step):
            parts.append(dataclasses.replace(block, spanwise=None))  # its stations let go here
            if progress is not None:
                progress(sum(p.conditions.size for p in parts), conditions.size)
        return RotorSolution.concatenate(parts)
    opts = options or BemtOptions()
    blade = stations_of(rotor, opts.stations)
    total = conditions.size
    if total == 0:
        raise ValueError("no operating points to solve")
    with_reynolds = bool(getattr(rotor.polar, "needs_reynolds", False))
    step = opts.block_points(total)
    # with several blocks, each block's few search elements are solved with other blocks' (_solve_block),
    # about _DEFERRED_ELEMENTS of them at a time
    defer_share = _DEFER_SHARE if step < total else 0.0
    # NaN and infinities are part of the algebra here (unconverged elements are NaN, the
    # bracket ends may divide by zero): one error state for the whole solve, the inner
    # functions set none (numpy's error-state switch costs microseconds per call)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        out = None
        deferred, deferred_size = [], 0  # (flat element indices in the whole result, their grid)
        for start in range(0, total, step):
            stop = min(start + step, total)
            grid = axial_grid(blade, conditions.take(slice(start, stop)), with_reynolds)
            part, solved, left = _solve_block(rotor, grid, opts, defer_share)
            if out is None:  # the whole result, allocated once and filled block by block
                if stop == total:
                    out = part
                else:
                    whole_shape = (total,) + grid.shape[1:]
                    out = ({k: np.empty(whole_shape, v.dtype) for k, v in part[0].items()},
                           *(np.empty(whole_shape, v.dtype) for v in part[1:]))
            first = start * (grid.size // (stop - start))  # the block's first element in the whole result
            if out is not part:  # every element of the block, or those solved (the others below)
                _store(out, part, slice(first, first + grid.size) if solved is None else first + solved)
            if left is not None:
                deferred.append((first + left, grid_subset(grid, left)))
                deferred_size += left.size
            if deferred and (deferred_size >= _DEFERRED_ELEMENTS or stop == total):
                _solve_deferred(rotor, opts, deferred, out)
                deferred, deferred_size = [], 0
            if progress is not None:
                progress(stop, total)
        fields, ok, iterations, empirical, several = out
        return integrate(rotor, blade, conditions, fields, ok, iterations, empirical, several)


def _solve_deferred(rotor, opts, deferred, out):
    """Solve the elements _solve_block left, of several blocks, as one grid (grids_joined), and
    write them into the whole result out at their flat indices."""
    part, _, _ = _solve_block(rotor, grids_joined([grid for _, grid in deferred]), opts)
    _store(out, part, np.concatenate([at for at, _ in deferred]))


def _store(out, part, elements):
    """Write _solve_block's tuple part into the whole result out at the flat element indices
    elements (a slice or an index array, in part's order)."""
    for key, value in part[0].items():
        out[0][key].reshape(-1)[elements] = value.ravel()
    for whole, value in zip(out[1:], part[1:]):
        whole.reshape(-1)[elements] = value.ravel()


def solve_blocks(rotor: Rotor, conditions: OperatingConditions, options: BemtOptions | None = None,
                 block_points: int | None = None):
    """solve() block by block: yields the RotorSolution of each block of block_points
    operating points (default: options.chunk_points), in order, each with its spanwise
    results; the same numbers as one solve() of all points. For streaming a long sweep."""
    opts = options or BemtOptions()
    step = max(block_points, 1) if block_points else opts.block_points(conditions.size)
    for start in range(0, conditions.size, step):
        yield solve(rotor, conditions.take(slice(start, min(start + step, conditions.size))), opts)


def _search_offsets(prob, idx, phi0, span):
    """The search samples of elements idx: offsets [rad] >= 0 from phi0 along the search
    direction, shape (samples, elements), ascending per element, NaN where a sample does not
    apply (the element's range to the far end is shorter). span: far end - phi0 [rad].

    Every _SEARCH_STEP out to _SEARCH_WINDOW; where a loss factor's station constant g is
    below 2 _SEARCH_STEP (the outermost stations for the tip factor), also the angles
    +-g (1/4, 1/2, 1, 2, 4) [rad] (F changes from 1 to its far value over |sin phi| of a few
    g, a feature narrower than the step); then the fractions _SEARCH_TAIL of the way to the
    far end (the last one the far end itself)."""
    reach = np.abs(span)
    fine = _SEARCH_STEP * np.arange(1, int(round(_SEARCH_WINDOW / _SEARCH_STEP)) + 1)
    parts = [np.where(fine[:, None] < reach[None, :], fine[:, None], np.nan)]
    tail = np.array(_SEARCH_TAIL)[:, None] * reach[None, :]
    tail[:-1] = np.where(tail[:-1] > _SEARCH_WINDOW, tail[:-1], np.nan)
    parts.append(tail)
    # in that order (fine, tail) the samples are already ascending where every one applies; the
    # loss samples (NaN but where a loss constant is small) after them; sorted where needed
    unsorted = ~(reach > fine[-1]) | ~(tail[0] > _SEARCH_WINDOW)
    for constant in (prob.losses.tip_constant, prob.losses.root_constant):
        if constant is None:
            continue
        g = constant[idx]
        small = np.flatnonzero(g < 2.0 * _SEARCH_STEP)
        loss = np.full((2 * _LOSS_SAMPLES.size, idx.size), np.nan)
        parts.append(loss)
        if small.size == 0:
            continue
        angles = np.concatenate((_LOSS_SAMPLES, -_LOSS_SAMPLES))[:, None] * g[None, small]
        offset = np.sign(span[small])[None, :] * (angles - phi0[None, small])
        usable = (offset > 0) & (offset < np.minimum(reach[small], _SEARCH_WINDOW))
        loss[:, small] = np.where(usable, offset, np.nan)
        unsorted[small] |= usable.any(axis=0)
    offsets = np.concatenate(parts)
    if unsorted.any():
        k = np.flatnonzero(unsorted)
        offsets[:, k] = np.sort(offsets[:, k], axis=0)  # NaN sorts last
    return offsets


def _bracket(prob, idx, phi0, r0, far_end):
    """The first sign change of R out from phi0 towards far_end, on the search samples
    (_search_offsets): a bracket around the first root from the no-inflow angle (the root
    rule: docs/method.md), and the number of sign changes among the samples of the window
    (more than one: the element has several roots). Samples are evaluated _STAGE_SAMPLES at
    a time for the elements still running. Past its first sign change an element is sampled
    every _FLAG_STRIDE steps for _FLAG_REACH more (within the window), unless R is monotone
    there: the section attached over the incidences of that look (_attached at both ends)
    and the inflow angle not passing zero (the tip factor's feature), so that C_n rises with
    the incidence and the momentum side with the induced flow and no other root can lie
    there. The tail samples only serve elements with no sign change.

    Returns near end, R there, far end, R there, found, sign changes."""
    n = idx.size
    span = far_end - phi0
    direction = np.sign(span)
    offsets = _search_offsets(prob, idx, phi0, span)
    near_x, near_f = phi0.copy(), r0.copy()
    far_x, far_f = far_end.copy(), np.full(n, np.nan)
    found = np.zeros(n, dtype=bool)
    changes = np.zeros(n, dtype=np.int64)
    prev_x, prev_f = phi0.copy(), r0.copy()
    last_f = r0.copy()  # R at the last sample taken (the far end's, where no sign change)
    first_at = np.full(n, np.inf)  # [rad] offset of the first sign change's far sample
    look_end = np.full(n, np.inf)  # [rad] offset up to which other roots are looked for
    for first in range(0, offsets.shape[0], _STAGE_SAMPLES):
        block = offsets[first:first + _STAGE_SAMPLES]
        reach = np.minimum(look_end, _SEARCH_WINDOW)  # where the flag's look stops
        running = np.isfinite(block[0]) & ~(found & (block[0] > reach))
        live = np.flatnonzero(running)
        if live.size == 0:
            break
        sub = block[:, live]
        valid = np.isfinite(sub)
        hit0 = found[live]
        if hit0.any():  # past its first sign change an element is sampled every _FLAG_STRIDE steps
            # only (for the flag: the root is already bracketed)
            strides = sub / (_FLAG_STRIDE * _SEARCH_STEP)
            on_stride = np.abs(strides - np.round(strides)) < 1e-6
            valid &= ~hit0[None, :] | (on_stride & (sub <= reach[live][None, :])) | (sub > _SEARCH_WINDOW)
        trial = phi0[live][None, :] + direction[live][None, :] * np.where(valid, sub, 0.0)
        rows, cols = np.nonzero(valid)
        values = np.full(sub.shape, np.nan)
        if rows.size:
            values[rows, cols] = prob.residual(trial[rows, cols], idx[live][cols])
        # the samples of the stage in order, per element, as whole-block operations: R at the last
        # sample taken before each one (the previous stage's last, or phi0), the sign changes, the
        # first of them where none was found before
        rows_k = np.arange(1, sub.shape[0] + 1)[:, None]
        last = np.maximum.accumulate(np.where(valid, rows_k, 0), axis=0)  # last valid row + 1 up to k
        before = np.vstack((np.zeros((1, live.size), dtype=last.dtype), last[:-1]))  # ... before k
        cols_k = np.arange(live.size)[None, :]
        f_ext = np.vstack((prev_f[live][None, :], values))
        x_ext = np.vstack((prev_x[live][None, :], trial))
        pf_k = f_ext[before, cols_k]  # R at the sample before each one
        change = valid & (np.sign(values) != np.sign(pf_k))
        seen = np.logical_or.accumulate(change, axis=0)
        hit_before = np.vstack((np.zeros((1, live.size), dtype=bool), seen[:-1])) | hit0[None, :]
        changes[live] += np.count_nonzero(change & ((sub <= _SEARCH_WINDOW) | ~hit_before), axis=0)
        first_change = change & ~hit_before
        where_first = first_change.any(axis=0)
        if where_first.any():
            j = np.flatnonzero(where_first)
            k = np.argmax(first_change[:, j], axis=0)
            e = live[j]
            first_at[e] = sub[k, j]
            near_x[e] = x_ext[before[k, j], j]
            near_f[e] = pf_k[k, j]
            far_x[e] = trial[k, j]
            far_f[e] = values[k, j]
        taken = last[-1] > 0  # any sample of the stage taken
        if taken.any():
            j = np.flatnonzero(taken)
            e = live[j]
            prev_x[e] = x_ext[last[-1, j], j]
            prev_f[e] = f_ext[last[-1, j], j]
            last_f[e] = prev_f[e]
        hit = hit0 | seen[-1]
        new = live[hit & ~found[live]]
        found[live] = hit
        if new.size:  # the look past the first root: _FLAG_REACH, unless R is monotone there
            end = np.minimum(first_at[new] + _FLAG_REACH, _SEARCH_WINDOW)
            phi_end = phi0[new] + direction[new] * end
            theta = prob.theta[idx[new]]
            monotone = ((np.sign(far_x[new]) == np.sign(phi_end))
                        & _attached(prob, theta - far_x[new], far_x[new], idx[new])
                        & _attached(prob, theta - phi_end, phi_end, idx[new]))
            look_end[new] = np.where(monotone, first_at[new], end)
    far_f = np.where(found, far_f, last_f)
    return near_x, near_f, far_x, far_f, found, changes


def _first_guess(prob, phi0, evaluated):
    """The small-angle inflow angle phi [rad] of each element with positive thrust in hover
    and climb, or with negative thrust in climb where the section is attached at the
    no-inflow incidence; NaN where it does not apply.

    With C_L ~ a alpha (a the secant lift slope C_L / alpha at phi0, so a cambered or
    compressible section is followed too), small angles, phi > 0 and no swirl, the residual
    is sigma_r a (theta - phi) - kappa F phi^2 + kappa lam F phi = 0: the quadratic
    kappa F phi^2 + (sigma_r a - kappa lam F) phi - sigma_r a theta = 0 (lecture notes
    eq. 4.7 and 5.5 in small angles; derived), solved first with F = 1 and again with F at
    that angle. Positive thrust: its root above phi0. Negative thrust in climb (R(phi0) < 0,
    the incidence alpha0 at phi0 negative): the same quadratic's root below phi0 and above
    zero (the flow still up through the disc relative to the blade), used only where the
    section is attached between zero incidence and alpha0 (its secant slope at alpha0 / 2
    within _ATTACHED of that at alpha0): there C_n rises with the incidence and the momentum
    side with the induced flow, so R has no root between phi0 and the bracket, which then
    holds the first root from phi0 (the root rule) whenever it holds one. Only a starting
    bracket: where it does not bracket the root, the search from phi0 decides."""
    _, _, _, _, alpha0, _, cl0, _, _, _, _ = evaluated
    positive = (prob.lam >= 0) & (alpha0 > 1e-3) & (cl0 > 0)
    negative = None  # (no element climbs: none has negative thrust in climb)
    if prob.any_climb:
        negative = (prob.lam > 0) & (alpha0 < -1e-3) & (cl0 < 0)
        if np.count_nonzero(negative):
            k = np.flatnonzero(negative)
            negative[k] = _attached(prob, alpha0[k], phi0[k], k)
    usable = positive if negative is None else positive | negative
    a = np.where(usable, cl0 / alpha0, np.nan)
    sa = prob.sigma_r * a
    theta = prob.theta
    kappa, lam = prob.kappa, prob.lam
    two_sa_theta = 2.0 * sa * theta
    linear = sa - prob.kappa_lam  # sa - kappa lam (prob.kappa_lam: the same product)
    guess = two_sa_theta / (linear + np.sqrt(linear**2 + 4.0 * kappa * sa * theta))
    f = prob.loss(np.abs(np.sin(guess)), ALL)
    kf = kappa * f
    linear = sa - kf * lam
    guess = two_sa_theta / (linear + np.sqrt(linear**2 + 4.0 * kf * sa * theta))
    valid = positive & (guess > phi0)
    if negative is not None:
        valid |= negative & (guess < phi0) & (guess > 0)
    return np.where(valid & np.isfinite(guess), guess, np.nan)


def _attached(prob, alpha, phi, i):
    """Whether the section of elements i is attached between zero incidence and alpha [rad]
    (at the Mach number of inflow angle phi [rad]): its secant lift slopes C_L / alpha at
    alpha and at alpha / 2 agree within _ATTACHED (a linear lift curve; past stall the
    secant slope falls). True for |alpha| below 1e-3 rad."""
    mach = axial_mach(prob.omega_r[i], np.cos(phi), prob.sound[i]) if prob.uses_mach else None
    cl, _ = prob.section(alpha, mach, i)
    half, _ = prob.section(0.5 * alpha, mach, i)
    return (np.abs(alpha) < 1e-3) | (np.abs(2.0 * half - cl) <= _ATTACHED * np.abs(cl))


_ATTACHED = 0.02  # [-] secant lift slopes at alpha and alpha / 2 this close: attached in between


_GUESS_BRACKET = (0.93, 1.08)  # [-] of the way from phi0 to the first guess: the starting bracket
# (the estimate is within 0.5 % for nine stations in ten and 4 % for all in hover and climb; a
# narrower bracket saves no root-finder iteration: measured)
_JOINED_ENDS = 2048  # [-] up to this many elements both ends of their brackets are evaluated in one
# residual call (fewer calls); above it in one call per end, on arrays half the size (measured)


def _solve_block(rotor, grid, opts, defer_share=0.0):
    """Elements of one block of points: (part, solved, left). part: (element fields,
    converged, iterations, empirical, multiple roots), each of the grid's shape (points,
    azimuths, stations), or with solved given of the elements solved only (flat arrays,
    solved their flat indices in the block); left: the flat indices of the elements left
    unsolved, or None.

    defer_share [-]: where the elements the first guess does not bracket (the search's,
    _bracket) are at most this share of the block, they are left for the caller to solve
    together with other blocks' (solve): the search runs stage by stage, and on a few
    elements its cost is per call, not per element. The others are then solved on their own
    grid (grid_subset). Every element is its own root problem, so the numbers are the same
    either way."""
    prob = ElementProblem(rotor, grid, opts)
    n = grid.size
    phi0 = np.arctan2(prob.vz, prob.omega_r)
    at_phi0 = prob.evaluate(phi0, ALL, loads=False)
    r0 = at_phi0[0]
    far_end = np.where(r0 >= 0, _PHI_LIMIT, -_PHI_LIMIT)
    # 1. a narrow bracket around the small-angle estimate (climb and hover, positive thrust)
    guess = _first_guess(prob, phi0, at_phi0)
    g = np.flatnonzero(np.isfinite(guess) & (r0 != 0))
    bracketed = None
    if g.size:
        near, far = _GUESS_BRACKET
        phi0_g = phi0[g]
        step = guess[g] - phi0_g
        lo = phi0_g + near * step  # the near end (towards phi0), then the far one (np.clip's numbers)
        hi = np.minimum(np.maximum(phi0_g + far * step, -_PHI_LIMIT), _PHI_LIMIT)
        if g.size <= _JOINED_ENDS:  # both ends in one residual call
            both = prob.residual(np.concatenate((lo, hi)), np.concatenate((g, g)))
            r_lo, r_hi = both[:g.size], both[g.size:]
        else:  # one call per end (every element: views, not gathers)
            at = ALL if g.size == n else g
            r_lo, r_hi = prob.residual(lo, at), prob.residual(hi, at)
        sign0 = np.sign(r0[g])
        bracketed = (sign0 * r_lo > 0) & (sign0 * r_hi < 0)
    if g.size == n and np.count_nonzero(bracketed) == n:  # every element: the guess's brackets
        lower, upper, f_lower, f_upper = _ascending(lo, r_lo, hi, r_hi)
        several = np.zeros(n, dtype=bool)
    else:
        near_x, near_f = phi0.copy(), r0.copy()
        far_x, far_f = far_end.copy(), np.full(n, np.nan)
        found = np.zeros(n, dtype=bool)
        changes = np.ones(n, dtype=np.int64)
        if g.size:
            k = g[bracketed]
            near_x[k], near_f[k], far_x[k], far_f[k] = lo[bracketed], r_lo[bracketed], hi[bracketed], r_hi[bracketed]
            found[k] = True
        # 2. elsewhere: search the branch the sign of R(phi0) points to (positive thrust:
        # towards +pi/2); where it has no sign change, search the other one.
        rest = np.flatnonzero(~found)
        if 0 < rest.size <= defer_share * n:  # left to the caller; the others on their own grid
            easy = np.flatnonzero(found)
            lower, upper, f_lower, f_upper = _ascending(near_x[easy], near_f[easy], far_x[easy], far_f[easy])
            sub = grid_subset(grid, easy)
            part = _roots_and_loads(rotor, ElementProblem(rotor, sub, opts), sub, opts, lower, upper, f_lower,
                                    f_upper, np.zeros(easy.size, dtype=bool))
            return part, easy, rest
        if rest.size:
            bracket = _bracket(prob, rest, phi0[rest], r0[rest], far_end[rest])
            for whole, part in zip((near_x, near_f, far_x, far_f, found, changes), bracket):
                whole[rest] = part
        retry = np.flatnonzero(~found)
        if retry.size:
            bracket = _bracket(prob, retry, phi0[retry], r0[retry], -far_end[retry])
            for whole, part in zip((near_x, near_f, far_x, far_f, found, changes), bracket):
                whole[retry] = part
        lower, upper, f_lower, f_upper = _ascending(near_x, near_f, far_x, far_f)
        several = changes > 1
    return _roots_and_loads(rotor, prob, grid, opts, lower, upper, f_lower, f_upper, several), None, None


def _ascending(near_x, near_f, far_x, far_f):
    """Brackets from their near and far ends [rad] and R there: (lower, upper, R at lower, R at
    upper), lower <= upper; the arrays themselves where every bracket already ascends (positive
    thrust everywhere, as in hover: find_roots writes into none of them)."""
    low = near_x <= far_x
    if np.count_nonzero(low) == low.size:
        return near_x, far_x, near_f, far_f
    return (np.where(low, near_x, far_x), np.where(low, far_x, near_x), np.where(low, near_f, far_f),
            np.where(low, far_f, near_f))


def _roots_and_loads(rotor, prob, grid, opts, lower, upper, f_lower, f_upper, several):
    """The roots of every element of prob in its bracket [lower, upper] [rad] (R there: f_lower,
    f_upper), the loads there and the convergence test: _solve_block's tuple (several: the
    multiple-roots flags)."""
    n = grid.size

    def residual(x, i):  # find_roots' indices ascend: all n of them are every element, a view, not a gather
        return prob.residual(x, ALL if i.size == n else i)

    root = find_roots(
        residual, lower, upper, f_lower, f_upper,
        xtol=opts.angle_tolerance, ftol=1e-3 * opts.residual_tolerance * prob.kappa,
        max_iterations=opts.max_iterations,
    )
    phi = np.where(np.isfinite(root.x), root.x, 0.0)
    residual, s, c, f, alpha, mach, cl, cd, cn, ct, extra = prob.evaluate(phi, ALL)
    loads = element_loads(prob, rotor, phi, s, c, f, cl, cd, cn, ct, extra)
    scale = prob.sigma_r * np.abs(cn) + prob.kappa
    ok = root.converged & loads["regular"] & (np.abs(residual) <= opts.residual_tolerance * scale)
    fields = {
        "alpha": alpha, "inflow_angle": phi, "cl": cl, "cd": cd, "mach": mach,
        "thrust_per_length": loads["thrust_per_length"], "torque_per_length": loads["torque_per_length"],
        "induced_velocity": loads["induced_velocity"], "swirl_velocity": loads["swirl_velocity"],
        "tip_loss_factor": f,
        "reynolds": grid.reynolds if grid.reynolds is not None else np.full(n, np.nan),
    }
    shape = grid.shape  # (points, azimuths, stations)
    ok2 = ok.reshape(shape)
    every_ok = np.count_nonzero(ok) == n
    for key, value in fields.items():
        fields[key] = value.reshape(shape) if every_ok else np.where(ok2, value.reshape(shape), np.nan)
    return (fields, ok2, root.iterations.reshape(shape), loads["empirical"].reshape(shape) & ok2,
            several.reshape(shape) & ok2)

