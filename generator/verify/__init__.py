"""The model checks: Lagrange against Newton-Euler, physical identities, and the
CheckedModel record, the only input that emission accepts."""
