"""Numbers on the command line: one strict parser, bounded counts, no
repeats, and negative values written as users type them (``--q -0.5,0.2``).

Every case runs ``main()`` in-process; the bad ones must exit 2 with one
line on stderr and no traceback.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from generator.cli import MAX_OMEGA, MAX_SAMPLES, MAX_SEED, _join_negative_values, main, parse_count, parse_number
from generator.errors import UsageError

ROOT = Path(__file__).resolve().parents[1]
PLANAR = str(ROOT / "robots" / "planar2r.yaml")
ENP = str(ROOT / "robots" / "enp3dof.yaml")


def run(capsys, *args: str) -> tuple[int, str, str]:
    code = main(list(args))
    out, err = capsys.readouterr()
    return code, out, err


def assert_usage(capsys, args, *fragments):
    code, out, err = run(capsys, *args)
    assert code == 2, (code, out, err)
    assert len(err.splitlines()) == 1 and "Traceback" not in err, err
    for fragment in fragments:
        assert fragment in err, err
    return err


@pytest.mark.parametrize("text", ["1_000", "\u0661\u0662", "1,5", "0x10", "", " ", "1e", "--1", "1.2.3", "\u00bd",
                                  "\uff11", "1e5\n"])
def test_parse_number_rejects(text):
    with pytest.raises(UsageError, match="--x: expected a number"):
        parse_number(text, "--x")


@pytest.mark.parametrize("text", ["nan", "inf", "-inf", "Infinity", "1e999", "-1e400"])
def test_parse_number_rejects_non_finite(text):
    with pytest.raises(UsageError, match="--x: .*finite"):
        parse_number(text, "--x")


@pytest.mark.parametrize(("text", "value"), [("0", 0.0), ("-0.5", -0.5), ("+2", 2.0), (".5", 0.5), ("5.", 5.0),
                                             ("1e-3", 1e-3), ("-2.5E+2", -250.0)])
def test_parse_number_accepts(text, value):
    assert parse_number(text, "--x") == value


@pytest.mark.parametrize("text", ["1_000", "\u0661\u0662", "1.0", "1e3", "", "-"])
def test_parse_count_rejects_syntax(text):
    with pytest.raises(UsageError, match="--n: expected a whole number"):
        parse_count(text, "--n", 0, 10)


def test_parse_count_bounds():
    assert parse_count("10", "--n", 0, 10) == 10
    with pytest.raises(UsageError, match="--n: must be from 0 to 10, got 11"):
        parse_count("11", "--n", 0, 10)


@pytest.mark.parametrize(("args", "fragments"), [
    (("gains", ENP, "--controller", "pd", "--omega", "1e308"), ("--omega", f"at most {MAX_OMEGA:g}")),
    (("gains", ENP, "--controller", "pd", "--omega", "-5"), ("--omega", "positive")),
    (("gains", ENP, "--controller", "pd", "--omega", "50", "--zeta", "1e300"), ("--zeta", "at most")),
    (("check", PLANAR, "--samples", "-5"), ("--samples", f"from 1 to {MAX_SAMPLES}")),
    (("check", PLANAR, "--samples", "0"), ("--samples", f"from 1 to {MAX_SAMPLES}")),
    (("check", PLANAR, "--samples", "1000000000"), ("--samples", f"from 1 to {MAX_SAMPLES}")),
    (("check", PLANAR, "--seed", "-1"), ("--seed", f"from 0 to {MAX_SEED}")),
    (("check", PLANAR, "--seed", "99999999999"), ("--seed", f"from 0 to {MAX_SEED}")),
    (("check", PLANAR, "--samples", "1_000"), ("--samples", "expected a whole number, got '1_000'")),
    (("check", PLANAR, "--samples", "\u0661\u0662"), ("--samples", "expected a whole number")),
    (("regenerate", PLANAR, "--samples", "1000000000"), ("--samples", f"from 1 to {MAX_SAMPLES}")),
    (("export-casadi", PLANAR, "--out", "x.casadi", "--samples", "-3"), ("--samples", "from 1 to")),
    (("check", PLANAR, "--samples", "5", "--samples", "6"), ("--samples: given more than once",)),
    (("eval", PLANAR, "position", "--q", "1,2", "--q", "3,4"), ("--q: given more than once",)),
    (("eval", PLANAR, "position", "--q", "1,,2"), ("--q", "empty field")),
    (("eval", PLANAR, "position", "--q", "1,2,"), ("--q", "empty field")),
    (("eval", PLANAR, "position", "--q", "1_0,2"), ("--q", "expected comma-separated numbers, got '1_0'")),
    (("eval", PLANAR, "position", "--q", "0.1,\u0662"), ("--q", "expected comma-separated numbers")),
    (("eval", PLANAR, "position", "--q", "0.1,0.2", "--param", "l1=1_0"), ("--param l1", "expected a number")),
    (("eval", PLANAR, "position", "--q", "0.1,0.2", "--param", "l1="), ("--param l1", "expected a number")),
    (("eval", PLANAR, "position", "--q", "0.1,0.2", "--param", "l1=1", "--param", "l1=2"),
     ("--param l1: given more than once",)),
    (("ik", ENP, "--xyz", "0.2,0.4", "--xyz", "0.2,0.4,0.7"), ("--xyz: given more than once",)),
    (("check", PLANAR, "--against-urdf", "x.urdf", "--tolerance", "1e400"), ("--tolerance", "finite")),
])
def test_usage_errors(capsys, args, fragments):
    assert_usage(capsys, args, *fragments)


def test_negative_values_as_the_next_token(capsys):
    """``--q -0.5,0.2`` works as ``--q=-0.5,0.2`` does (argparse alone
    takes ``-0.5,0.2`` for an option)."""
    spaced = run(capsys, "eval", PLANAR, "position", "--q", "-0.5,0.2", "--json")
    joined = run(capsys, "eval", PLANAR, "position", "--q=-0.5,0.2", "--json")
    assert spaced[0] == 0 and spaced == joined
    code, out, err = run(capsys, "ik", ENP, "--xyz", "-0.2,0.4,0.7", "--near", "-1,0,0", "--json")
    assert code == 0 and '"status": "ok"' in out, err
    assert_usage(capsys, ("gains", ENP, "--controller", "pd", "--omega", "-50"), "--omega", "positive")
    assert_usage(capsys, ("check", PLANAR, "--seed", "-2"), "--seed", "from 0 to")


def test_join_negative_values():
    assert _join_negative_values(["eval", "r.yaml", "position", "--q", "-1,2", "--dq", "-.5,0"]) == [
        "eval", "r.yaml", "position", "--q=-1,2", "--dq=-.5,0"]
    # not a number: stays an option; after "--" nothing is touched
    assert _join_negative_values(["ik", "r", "--xyz", "--json"]) == ["ik", "r", "--xyz", "--json"]
    assert _join_negative_values(["--", "--q", "-1"]) == ["--", "--q", "-1"]
    # only numeric options join a value
    assert _join_negative_values(["sim", "s.yaml", "--out", "-1"]) == ["sim", "s.yaml", "--out", "-1"]


@pytest.mark.parametrize("args", [
    ("eval", ENP, "position", "--q", "-0.5,0.2,0.1"),
    ("eval", ENP, "inverse_dynamics", "--q", "-0.5,0.2,0.1", "--dq", "-0.1,-0.2,0.3", "--ddq", "-1,0.5,-0.25"),
    ("eval", ENP, "forward_dynamics", "--q", "-0.5,0.2,0.1", "--dq", "-0.1,-0.2,0.3", "--tau", "-1,-2,0.5"),
    ("ik", ENP, "--xyz", "-0.4,-0.1,1", "--near", "-0.5,-2,-1"),
    ("ik", PLANAR, "--xyz", "-0.3,-0.2,0", "--near", "-1,-1"),
    ("gains", ENP, "--controller", "pd", "--omega", "50", "--at", "-0.5,-0.2,-0.1"),
])
def test_every_vector_option_takes_a_negative_value_as_typed(capsys, args):
    """Each vector option (--q, --dq, --ddq, --tau, --xyz, --near, --at)
    gives the same output with ``--opt -v,...`` as with ``--opt=-v,...``."""
    joined: list[str] = []
    for index, word in enumerate(args):
        if index > 0 and args[index - 1].startswith("--") and word.startswith("-") and word[1:2].isdigit():
            joined[-1] = f"{args[index - 1]}={word}"
        else:
            joined.append(word)
    assert len(joined) < len(args)
    spaced = run(capsys, *args, "--json")
    equal = run(capsys, *joined, "--json")
    assert spaced[0] == 0, spaced
    assert spaced == equal


def test_excitation_bounds_take_a_negative_looking_value(capsys):
    """``--velocity -1`` is joined as ``--velocity=-1`` and then rejected as
    not positive (a clear message), not taken for an option."""
    assert_usage(capsys, ("excitation", ENP, "--velocity", "-1,1,1", "--acceleration", "2"),
                 "--velocity", "positive")


def test_version(capsys):
    from generator import __version__

    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0
    assert capsys.readouterr().out.strip() == f"robogen {__version__}"
