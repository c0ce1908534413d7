"""Long lines of rendered C broken between arguments (generator/emit/layout.py):
only whitespace changes, comments and literals are never cut, and the
committed generated C stays within about 100 columns."""

from __future__ import annotations

import re
from pathlib import Path

from generator.emit.layout import wrap_c_lines, wrap_line
from generator.emit.printer import LINE_WIDTH

ROOT = Path(__file__).resolve().parents[1]
PROTOTYPE = ("int enp3dof_fixed_forward_dynamics(const double q[ENP3DOF_FIXED_NQ], const double dq[ENP3DOF_FIXED_NQ], "
             "const double tau[ENP3DOF_FIXED_NQ], const double p[ENP3DOF_FIXED_NP], double out[ENP3DOF_FIXED_NQ])")


def _tokens(text: str) -> str:
    return "".join(re.sub(r"/\*.*?\*/", " ", text, flags=re.S).split())


def test_a_prototype_is_broken_at_its_commas_under_its_first_argument():
    lines = wrap_line(PROTOTYPE)
    assert len(lines) > 1 and all(len(line) <= LINE_WIDTH for line in lines)
    column = PROTOTYPE.index("(") + 1
    assert all(line[:column].strip() == "" and line[column] != " " for line in lines[1:])
    assert _tokens("\n".join(lines)) == _tokens(PROTOTYPE)


def test_a_condition_breaks_before_its_operators_and_a_trailing_comment_goes_above():
    line = ("    if (!robogen_all_finite(ENP3DOF_NQ, q) || !robogen_all_finite(ENP3DOF_NQ, dq) "
            "|| !robogen_all_finite(ENP3DOF_NQ, tau)) {  /* the inputs */")
    lines = wrap_line(line)
    assert lines[0] == "    /* the inputs */"
    assert lines[1].endswith("dq)") and lines[2].startswith("        || !robogen_all_finite(ENP3DOF_NQ, tau)) {")


def test_what_cannot_be_broken_safely_is_left_alone():
    long_name = "x" * 120
    for line in (f'    mexErrMsgTxt("{long_name}, {long_name}");', f"#define A_MACRO(a, b) ({long_name}, {long_name})",
                 f" * a comment line ({long_name}, {long_name})", f"    y = {long_name};",
                 f"    y = f(a, b);  /* one */ /* two {long_name} */"):
        assert wrap_line(line) == [line]
    macro = f"#define M(a) \\\n    g(a, {long_name}, {long_name})\n"
    assert wrap_c_lines(macro) == macro


def test_committed_c_changes_only_in_whitespace_and_keeps_to_the_width():
    files = sorted((ROOT / "generated").glob("*/*.[ch]"))
    assert files
    for path in files:
        text = path.read_text()
        assert wrap_c_lines(text) == text, f"{path} is not wrapped: regenerate"
    model = (ROOT / "generated" / "enp3dof" / "enp3dof_fixed_model.c").read_text()
    assert max(len(line) for line in model.splitlines() if not line.lstrip().startswith(("*", "/*"))) <= 2 * LINE_WIDTH
    signature = next(line for line in model.splitlines() if line.startswith("int enp3dof_fixed_forward_dynamics("))
    assert len(signature) <= LINE_WIDTH
