"""Identification of a robot's dynamic parameters (issue 13): base
parameters of the regressor (:mod:`.base`), exciting trajectories
(:mod:`.excitation`), and the offline estimate from a run's log
(:mod:`.offline`, its output files :mod:`.report`)."""
