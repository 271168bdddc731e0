"""SB3 callbacks for impedance policies."""

from sb3_vic.callbacks.impedance_logger import ImpedanceLoggerCallback

__all__ = ["ImpedanceLoggerCallback"]
