"""aci: the Adaptive Collaborative Interface for human-robot co-transportation, in simulation."""

__version__ = "0.1.0"
