"""The paper's analytic model: the steady-front relations of the chain (Eqs. 2 and 5), W(delta)
(Eq. 4) and the effective particle of Fig. 4b.
"""
