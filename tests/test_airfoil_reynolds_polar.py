"""helicalc.airfoil.reynolds.ReynoldsPolar: a PolarSet evaluated at each element's Reynolds
number equals polar_for_reynolds(set, Re).coefficients element by element (to round-off),
for the bundled NACA 0015 (eight Reynolds numbers) and synthetic multi-Mach sets, and it
reads like a TablePolar where the rest of the code looks."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from helicalc.airfoil import ReynoldsPolar as ExportedReynoldsPolar
from helicalc.airfoil.library import load_polar_set
from helicalc.airfoil.polar import LinearPolar, TablePolar, mach_warning
from helicalc.airfoil.readers import read_polar
from helicalc.airfoil.reynolds import (
    PolarSet,
    ReynoldsPolar,
    polar_for_reynolds,
    reynolds_warning,
)

DATA = Path(__file__).resolve().parent / "data"
TOL = 1e-12
# below, at, between and above the bundled NACA 0015's tables (8e4 ... 1e7)
RE_VALUES = (1e3, 5e4, 8e4, 1.1e5, 3.6e5, 5e5, 7e5, 1.5e6, 4e6, 1e7, 3e7)


@pytest.fixture(scope="module")
def naca0015():
    return load_polar_set("naca0015")


def _reference(polar_set, alpha, mach, reynolds):
    """polar_for_reynolds element by element (the slow, obvious way)."""
    alpha, mach, reynolds = np.broadcast_arrays(alpha, mach, reynolds)
    cl, cd = np.empty(alpha.shape), np.empty(alpha.shape)
    for index in np.ndindex(alpha.shape):
        table = polar_for_reynolds(polar_set, float(reynolds[index]))
        cl[index], cd[index] = table.coefficients(alpha[index], mach[index])
    return cl, cd


def _close(got, want):
    for g, w in zip(got, want):
        assert np.shape(g) == np.shape(w)
        np.testing.assert_allclose(g, w, rtol=0, atol=TOL)


def _prandtl_glauert(polar_set):
    """The set with the prandtl-glauert rule (a C_L-only rule: ReynoldsPolar then equals
    polar_for_reynolds at every Reynolds number; the bundled compressible-stall rule reads each
    table at its own stall, see tests/test_compressibility_stall.py)."""
    return replace(polar_set, polars=tuple(replace(t, compressibility="prandtl-glauert") for t in polar_set.polars))


def test_equals_polar_for_reynolds_at_one_reynolds_number(naca0015):
    naca0015 = _prandtl_glauert(naca0015)
    rng = np.random.default_rng(11)
    alpha = rng.uniform(-7.0, 7.0, 3000)  # every incidence, wrapped
    mach = rng.uniform(0.0, 1.0, 3000)  # with Prandtl-Glauert, capped above 0.95
    polar = ReynoldsPolar(naca0015)
    assert len(naca0015.polars) == 8 and naca0015.polars[0].compressibility == "prandtl-glauert"
    for re in RE_VALUES:
        want = polar_for_reynolds(naca0015, re).coefficients(alpha, mach)
        _close(polar.coefficients(alpha, mach, np.full(alpha.shape, re)), want)
        _close(polar.coefficients(alpha, mach, re), want)  # a scalar Re broadcasts


def test_equals_polar_for_reynolds_element_by_element(naca0015):
    naca0015 = _prandtl_glauert(naca0015)
    rng = np.random.default_rng(5)
    shape = (7, 40)  # points x stations, as the solver's arrays
    alpha = rng.uniform(-0.5, 0.8, shape)
    mach = np.broadcast_to(np.linspace(0.1, 0.7, shape[1]), shape)
    reynolds = np.exp(rng.uniform(np.log(1e4), np.log(5e7), shape))
    got = ReynoldsPolar(naca0015).coefficients(alpha, mach, reynolds)
    _close(got, _reference(naca0015, alpha, mach, reynolds))


def test_scalar_inputs(naca0015):
    naca0015 = _prandtl_glauert(naca0015)
    polar = ReynoldsPolar(naca0015)
    for re in RE_VALUES:
        cl, cd = polar.coefficients(0.12, 0.4, re)
        want = polar_for_reynolds(naca0015, re).coefficients(0.12, 0.4)
        assert np.ndim(cl) == 0 and np.ndim(cd) == 0
        _close((cl, cd), want)


def test_no_reynolds_number_is_the_default_table(naca0015):
    polar = ReynoldsPolar(naca0015)
    alpha = np.linspace(-3.0, 3.0, 101)
    got = polar.coefficients(alpha, 0.3)
    want = naca0015.default().coefficients(alpha, 0.3)
    assert all(np.array_equal(g, w) for g, w in zip(got, want))


def test_reads_like_a_table_polar(naca0015):
    polar = ReynoldsPolar(naca0015)
    first = naca0015.polars[0]
    assert ExportedReynoldsPolar is ReynoldsPolar
    assert polar.needs_reynolds is True and ReynoldsPolar.needs_reynolds is True
    assert TablePolar.needs_reynolds is False and LinearPolar.needs_reynolds is False
    assert first.needs_reynolds is False
    assert polar.name == naca0015.name == "NACA 0015"
    assert polar.source == naca0015.source
    assert polar.notes == first.notes
    assert np.array_equal(polar.mach, first.mach)
    assert polar.compressibility == first.compressibility
    assert polar.reference_mach == first.reference_mach
    assert polar.reynolds is None
    assert polar.default_reynolds == naca0015.default_reynolds
    assert polar.mach_range() == first.mach_range()
    assert polar.reynolds_range() == (8e4, 1e7)
    assert ReynoldsPolar(first).polar_set.polars == (first,)  # a table is a set of one


def test_table_and_linear_polars_accept_and_ignore_reynolds(naca0015):
    alpha = np.linspace(-1.0, 1.0, 21)
    for polar in (naca0015.polars[2], LinearPolar(cd0=0.01, compressibility="prandtl-glauert")):
        plain = polar.coefficients(alpha, 0.5)
        for re in (None, 1e5, np.full(alpha.shape, 3e6)):
            for got in (polar.coefficients(alpha, 0.5, re), polar.coefficients(alpha, 0.5, reynolds=re)):
                assert all(np.array_equal(a, b) for a, b in zip(got, plain))


def test_mach_warning_takes_it_like_its_first_table(naca0015):
    polar = ReynoldsPolar(naca0015)
    for mach in (0.5, 0.99, np.array([0.2, 0.97])):
        assert mach_warning(polar, mach) == mach_warning(naca0015.polars[0], mach)
    assert mach_warning(polar, 0.99) is not None
    multi = ReynoldsPolar(_multi_mach_set())
    for mach in (0.4, 0.1, 0.9, np.array([0.3, 0.7])):
        assert mach_warning(multi, mach) == mach_warning(multi.polar_set.polars[0], mach)
    assert mach_warning(multi, 0.9) is not None


def _synthetic(reynolds, scale, alpha, mach):
    """Made-up multi-Mach full-circle table (not aerodynamic data)."""
    a = np.asarray(alpha)
    cl = np.stack([scale * (1 + m) * np.sin(a) * np.cos(a) for m in mach])
    cd = np.stack([0.01 * scale + (1 + m) * np.sin(a) ** 2 for m in mach])
    return TablePolar(alpha=a, mach=list(mach), cl=cl, cd=cd, compressibility="none",
                      reynolds=reynolds, name="SYN")


def _multi_mach_set():
    mach = (0.3, 0.5, 0.7)
    coarse = np.linspace(-np.pi, np.pi, 37)
    fine = np.linspace(-np.pi, np.pi, 91)
    inside = np.sort(np.random.default_rng(1).uniform(-3, 3, 50))
    uneven = np.concatenate([[-np.pi], inside, [np.pi]])
    tables = (
        _synthetic(2e5, 5.0, coarse, mach),
        _synthetic(1e6, 6.0, fine, mach),
        _synthetic(4e6, 6.5, uneven, mach),
    )
    return PolarSet(tables, 1e6, "SYN")


def test_multi_mach_sets_with_different_incidence_grids():
    polar_set = _multi_mach_set()
    polar = ReynoldsPolar(polar_set)
    rng = np.random.default_rng(8)
    n = 500
    alpha = rng.uniform(-4.0, 4.0, n)
    mach = rng.uniform(0.1, 0.9, n)  # inside and outside the Mach range
    reynolds = np.exp(rng.uniform(np.log(5e4), np.log(2e7), n))
    _close(polar.coefficients(alpha, mach, reynolds), _reference(polar_set, alpha, mach, reynolds))
    for re in (1e5, 2e5, 5e5, 1e6, 3e6, 1e8):
        want = polar_for_reynolds(polar_set, re).coefficients(alpha, mach)
        _close(polar.coefficients(alpha, mach, np.full(n, re)), want)
    want = polar_for_reynolds(polar_set, 7e5).coefficients(0.2, 0.45)
    _close(polar.coefficients(0.2, 0.45, 7e5), want)


def test_multi_mach_fixture_at_two_reynolds_numbers():
    # the 11-Mach C81 fixture, and a copy scaled by 1.2 standing for a second Reynolds number
    table = replace(read_polar(DATA / "c81_synthetic_11mach.c81"), reynolds=1e6)
    other = replace(table, cl=table.cl * 1.2, cd=table.cd * 0.8, reynolds=3e6)
    polar_set = PolarSet((table, other), 1e6, table.name)
    rng = np.random.default_rng(4)
    alpha = rng.uniform(-np.pi, np.pi, (30, 10))
    mach = rng.uniform(0.0, 0.95, (30, 10))
    reynolds = np.exp(rng.uniform(np.log(5e5), np.log(6e6), (30, 10)))
    got = ReynoldsPolar(polar_set).coefficients(alpha, mach, reynolds)
    _close(got, _reference(polar_set, alpha, mach, reynolds))


def test_karman_tsien_applies_after_the_blend(naca0015):
    # Karman-Tsien is nonlinear in C_L: blending first, as the blended table does, matters
    kt = PolarSet(tuple(replace(t, compressibility="karman-tsien", reference_mach=0.1)
                        for t in naca0015.polars), naca0015.default_reynolds, naca0015.name)
    rng = np.random.default_rng(9)
    alpha = rng.uniform(-0.6, 0.6, 400)
    mach = rng.uniform(0.0, 0.9, 400)
    reynolds = np.exp(rng.uniform(np.log(5e4), np.log(2e7), 400))
    got = ReynoldsPolar(kt).coefficients(alpha, mach, reynolds)
    _close(got, _reference(kt, alpha, mach, reynolds))


def test_edges_of_the_reynolds_range(naca0015):
    polar = ReynoldsPolar(naca0015)
    alpha = np.full(4, 0.1)
    cl, _ = polar.coefficients(alpha, 0.2, np.array([0.0, 8e4, np.nan, -1.0]))
    lowest = naca0015.polars[0].coefficients(0.1, 0.2)[0]
    assert cl[0] == pytest.approx(lowest, abs=TOL) and cl[1] == pytest.approx(lowest, abs=TOL)
    assert np.isnan(cl[2]) and np.isnan(cl[3])
    cl, _ = polar.coefficients(np.array([np.nan, 0.1]), 0.2, np.array([5e5, 5e5]))
    assert np.isnan(cl[0]) and np.isfinite(cl[1])


def test_a_set_of_one_ignores_reynolds(naca0015):
    table = naca0015.polars[4]
    polar = ReynoldsPolar(PolarSet.of(table))
    alpha = np.linspace(-1, 1, 11)
    want = table.coefficients(alpha, 0.3)
    for re in (None, 1e3, np.full(11, 1e9)):
        assert all(np.array_equal(g, w) for g, w in zip(polar.coefficients(alpha, 0.3, re), want))


def test_tables_must_agree_in_mach_and_compressibility(naca0015):
    first, second = naca0015.polars[:2]
    with pytest.raises(ValueError, match="compressibility"):
        ReynoldsPolar(PolarSet((first, replace(second, compressibility="karman-tsien"))))
    multi = _multi_mach_set().polars
    with pytest.raises(ValueError, match="Mach numbers"):
        ReynoldsPolar(PolarSet((multi[0], replace(multi[1], mach=[0.3, 0.5, 0.8]))))


def test_reynolds_helpers_take_it_and_arrays(naca0015):
    polar = ReynoldsPolar(naca0015)
    assert polar_for_reynolds(polar, 7e5) is naca0015.polars[3]
    assert reynolds_warning(polar, 5e5) is None
    assert reynolds_warning(polar, 2e7) == reynolds_warning(naca0015, 2e7)
    assert reynolds_warning(polar, np.array([1e5, 2e6])) is None
    warning = reynolds_warning(polar, np.array([[5e4, 2e6], [3e6, 2e7]]))
    assert "Re = 5e+04 to 2e+07" in warning and "end tables" in warning
    assert reynolds_warning(polar, np.array([])) is None
    single = PolarSet.of(naca0015.polars[0])
    assert "is ignored" in reynolds_warning(single, np.array([8e4, 1e6]))
    assert reynolds_warning(single, np.array([5e4, 1e5])) is None
