"""compile_and_link (generator/emit/toolchain.py): every source compiled to
its object at once, then linked; a failing source is a BuildFailed naming it,
and neither a binary nor the objects are left behind."""

from __future__ import annotations

import subprocess

import pytest

from generator.emit.toolchain import STRICT_FLAGS, BuildFailed, c_compiler, compile_and_link

pytestmark = pytest.mark.skipif(c_compiler() is None, reason="no C compiler")


def test_objects_compiled_apart_link_into_one_program(tmp_path):
    (tmp_path / "square.c").write_text("double square(double x);\ndouble square(double x) { return x * x; }\n")
    (tmp_path / "main.c").write_text('#include <stdio.h>\ndouble square(double x);\n'
                                     'int main(void) { printf("%g\\n", square(3.0)); return 0; }\n')
    binary = tmp_path / "out" / "program"
    compile_and_link(c_compiler(), [*STRICT_FLAGS, "-O2"], [tmp_path / "main.c", tmp_path / "square.c"], ["-lm"],
                     binary)
    assert subprocess.run([str(binary)], capture_output=True, text=True, check=True).stdout == "9\n"
    assert [p.name for p in binary.parent.iterdir()] == ["program"]  # no objects left


def test_a_failing_source_names_itself_and_leaves_nothing(tmp_path):
    (tmp_path / "good.c").write_text("int main(void) { return 0; }\n")
    (tmp_path / "bad.c").write_text("int broken(void) { return undeclared; }\n")
    binary = tmp_path / "out" / "program"
    with pytest.raises(BuildFailed, match="bad.c|undeclared"):
        compile_and_link(c_compiler(), [*STRICT_FLAGS], [tmp_path / "good.c", tmp_path / "bad.c"], [], binary)
    assert list(binary.parent.iterdir()) == []
