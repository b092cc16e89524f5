"""A piston run: its parameters and time step, the run itself, its recorded fields and its
blow-up checks.
"""
