"""Eq. 1: energy, force and stiffness against finite differences, and the prefactor forms."""

import math

import pytest

from jamshock.md.contact import (
    PAPER,
    TEXTBOOK,
    ContactLaw,
    check_alpha,
    contact_energy,
    contact_force,
    contact_stiffness,
    pair_prefactor,
    prefactor_form_code,
    wall_prefactor,
)


@pytest.mark.parametrize("alpha", [2.0, 2.5, 3.0, 3.7, 4.0])
@pytest.mark.parametrize("delta", [1e-4, 3e-3, 0.05])
def test_force_and_stiffness_are_derivatives(alpha, delta):
    # Central differences with h = 1e-4 delta have relative truncation error ~ h^2 / delta^2 ~ 1e-8.
    eps, h = 0.37, 1e-4 * delta
    f_fd = (contact_energy(eps, delta + h, alpha) - contact_energy(eps, delta - h, alpha)) / (2 * h)
    k_fd = (contact_force(eps, delta + h, alpha) - contact_force(eps, delta - h, alpha)) / (2 * h)
    assert contact_force(eps, delta, alpha) == pytest.approx(f_fd, rel=1e-6)
    assert contact_stiffness(eps, delta, alpha) == pytest.approx(k_fd, rel=1e-6)


def test_no_force_without_overlap():
    for f in (contact_energy, contact_force, contact_stiffness):
        assert f(1.0, 0.0, 2.5) == 0.0
        assert f(1.0, -0.1, 2.5) == 0.0


def test_hertz_values():
    assert contact_energy(1.0, 0.01, 2.5) == pytest.approx(0.01**2.5 / 2.5, rel=1e-14)
    assert contact_force(2.0, 0.04, 2.5) == pytest.approx(2.0 * 0.008, rel=1e-14)


def test_prefactor_forms():
    assert pair_prefactor(0.5, 0.5, PAPER) == pytest.approx(4 / 3 * 0.25)
    assert pair_prefactor(0.5, 0.5, TEXTBOOK) == pytest.approx(4 / 3 * 0.5)
    assert wall_prefactor(0.4, PAPER) == pytest.approx(4 / 3 * 0.4)
    assert wall_prefactor(0.4, TEXTBOOK) == pytest.approx(4 / 3 * math.sqrt(0.4))
    # The wall is the R_j -> infinity limit of the pair.
    assert pair_prefactor(0.4, 1e12, PAPER) == pytest.approx(wall_prefactor(0.4, PAPER), rel=1e-9)
    assert pair_prefactor(0.4, 1e12, TEXTBOOK) == pytest.approx(wall_prefactor(0.4, TEXTBOOK), rel=1e-9)


def test_bad_alpha_and_form():
    for bad in (1.9, 4.1, -1):
        with pytest.raises(ValueError, match="alpha"):
            check_alpha(bad)
    with pytest.raises(ValueError, match="prefactor_form"):
        prefactor_form_code("hooke")


def test_contact_law_carries_the_form_code_of_a_name():
    assert ContactLaw.of(2.5, "paper") == (2.5, PAPER, 0.0)
    law = ContactLaw.of(3, "textbook", damping=1)
    assert law == (3.0, TEXTBOOK, 1.0) and type(law.alpha) is float and type(law.form) is int
    with pytest.raises(ValueError, match="prefactor_form='hooke'"):
        ContactLaw.of(2.5, "hooke")
