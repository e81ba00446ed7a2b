"""Immutable data model: mass properties, geometry, flight conditions, derivatives, aircraft."""

from .aircraft import Aircraft, ControlLimits, PerformanceData, ReferenceCondition
from .condition import FlightCondition
from .derivatives import StabilityDerivatives
from .geometry import Geometry
from .mass import MassProperties

__all__ = ["Aircraft", "ControlLimits", "PerformanceData", "ReferenceCondition", "FlightCondition",
           "StabilityDerivatives", "Geometry", "MassProperties"]
