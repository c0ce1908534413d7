"""Provenance headers and the one escaping function for input text in C.

A robot file's title reaches every generated file's header comment. Hostile
text there must neither end the comment, nor start a nested one, nor form a
trigraph, nor break the line: the generated C still compiles with the strict
flags, and nothing of the text lies outside a comment."""

from __future__ import annotations

import json
import random
import re
import subprocess
from pathlib import Path

import pytest

from generator.emit.pipeline import regenerate
from generator.emit.provenance import comment_text

from .ckernels import STRICT, compilers

ROOT = Path(__file__).resolve().parents[1]
HOSTILE = 'Arm */ int evil_title; /* ??/ ??= \t line\nbreak \x07 ** / * / end'


def test_comment_text_leaves_nothing_that_ends_or_bends_a_comment():
    rng = random.Random(7)
    alphabet = "*/?=\n\t\x00ab \\é"
    for _ in range(2000):
        text = "".join(rng.choice(alphabet) for _ in range(rng.randint(0, 12)))
        safe = comment_text(text)
        assert "*/" not in safe and "/*" not in safe and "??" not in safe
        assert not re.search(r"[\x00-\x1f\x7f]", safe)
        # only the offending characters change: the rest is kept in order
        assert safe.replace(" ", "") == re.sub(r"[\x00-\x1f\x7f]", "", text).replace(" ", "")
    plain = "Planar 2R arm (Spong, Hutchinson, Vidyasagar 2006, Sec. 7.4) -- é"
    assert comment_text(plain) == plain


def _strip_comments(code: str) -> str:
    return re.sub(r"/\*.*?\*/", "", code, flags=re.S)


def test_hostile_title_stays_inside_the_header_comments(tmp_path):
    text = (ROOT / "robots" / "planar2r.yaml").read_text()
    robot = tmp_path / "planar2r.yaml"
    robot.write_text(re.sub(r"^title: .*$", lambda _: f"title: {json.dumps(HOSTILE)}", text, count=1, flags=re.M))
    result = regenerate(robot, tmp_path / "out", samples=5)
    folder = tmp_path / "out" / result.robot
    for path in sorted(folder.glob("*.[ch]")):
        code = path.read_text()
        assert "evil_title" not in _strip_comments(code), path.name
        assert "??" not in code, path.name
    for compiler in compilers():
        for source in ("planar2r_model.c", "planar2r_blocks.c"):
            cmd = [compiler, *STRICT, "-c", str(folder / source), f"-I{folder}", "-o", str(tmp_path / "x.o")]
            run = subprocess.run(cmd, capture_output=True, text=True)
            assert run.returncode == 0, run.stderr


@pytest.mark.parametrize("field", ["unit", "doc"])
def test_parameter_text_is_escaped_in_the_parameter_table(tmp_path, field):
    text = (ROOT / "robots" / "planar2r.yaml").read_text()
    robot = tmp_path / "planar2r.yaml"
    value = json.dumps("kg ??= /* nested")
    robot.write_text(text.replace("l1: {value: 1.0, unit: m}", f"l1: {{value: 1.0, {field}: {value}}}", 1))
    assert robot.read_text() != text
    result = regenerate(robot, tmp_path / "out", samples=5)
    header = (tmp_path / "out" / result.robot / "planar2r_model.h").read_text()
    line = next(x for x in header.splitlines() if "PLANAR2R_P_L1 " in x)
    assert "? ?=" in line and "/ * nested" in line and line.count("/*") == 1
