"""Job sizing from the config alone: the contact law's prefactor form is the config's name."""

import pytest

from jamshock.md.contact import mean_pair_prefactor, prefactor_form_code
from jamshock.workflow import sizing


def test_prefactor_form_changes_the_expected_steps():
    """'textbook' has a different mean pair prefactor than 'paper', so a different sound speed,
    front speed and time step: the sizing must see it (it once read every name as 'paper')."""
    ratio = mean_pair_prefactor(prefactor_form_code("textbook")) / mean_pair_prefactor(prefactor_form_code("paper"))
    assert ratio != pytest.approx(1.0)
    steps = {form: sizing.shock_steps(2000, 20.0, 1e-3, 1.0, prefactor_form=form)
             for form in ("paper", "textbook")}
    assert steps["paper"] != steps["textbook"]
    chain = {form: sizing.chain_steps(800, 1e-3, 2.0, prefactor_form=form) for form in ("paper", "textbook")}
    assert chain["paper"] != chain["textbook"]


def test_unknown_prefactor_form_is_refused():
    with pytest.raises(ValueError, match="prefactor_form"):
        sizing.shock_steps(2000, 20.0, 1e-3, 1.0, prefactor_form="nonsense")
