"""Native models of a user's robot: the content-addressed cache of generated
C folders (models.py), the shared-library binding of a model's kernels
(binding.py) and the state tables that ``eval --states`` reads (states.py).

The look-up side never imports SymPy: a robot whose model is already built
is evaluated in compiled C without deriving anything.
"""
