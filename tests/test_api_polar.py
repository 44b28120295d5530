"""Polars as API questions (helicalc/api/polar.py): a polar's curve at one Mach number, the
table at a Reynolds number, the change of writing it as C81."""

from __future__ import annotations

import pytest

from helicalc.api.polar import c81_change, load_polar, polar_curve, table_at


def test_a_symmetric_section_has_no_lift_at_zero_incidence():
    curve = polar_curve("naca0012", [-4.0, 0.0, 4.0])
    assert [r["alpha_deg"] for r in curve.rows] == [-4.0, 0.0, 4.0]
    assert curve.rows[1]["cl"] == pytest.approx(0.0, abs=1e-9)
    assert curve.rows[2]["cl"] == pytest.approx(-curve.rows[0]["cl"])
    assert curve.mach == curve.table.reference_mach
    assert curve.warnings == []


def test_a_reynolds_number_outside_the_tables_is_a_warning():
    table, warnings = table_at(load_polar("naca0015"), 5e4)
    assert len(warnings) == 1 and table.reynolds == pytest.approx(8e4)


def test_a_table_subsampled_to_c81_changes_a_little():
    from helicalc.airfoil.c81 import MAX_COUNT, c81_table_from

    table, _ = table_at(load_polar("naca0012"), None)
    assert table.alpha.size > MAX_COUNT
    cl, cd = c81_change(table, c81_table_from(table, resample=True))
    assert 0.0 < cl < 0.01 and 0.0 <= cd < 0.01
