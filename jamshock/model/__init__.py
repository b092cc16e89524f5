"""The paper's analytic model: the 1D chain's Eqs. 1-5 (theory) and the effective particle of Fig. 4b."""
