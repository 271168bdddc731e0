"""SB3 callbacks for impedance policies."""

from sb3_vic.callbacks.impedance_figures import ImpedanceFigureCallback
from sb3_vic.callbacks.impedance_logger import ImpedanceLoggerCallback

__all__ = ["ImpedanceFigureCallback", "ImpedanceLoggerCallback"]
