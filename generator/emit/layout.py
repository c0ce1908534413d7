"""Line layout of rendered C: lines past :data:`~.printer.LINE_WIDTH` columns
broken between arguments.

The templates write a prototype, a call or an ``if`` condition on one line
whatever the robot's prefix makes of its length (``int
enp3dof_fixed_forward_dynamics(const double q[ENP3DOF_FIXED_NQ], ...`` is
over 200 columns). :func:`wrap_c_lines` breaks such a line at the commas of
its last parenthesised group that reaches the end of the line (or, without
commas there, before its ``||`` and ``&&``), each continuation aligned under
the first argument, filling lines greedily. Only whitespace changes, and
only between tokens: lines of the preprocessor, lines with a comment or a
string or character literal, and lines no break would shorten are left as
they are.
"""

from __future__ import annotations

from .printer import LINE_WIDTH

_OPEN, _CLOSE = "([", ")]"  # braces may open a block at the end of a line: not counted


def _outer_group(line: str) -> tuple[int, int] | None:
    """(open, close): the indices of the parentheses of the last group that
    opens at depth 0 and closes at depth 0, or None when brackets are unbalanced."""
    depth, start, found = 0, -1, None
    for k, ch in enumerate(line):
        if ch in _OPEN:
            if depth == 0 and ch == "(":
                start = k
            depth += 1
        elif ch in _CLOSE:
            depth -= 1
            if depth < 0:
                return None
            if depth == 0 and ch == ")" and start >= 0:
                found = (start, k)
    return found if depth == 0 else None


def _split_top_level(inner: str, separators: tuple[str, ...]) -> list[str]:
    """``inner`` cut after each separator at bracket depth 0 (the separator kept
    with the piece before it; a ``||``/``&&`` begins the next piece instead)."""
    pieces, depth, start, k = [], 0, 0, 0
    while k < len(inner):
        ch = inner[k]
        if ch in _OPEN:
            depth += 1
        elif ch in _CLOSE:
            depth -= 1
        elif depth == 0:
            for sep in separators:
                if inner.startswith(sep, k):
                    if sep == ",":
                        pieces.append(inner[start:k + 1])
                        start = k + 1
                    else:
                        pieces.append(inner[start:k])
                        start = k
                    k += len(sep) - 1
                    break
        k += 1
    pieces.append(inner[start:])
    return [p.strip() for p in pieces if p.strip()]


def _fill(head: str, pieces: list[str], tail: str, width: int) -> list[str]:
    """``head`` + pieces joined by spaces + ``tail``, broken greedily so that each
    line stays within ``width`` where a piece allows; continuations under ``head``'s end."""
    indent = " " * len(head)
    lines = [head]
    for k, piece in enumerate(pieces):
        text = piece + (tail if k + 1 == len(pieces) else "")
        joined = lines[-1] + ("" if lines[-1] in (head, indent) else " ") + text
        if len(joined) > width and lines[-1] not in (head, indent):
            lines.append(indent + text)
        else:
            lines[-1] = joined
    return lines


def _split_code(line: str, width: int) -> list[str] | None:
    """The broken lines of a code line without comments or literals, or None."""
    head = tail = ""
    pieces: list[str] = []
    body = line.rstrip()
    if body.endswith("};") and " = { " in body:  # an initialiser list
        start = body.index(" = { ") + 5
        head, inner, tail = body[:start], body[start:-2].rstrip(), " };"
        pieces = _split_top_level(inner, (",",))
    elif body.endswith(";") and "," in body and not any(m in body for m in "=(){}"):
        # a declaration of several names: continuations under the first one
        start = body.rfind(" ", 0, body.index(",")) + 1
        head, inner, tail = body[:start], body[start:-1], ";"
        pieces = _split_top_level(inner, (",",))
    else:
        group = _outer_group(body)
        if group is not None:
            start, end = group
            head, inner, tail = body[:start + 1], body[start + 1:end], body[end:]
            pieces = _split_top_level(inner, (",",))
            if len(pieces) < 2:
                pieces = _split_top_level(inner, ("||", "&&"))
    if len(pieces) < 2 or len(head) > 2 * width // 3 or not head.strip():
        return None
    lines = _fill(head, pieces, tail, width)
    return lines if max(len(x) for x in lines) < len(body) else None


def wrap_line(line: str, width: int = LINE_WIDTH) -> list[str]:
    """``line`` as one or more lines within ``width`` columns where it can be
    broken (module doc); a comment that ends a long code line goes on its own
    line above it."""
    stripped = line.lstrip()
    if len(line) <= width or stripped.startswith(("#", "*", "/*", "//")) or line.endswith("\\"):
        return [line]
    if any(m in line for m in ('"', "'", "//")):
        return [line]
    comment = ""
    if "/*" in line:
        start = line.index("/*")
        if line.count("/*") != 1 or line.count("*/") != 1 or not line.rstrip().endswith("*/"):
            return [line]
        line, comment = line[:start].rstrip(), line[start:].strip()
    indent = line[:len(line) - len(line.lstrip())]
    code = _split_code(line, width) if len(line) > width else None
    lines = code if code is not None else [line]
    return ([indent + comment] if comment else []) + lines


def wrap_c_lines(text: str, width: int = LINE_WIDTH) -> str:
    """Every line of the C text ``text`` through :func:`wrap_line` (the
    continuation lines of a macro as they are)."""
    out: list[str] = []
    continued = False
    for line in text.split("\n"):
        out.extend([line] if continued else wrap_line(line, width))
        continued = line.endswith("\\")
    return "\n".join(out)
