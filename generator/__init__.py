"""robogen: verified symbolic model generation for serial robot manipulators.

Layers (each a set of small pure functions with typed records between them):
description (YAML -> RobotDescription), kinematics and dynamics (SymPy
derivation), checks (symbolic, numeric, independent oracle), emission
(C printing, CSE) and rendering (Jinja templates).
"""

__version__ = "0.1.0"
