"""The semantic checker: ``analyze(unit, stage, version, source) -> Analysis``."""

from .analysis import Analysis, FunctionInfo, ParameterInfo, Symbol, Use
from .checker import analyze
from .codes import CODES

__all__ = ["analyze", "Analysis", "CODES", "FunctionInfo", "ParameterInfo", "Symbol", "Use"]
