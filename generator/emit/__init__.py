"""C out: the C printer, CSE planning and trigonometric reduction, the kernel,
block and S-function registries, Jinja rendering, the regenerate pipeline and the
compiler flags. Emission accepts only a verify.checks.CheckedModel."""
