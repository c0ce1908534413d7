"""Identification of a robot's dynamic parameters (issue 13): base
parameters of the regressor, and (later) excitation and estimation."""
