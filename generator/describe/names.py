"""Rules for names that end up in generated C code.

A name from a robot file (robot, joint, parameter) is pasted into C source,
so it must be a plain identifier that cannot change the meaning of the
code around it: no keywords, no names of ``<math.h>``, no names the
generator itself uses, nothing reserved to the implementation.
"""

from __future__ import annotations

import functools
import re
from pathlib import Path

from .shown import show

_IDENTIFIER = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
_ROBOT_NAME = re.compile(r"[a-z][a-z0-9_]*\Z")

#: The C99 keywords (ISO/IEC 9899:1999 6.4.1) and a few C++ ones, since the
#: generated headers may be included from C++.
C_KEYWORDS = frozenset(
    """auto break case char const continue default do double else enum extern
    float for goto if inline int long register restrict return short signed
    sizeof static struct switch typedef union unsigned void volatile while
    _Bool _Complex _Imaginary bool true false class namespace template this
    new delete operator private public protected virtual friend typename
    try catch throw asm""".split()
)

#: Names of <math.h> functions and macros, and of the standard library
#: identifiers a generated file may use.
C_LIBRARY = frozenset(
    """sin cos tan asin acos atan atan2 sinh cosh tanh exp log log10 pow sqrt
    fabs floor ceil fmod hypot cbrt fmin fmax copysign isnan isinf isfinite
    M_PI NAN INFINITY HUGE_VAL NULL main errno assert abs signbit round trunc
    printf malloc free memcpy memset size_t""".split()
)

#: Names the generator uses for its own symbols and kernel arguments.
GENERATED_NAMES = frozenset("q dq ddq tau p t out work status branch".split())
_STATE_SYMBOL = re.compile(r"(q|dq|ddq|tau)[0-9]+\Z")

#: The local names of a generated kernel body: CSE temporaries (``x0``) and
#: sines and cosines of joint angles and their combinations (``s1``,
#: ``c23``, ``s1m2``, ``c1_10``, ``s1_o1``; see ``generator.emit.trig``).
#: A kernel binds each parameter it uses to a local of the parameter's own
#: name (``const double Gr = p[ENP3DOF_P_GR];``), so no parameter may take
#: one of these forms. Forward dynamics names the entries of its L D L^T
#: factorisation ``fd_...`` (``fd_m1_0``, ``fd_d2``; see ``generator.emit.ldlt``).
_KERNEL_LOCAL = re.compile(r"[xsc]m?[0-9][0-9mo_]*\Z|fd_")

#: Object-like macros of <math.h> (C99 and the POSIX/GNU extensions): a
#: kernel local of such a name would be replaced by the preprocessor.
_MATH_MACRO = re.compile(r"(?:(?:M|FP|MATH)_[A-Za-z0-9_]*|HUGE|HUGE_VALF|HUGE_VALL|MAXFLOAT|math_errhandling)\Z")

MAX_LENGTH = 31


def identifier_problem(name: object) -> str | None:
    """Why ``name`` may not be used as a C identifier, or None if it may."""
    if not isinstance(name, str):
        return f"expected a name (text), got {type(name).__name__}"
    if not _IDENTIFIER.match(name):
        return (
            f"{show(name)} is not a valid identifier: use letters, digits and '_',"
            " starting with a letter"
        )
    if len(name) > MAX_LENGTH:
        return f"{show(name)} is longer than {MAX_LENGTH} characters"
    if name in C_KEYWORDS:
        return f"{show(name)} is a C/C++ keyword"
    if name in C_LIBRARY:
        return f"{show(name)} collides with a C library name"
    if name in GENERATED_NAMES or _STATE_SYMBOL.match(name):
        return f"{show(name)} is reserved for generated code (joint variables and kernel arguments)"
    if "__" in name:
        return f"{show(name)} contains '__', which C reserves for the implementation"
    return None


def parameter_name_problem(name: object, robot: str) -> str | None:
    """Why ``name`` may not name a parameter of robot ``robot``, or None.

    Beyond :func:`identifier_problem`: a parameter becomes a local constant
    of the kernels that use it, so it may not take the form of a kernel
    temporary, of a <math.h> macro, or of the robot's own prefixed symbols
    and macros (``<robot>_sign``, ``<ROBOT>_NQ``).
    """
    problem = identifier_problem(name)
    if problem is not None:
        return problem
    assert isinstance(name, str)
    if _KERNEL_LOCAL.match(name):
        return (f"{show(name)} has the form of a temporary of the generated kernels"
                " (x<digits>, s<digits>..., c<digits>..., fd_...)")
    if _MATH_MACRO.match(name):
        return f"{show(name)} collides with a <math.h> macro"
    if name.lower().startswith(f"{robot.lower()}_"):
        return f"{show(name)} starts with the robot's prefix {robot + '_'!r}, which generated symbols use"
    return None


def robot_name_problem(name: object) -> str | None:
    """Why ``name`` may not be a robot name (C prefix and folder name)."""
    problem = identifier_problem(name)
    if problem is not None:
        return problem
    if not isinstance(name, str) or not _ROBOT_NAME.match(name):
        return f"{show(name)}: a robot name is lower case: letters, digits and '_'"
    if len(name) > 20:
        return f"{show(name)}: a robot name is at most 20 characters (it prefixes C symbols)"
    return prefix_problem(name)


# ------------------------------------------------------------- the C prefix

_ROOT = Path(__file__).resolve().parents[2]

