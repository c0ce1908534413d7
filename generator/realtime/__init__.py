"""The real-time experiment in software (``python -m generator rt``).

The thesis' DS1104 workflow (Chapter IV.9) without the board: the
scenario's generated blocks run on a paced clock in ``sfunctions/rt_runner.c``
(:mod:`.build` compiles it), a :class:`.session.Session` talks to it over
its stdin/stdout line protocol and records the run, and :mod:`.server`
serves a ControlDesk-like dashboard in the browser.
"""
