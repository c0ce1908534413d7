"""Robot descriptions: the YAML reader, the validated records and their loader."""

from .loader import load_description, parse_description
from .robot import DHRow, Drive, Friction, Inertial, Joint, Limits, Parameter, RobotDescription

__all__ = ["DHRow", "Drive", "Friction", "Inertial", "Joint", "Limits", "Parameter", "RobotDescription",
           "load_description", "parse_description"]