#: The hand-written C the generated files are compiled with, and the
#: templates they are rendered from: every identifier of their fixed text
#: (comments, string literals and Jinja tags removed) is used next to the
#: robot's own symbols in one translation unit.
SHIM_SOURCES = ("sfunctions/*.c", "sfunctions/*.h", "templates/common/*.h", "templates/**/*.jinja")

#: Prefixes of <math.h> macros (``M_PI``, ``FP_NAN``, ``MATH_ERRNO``): a
#: robot's capitalised prefix may not open one of these namespaces.
_MATH_NAMESPACES = ("m", "fp", "math")

_C_NOISE = re.compile(r'#[ \t]*include[ \t]*[<"][^>"\n]*[>"]'  # header names
                      r'|/\*.*?\*/|//[^\n]*'  # comments
                      r'|"(?:[^"\\\n]|\\.)*"|\'(?:[^\'\\\n]|\\.)*\'', re.S)  # literals
_JINJA = re.compile(r"\{#.*?#\}|\{%.*?%\}|\{\{.*?\}\}", re.S)
_C_IDENTIFIER = re.compile(r"(?<![\w@])[A-Za-z][A-Za-z0-9_]*")


def c_identifiers(code: str) -> set[str]:
    """The identifiers of C source text outside comments and literals;
    in a Jinja template, a name pasted from a tag (``sfun_{{ P }}_pd``)
    counts only up to the tag (``sfun_``)."""
    code = _JINJA.sub("@", code)
    return set(_C_IDENTIFIER.findall(_C_NOISE.sub(" ", code)))


@functools.lru_cache(maxsize=1)
def shim_identifiers() -> frozenset[str]:
    """Every identifier of :data:`SHIM_SOURCES`: the names the harness, the
    Simulink shim, the numeric header and the templates use beside a robot's
    own symbols (the standard library's among them)."""
    found: set[str] = set()
    for pattern in SHIM_SOURCES:
        for path in sorted(_ROOT.glob(pattern)):
            found |= c_identifiers(path.read_text(encoding="utf-8"))
    if not found:
        raise RuntimeError(f"no C sources found under {_ROOT} ({', '.join(SHIM_SOURCES)})")
    return frozenset(found)


def prefix_problem(prefix: str) -> str | None:
    """Why ``prefix`` may not prefix a robot's C symbols, or None.

    A robot ``r`` owns the identifiers ``r_*`` and ``R_*`` (``r_position``,
    ``R_NQ``) and its file names. So ``r`` itself, and every ``r_``/``R_``
    namespace, must be free of the identifiers of :func:`shim_identifiers`,
    of :data:`C_KEYWORDS` and :data:`C_LIBRARY`, and of the <math.h> macro
    namespaces. (``h`` fails: the harness binding defines ``H_NQ`` as the
    robot's ``<ROBOT>_NQ``.)
    """
    low = prefix.lower()
    if low in _MATH_NAMESPACES:
        return f"{prefix!r}: {prefix.upper()}_* is the namespace of <math.h> macros"
    taken = shim_identifiers() | C_KEYWORDS | C_LIBRARY
    clashes = sorted(x for x in taken if x.lower() == low or x.lower().startswith(low + "_"))
    if clashes:
        shown = ", ".join(clashes[:3]) + (", ..." if len(clashes) > 3 else "")
        return (f"{prefix!r} collides with identifiers of the harness, the S-function shim or the C library"
                f" ({shown}): the robot's symbols are {low}_* and {prefix.upper()}_*")
    return None


# ---------------------------------------------------------------- free text

#: Longest free text (title, notes, a reference, a unit or doc), in characters.
MAX_TEXT = 1000

_TEXT_RULE = 'free text must be printable ASCII without \\, ", ??, /* or */'
_NOT_PRINTABLE = re.compile(r"[^ -~]")


def text_problem(text: str) -> str | None:
    """Why ``text`` may not be free text of a robot or scenario file, or None.

    Free text reaches generated C inside comments (see
    :func:`generator.emit.ctext.c_text`), so it is one line of printable
    ASCII (space to ``~``), at most :data:`MAX_TEXT` characters, without a
    backslash (line continuation), a double quote (it could end a string
    literal), ``??`` (trigraphs), ``/*`` or ``*/``.
    """
    bad = _NOT_PRINTABLE.search(text)
    if bad is not None:
        ch = bad.group()
        what = {"\n": "a line break", "\r": "a carriage return", "\t": "a tab", "\0": "a NUL byte"}.get(
            ch, f"the character U+{ord(ch):04X}")
        return f"contains {what} at position {bad.start()}; {_TEXT_RULE}"
    for needle, what in (("\\", "a backslash"), ('"', "a double quote"), ("??", "'??' (a trigraph start)"),
                         ("/*", "'/*'"), ("*/", "'*/'")):
        if needle in text:
            return f"contains {what}; {_TEXT_RULE}"
    if len(text) > MAX_TEXT:
        return f"is {len(text)} characters long, more than {MAX_TEXT}"
    return None


def free_text(text: str) -> str:
    """``text`` made to follow :func:`text_problem`'s rule: every other
    character (and a backslash or double quote) becomes ``_``, ``??``,
    ``/*`` and ``*/`` are split by ``_``, and it is cut to :data:`MAX_TEXT`.
    Text that follows the rule is returned unchanged."""
    text = "".join(ch if " " <= ch <= "~" and ch not in '\\"' else "_" for ch in text)
    for pattern, replacement in (("??", "?_?"), ("/*", "/_*"), ("*/", "*_/")):
        while pattern in text:
            text = text.replace(pattern, replacement)
    return text[:MAX_TEXT]  # a cut cannot make a pattern: none is left to cut into
