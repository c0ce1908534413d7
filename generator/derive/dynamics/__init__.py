"""Equations of motion: Lagrange (trace form) and recursive Newton-Euler."""
