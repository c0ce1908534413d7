"""Peer 3: SymForce.

The recursions of ``spatial.py`` (form ``spatial``) or ``linkframe.py``
(form ``3d``) are traced with SymForce symbols (the
SymEngine backend) and generated to C++ headers with SymForce's
``Codegen`` and ``CppConfig`` (its CSE; no epsilon, no autoformat); a
wrapper ``.cc`` exposes the uniform ABI with ``extern "C"``. The generated
headers need only Eigen (``<Eigen/Core>``), taken from cmeel-eigen.

Generation runs in a subprocess (``python -m benchmarks.peers.symforce_peer
CHAIN.json TAG OUT_DIR FORM``) of whichever interpreter has SymForce: this one
if it can import ``symforce``, else ``.venv-symforce/bin/python`` beside
the repository (for the case where SymForce would change pinned packages).
The chain travels as JSON, so the subprocess needs neither NumPy nor
Pinocchio. The outputs are written through ``Eigen::Map`` arguments
(``use_maps_for_outputs``) straight into the caller's arrays.
"""

from __future__ import annotations

import importlib.util
import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

if __package__ in (None, ""):  # run as a script: make the package importable
    sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
    __package__ = "benchmarks.peers"

from . import linkframe, spatial  # noqa: E402
from .variant import FUNCTIONS, PeerVariant  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SEPARATE_VENV = ROOT / ".venv-symforce"
CXX_FLAGS = ("-O3", "-DNDEBUG", "-std=c++17")
_OUTPUT = {"rnea": "tau", "crba": "M", "aba": "ddq"}
_THIRD = {"rnea": "ddq", "aba": "tau"}


def symforce_python() -> str | None:
    """An interpreter that can import symforce, or None."""
    if importlib.util.find_spec("symforce") is not None:
        return sys.executable
    candidate = SEPARATE_VENV / "bin" / "python"
    if candidate.exists():
        probe = subprocess.run([str(candidate), "-c", "import symforce"], capture_output=True)
        if probe.returncode == 0:
            return str(candidate)
    return None


# ------------------------------------------------- in the SymForce interpreter


def generate(chain: spatial.Chain, tag: str, out_dir: Path, form: str = "spatial") -> dict:
    """Trace and generate ``<tag>_{rnea,crba,aba}.h``; returns timings and op counts."""
    import symforce

    symforce.set_symbolic_api("symengine")
    import symforce.symbolic as sf
    from symforce.codegen import Codegen, CppConfig
    from symforce.codegen.codegen_config import RenderTemplateConfig, ZeroEpsilonBehavior
    from symforce.values import Values

    backend = spatial.Backend("symforce", sf.sin, sf.cos)
    config = CppConfig(render_template_config=RenderTemplateConfig(autoformat=False),
                       zero_epsilon_behavior=ZeroEpsilonBehavior.ALLOW,
                       use_maps_for_outputs=True)
    n = chain.nv
    q = sf.Matrix(n, 1).symbolic("q")
    dq = sf.Matrix(n, 1).symbolic("dq")
    info: dict = {"symforce": symforce.__version__, "functions": {}}
    out_dir.mkdir(parents=True, exist_ok=True)
    for function in FUNCTIONS:
        start = time.perf_counter()
        if function == "crba":
            inputs = Values(q=q)
            result = sf.Matrix(linkframe.algorithm(form, function)(chain, backend, list(q)))
        else:
            third = sf.Matrix(n, 1).symbolic(_THIRD[function])
            inputs = Values(q=q, dq=dq, **{_THIRD[function]: third})
            algo = linkframe.algorithm(form, function)
            result = sf.Matrix(algo(chain, backend, list(q), list(dq), list(third)))
        traced = time.perf_counter()
        codegen = Codegen(inputs=inputs, outputs=Values(**{_OUTPUT[function]: result}),
                          config=config, name=function)
        paths = codegen.generate_function(output_dir=out_dir, namespace=tag,
                                          generated_file_name=f"{tag}_{function}_gen",
                                          skip_directory_nesting=True)
        done = time.perf_counter()
        header = paths.generated_files[0]
        text = header.read_text()
        ops = next((int(line.split(":")[1]) for line in text.splitlines()
                    if "Total ops:" in line), -1)
        match = re.search(r"template <typename Scalar>\s*(?:__attribute__\(\(noinline\)\)\s*)?"
                          r"[\w:<>, ]+?\s(\w+)\(", text)
        if match is None:
            raise RuntimeError(f"no function declaration found in {header}")
        info["functions"][function] = {
            "header": header.name, "function": f"{tag}::{match.group(1)}", "trace_s": traced - start, "codegen_s": done - traced,
            "ops": ops, "includes": [line for line in text.splitlines() if line.startswith("#include")],
        }
    return info


