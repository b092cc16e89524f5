"""What the paper's scaling arguments claim at a general contact exponent alpha.

The paper writes the contact energy as eps delta^alpha / alpha and its model (Eqs. 3-5) for any
alpha, but tests only Hertz, alpha = 5/2.  Its own arguments with alpha in place of 5/2:

  v_s0              v_S(0) ~ c ~ delta0^((alpha - 2)/2): the bulk modulus B ~ delta0^(alpha - 2)
                    at a density that stays finite at jamming
  u_p_star          u_P* ~ delta0^(alpha/2): u_P* = (alpha - 1)^(1/(alpha - 2)) u* and
                    u* = c delta0 / (2R - delta0)
  crossover_ratio   u_P*/u* ~ delta0^0, the constant (alpha - 1)^(1/(alpha - 2)) (`crossover_factor`)
  strong            v_S ~ u_P^((alpha - 2)/alpha): strong fronts in the sonic vacuum
  strong_prefactor  0: strong fronts do not depend on the pressure
  energy            1: K ~ U behind strong fronts
  delta_z           1/2: Delta z ~ delta0^(1/2) near jamming whatever alpha is, so the corrections
                    to scaling (G/B ~ Delta z) keep their form

At alpha = 2 (linear contacts) the model's front moves at c at every u_P: no sonic vacuum and no
strong branch, so the strong exponent is 0 and u_P* marks no crossover (`crossover_factor` is 1
there by convention).  What a packing does there through contacts that open and close is the
data's to say.
"""

from fractions import Fraction

from .theory import crossover_factor

HERTZ = 2.5

#: claim key -> (law as the report writes it, what the claim is called in a verdict)
LAWS = {
    "v_s0": ("v_S(0) ~ δ0^a", "the paper's {}"),
    "u_p_star": ("u_P* ~ δ0^b", "the paper's {}"),
    "crossover_ratio": ("u_P*/u* ~ δ0^r", "the model's {}"),
    "strong": ("v_S ~ u_P^s, strong runs", "the asymptotic {}"),
    "strong_prefactor": ("strong prefactor A(δ0) ~ δ0^p", "the paper's {} (v_S independent of P)"),
    "energy": ("K ~ U^k behind strong fronts", "the paper's {} (K ~ U)"),
    "delta_z": ("Δz ~ δ0^z", "jamming's {}"),
}


NO_CROSSOVER = ("at alpha = 2 the model's front moves at c at every u_P, so there is no crossover "
                "u_P* to measure or to claim")


def has_crossover(alpha=HERTZ):
    """Whether the model has a crossover u_P* between a weak and a strong branch: alpha > 2."""
    return float(alpha) > 2.0


def exponents(alpha=HERTZ):
    """{claim key: exponent} of the scaling laws at contact exponent alpha (keys of `LAWS`)."""
    alpha = float(alpha)
    return {
        "v_s0": (alpha - 2.0) / 2.0,
        "u_p_star": alpha / 2.0,
        "crossover_ratio": 0.0,
        "strong": (alpha - 2.0) / alpha,
        "strong_prefactor": 0.0,
        "energy": 1.0,
        "delta_z": 0.5,
    }


def fraction(value, largest_denominator=20):
    """An exponent as the report writes it: 0.25 -> '1/4', 1.0 -> '1', 3/7 -> '3/7'; a value no
    small fraction gives exactly (alpha not a simple rational) to three decimals."""
    f = Fraction(float(value)).limit_denominator(largest_denominator)
    if abs(float(f) - float(value)) > 1e-9:
        return f"{float(value):.3f}"
    return str(f.numerator) if f.denominator == 1 else f"{f.numerator}/{f.denominator}"


def claim_text(key, alpha=HERTZ):
    """How a verdict names the claim `key` at alpha: 'the paper's 1/4', 'the asymptotic 1/3'."""
    return LAWS[key][1].format(fraction(exponents(alpha)[key]))


def crossover_text(alpha=HERTZ):
    """The model's u_P*/u* at alpha as a verdict names it: "the model's 2.25"."""
    return f"the model's {crossover_factor(alpha):.3g}"
