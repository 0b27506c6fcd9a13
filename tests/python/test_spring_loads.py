"""The spring/pad stiffness over load that the study reports: eq. (3) through the
SecondarySuspension FMU with FlexiLoco's parameters, against the closed form of its
no-load limit and its sign change on the tilting pad."""

import pytest
from fmpy import read_model_description

from conftest import fmu_path
from flexiloco.spring_loads import Assembly


@pytest.fixture(scope="module")
def fmus():
    return fmu_path("SecondarySuspension"), fmu_path("FlexiLoco")


def test_fixed_ends_without_load_are_the_clamped_column(fmus):
    # F_z → 0 with fixed ends: 1/k = H³/(12 B) + H/S (Gross's column, by hand from the
    # parameters).
    start = {v.name: float(v.start) for v in read_model_description(fmus[1]).modelVariables
             if v.name.startswith("spring.")}
    e, g, d, dm, h, n = (start[f"spring.{q}"] for q in ("E", "G", "d", "D", "H", "n"))
    b = 2 * e * g * d ** 4 * h / (32 * n * dm * (2 * g + e))
    s = e * d ** 4 * h / (8 * n * dm ** 3)
    want = 1 / (h ** 3 / (12 * b) + h / s)
    a = Assembly(*fmus, pads=False)
    try:
        assert a.stiffness(1.0) == pytest.approx(want, rel=1e-5)
        assert a.zero_load(1e3, 120e3) is None, "fixed ends stay positive below buckling"
    finally:
        a.close()


def test_the_tilting_pad_loses_its_stiffness_at_one_load(fmus):
    a = Assembly(*fmus, pads=True)
    try:
        f0 = a.zero_load(1e3, 120e3, tol=1.0)
        assert f0 is not None
        assert a.stiffness(f0 - 10.0) > 0 > a.stiffness(f0 + 10.0)
        # The pad softens the spring: below F_0 the pad stiffness is under the fixed ends'.
        fixed = Assembly(*fmus, pads=False)
        try:
            assert 0 < a.stiffness(0.5 * f0) < fixed.stiffness(0.5 * f0)
        finally:
            fixed.close()
    finally:
        a.close()
