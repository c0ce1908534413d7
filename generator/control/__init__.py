"""Controllers designed from the model: gains of PD, PID and computed torque (IV.5-IV.7)."""
