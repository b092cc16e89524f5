"""Reading the runs: locating fronts, measuring them, the scaling fits and verdicts, the curved
fronts' modulation, the checks behind the verdicts, and model data with known truth.
"""
