"""The symbolic model of a described robot: kinematics, inverse kinematics, both
dynamics formulations (dynamics/), the quantity registry, and the SymPy helpers
they share. Derivation never imports emit/."""