def _main(argv: list[str]) -> int:
    chain_json, tag, out_dir, form = argv
    info = generate(spatial.chain_from_json(Path(chain_json).read_text()), tag, Path(out_dir), form)
    print(json.dumps(info))
    return 0


# ------------------------------------------------- in the benchmark interpreter


def _wrapper(tag: str, n: int, headers: dict[str, str], names: dict[str, str]) -> str:
    includes = "".join(f'#include "{headers[f]}"\n' for f in FUNCTIONS)
    fn = {f: f"{names[f]}<double>" for f in FUNCTIONS}
    return f"""// SymForce peer {tag}: generated by benchmarks/peers/symforce_peer.py.
#include <Eigen/Core>
{includes}
namespace {{
constexpr int NV = {n};
using Vec = Eigen::Matrix<double, NV, 1>;
using Mat = Eigen::Matrix<double, NV, NV>;
}}  // namespace

extern "C" {{

void {tag}_rnea(const double *q, const double *dq, const double *ddq, double *tau) {{
  Eigen::Map<Vec> out(tau);
  {fn['rnea']}(Eigen::Map<const Vec>(q), Eigen::Map<const Vec>(dq), Eigen::Map<const Vec>(ddq), out);
}}

void {tag}_crba(const double *q, double *M) {{
  Eigen::Map<Mat> out(M);  // column-major, like Eigen
  {fn['crba']}(Eigen::Map<const Vec>(q), out);
}}

void {tag}_aba(const double *q, const double *dq, const double *tau, double *ddq) {{
  Eigen::Map<Vec> out(ddq);
  {fn['aba']}(Eigen::Map<const Vec>(q), Eigen::Map<const Vec>(dq), Eigen::Map<const Vec>(tau), out);
}}

}}  // extern "C"
"""


def peer_name(form: str) -> str:
    """The benchmark's name of the peer in ``form``: 'symforce' or 'symforce_3d'."""
    return "symforce" if form == "spatial" else f"symforce_{form}"


def build(chain: spatial.Chain, robot: str, out_dir: Path,
          eigen_include: Path | None, form: str = "spatial") -> PeerVariant:
    """Generate the SymForce headers and wrapper under ``out_dir``."""
    tag = f"{peer_name(form).replace('_', '')}_{robot}"

    def unavailable(reason: str) -> PeerVariant:
        return PeerVariant(tag=tag, peer=peer_name(form), robot=robot, nv=chain.nv, language="c++",
                           sources=(), available=False, reason=reason)

    python = symforce_python()
    if python is None:
        return unavailable("symforce is not importable here nor in .venv-symforce")
    if eigen_include is None:
        return unavailable("no Eigen headers (pip install cmeel-eigen)")
    out_dir.mkdir(parents=True, exist_ok=True)
    chain_file = out_dir / f"{tag}_chain.json"
    chain_file.write_text(spatial.chain_to_json(chain))
    start = time.perf_counter()
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    result = subprocess.run([python, "-m", "benchmarks.peers.symforce_peer", str(chain_file), tag,
                             str(out_dir), form], capture_output=True, text=True, cwd=ROOT, env=env)
    seconds = time.perf_counter() - start
    if result.returncode != 0:
        return unavailable(f"generation failed ({python}):\n{result.stderr[-3000:]}")
    info = json.loads(result.stdout.strip().splitlines()[-1])
    for function, details in info["functions"].items():
        extra = [inc for inc in details["includes"] if "Eigen/Core" not in inc]
        if extra:
            return unavailable(f"{function}: generated code needs {extra}")
    headers = {f: info["functions"][f]["header"] for f in FUNCTIONS}
    wrapper = out_dir / f"{tag}.cc"
    names = {f: info["functions"][f]["function"] for f in FUNCTIONS}
    wrapper.write_text(_wrapper(tag, chain.nv, headers, names))
    stats: list[tuple[str, int]] = []
    for f in FUNCTIONS:
        details = info["functions"][f]
        stats.append((f"{f}_ops", details["ops"]))
        stats.append((f"{f}_codegen_ms", round(1000 * (details["trace_s"] + details["codegen_s"]))))
    return PeerVariant(
        tag=tag, peer=peer_name(form), robot=robot, nv=chain.nv, language="c++", sources=(wrapper,),
        include_dirs=(out_dir, eigen_include), compile_flags=CXX_FLAGS,
        generation_seconds=seconds, stats=tuple(stats),
        notes=f"symforce {info['symforce']} run by {python}; "
              + ", ".join(f"{fn}: {linkframe.FORM_LABELS[form][fn]}" for fn in FUNCTIONS))


if __name__ == "__main__":
    sys.exit(_main(sys.argv[1:]))
