"""Exports of the checked model into other tools' formats: CasADi today (casadi.py);
URDF, FMU and the Python bindings belong here too."""
