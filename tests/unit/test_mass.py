"""MassProperties: full tensor, validation of physically impossible inertias."""

import numpy as np
import pytest

from phugoid.errors import InputError
from phugoid.model import MassProperties


def test_tensor_layout_positive_product_convention():
    m = MassProperties.from_components(1000.0, 1000.0, 2000.0, 2500.0, Ixy=10.0, Ixz=-50.0, Iyz=5.0)
    J = m.inertia
    assert J[0, 2] == 50.0 and J[2, 0] == 50.0  # -Ixz
    assert J[0, 1] == -10.0 and J[1, 2] == -5.0
    assert (m.Ixx, m.Iyy, m.Izz, m.Ixy, m.Ixz, m.Iyz) == (1000.0, 2000.0, 2500.0, 10.0, -50.0, 5.0)
    assert np.allclose(m.inertia_inverse @ J, np.eye(3))
    with pytest.raises(ValueError):
        m.inertia[0, 0] = 1.0  # immutable


@pytest.mark.parametrize("kwargs, fragment", [
    (dict(mass=-1.0, Ixx=1, Iyy=1, Izz=1), "mass must be > 0"),
    (dict(mass=float("nan"), Ixx=1, Iyy=1, Izz=1), "mass must be finite"),
    (dict(mass=1.0, Ixx=-5, Iyy=10, Izz=10), "Ixx must be > 0"),
    (dict(mass=1.0, Ixx=1, Iyy=1, Izz=5), "triangle inequality"),
    (dict(mass=1.0, Ixx=10, Iyy=20, Izz=25, Ixz=30), "not positive definite"),
])
def test_rejects_impossible_mass_properties(kwargs, fragment):
    with pytest.raises(InputError, match=fragment):
        MassProperties.from_components(**kwargs)


def test_triangle_rule_allows_the_rounding_of_published_inertias():
    # Roskam Part I App. B, Learjet 24 cruise: Ixx 28000, Iyy 18800, Izz 47000, Ixz 1300 slug ft^2
    # (body axes) is 0.8 % beyond the triangle limit, within the 1 % rounding allowance
    MassProperties.from_components(1.0, 28000.0, 18800.0, 47000.0, Ixz=1300.0)
    with pytest.raises(InputError, match="by 1.1 %"):       # just beyond the allowance
        MassProperties.from_components(1.0, 1.0, 1.0, 2.0 / 0.989)


def test_hypothetical_variation_may_leave_the_triangle_rule_but_not_positive_definiteness():
    m = MassProperties.from_components(1.0, 1.0, 1.0, 3.0, realizable=False)
    assert m.realizable is False
    assert m.with_mass(2.0).realizable is False and m.in_stability_axes(0.1).Iyy == 1.0
    with pytest.raises(InputError, match="not positive definite"):
        MassProperties.from_components(1.0, 10, 20, 25, Ixz=30, realizable=False)
    with pytest.raises(InputError, match="triangle inequality"):
        MassProperties.from_components(1.0, 1.0, 1.0, 3.0)


def test_stability_axes_rotation_preserves_trace_and_matches_closed_form():
    # Etkin & Reid (3rd ed.) eq. 4.9,2 style rotation about y by alpha:
    # Ix' = Ix cos^2 a + Iz sin^2 a - Ixz sin 2a (positive-product convention)
    Ix, Iy, Iz, Ixz, a = 2.0e7, 4.7e7, 6.5e7, 1.3e6, np.radians(5.0)
    m = MassProperties.from_components(1.0, Ix, Iy, Iz, Ixz=Ixz)
    s = m.in_stability_axes(a)
    assert s.Ixx == pytest.approx(Ix * np.cos(a) ** 2 + Iz * np.sin(a) ** 2 - Ixz * np.sin(2 * a))
    assert s.Izz == pytest.approx(Ix * np.sin(a) ** 2 + Iz * np.cos(a) ** 2 + Ixz * np.sin(2 * a))
    assert s.Ixz == pytest.approx(0.5 * (Ix - Iz) * np.sin(2 * a) + Ixz * np.cos(2 * a))
    assert np.trace(s.inertia) == pytest.approx(np.trace(m.inertia))
    back = s.in_stability_axes(-a)
    assert np.allclose(back.inertia, m.inertia)
