"""jamshock: shocks in jammed packings of Hertzian disks (Gómez et al., PRL 108, 058001, 2012)."""

__version__ = "0.1.0"
