"""Run the Python and MuJoCo pages of the documentation (``PAGES``) as a new
user would: in a fresh virtual environment where only pip installs anything,
with nothing else on PATH — no Rust toolchain, no ``mcone`` from ``target/``.

Page by page, in the order of ``PAGES``, every command of their ``sh`` blocks
runs in order from the repository root, and the lines right under a command
that start with ``# `` are output it must print (in order, runs of spaces
collapsed), as ``tests/readme.rs`` checks the other pages; each ``python``
block runs as a script. ``tests/readme.rs`` checks that ``PAGES`` is its
``PYTHON_PAGES`` and that no other page shows a Python block. The one liberty
taken: ``pip install './python[…]'`` installs the wheel given with
``--wheel`` (the file ``maturin build --release`` wrote) with the same extras,
so CI builds the package once; the source install is CI's other step.

    python python/tests/run_readme.py --wheel target/wheels/motioncone-….whl

Exit 0 when every command succeeded and printed what its page promises.
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tempfile
import venv
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PIP_SOURCE = re.compile(r"""pip install (['"]?)\./python(\[[^\]'"]*\])?\1""")
HEADING = re.compile(r"^(#{1,6}) (.*)$")

# The pages run, in order: a file, or one section of it (``file#Heading``: the
# text under that heading, of any level, up to the next heading of the same
# level or higher). tests/readme.rs holds the same list as PYTHON_PAGES.
PAGES = (
    "README.md#Python",
    "docs/python.md",
    "docs/mujoco.md",
    "docs/closed-loop.md",
)


def section(text: str, heading: str) -> str:
    """The text under the heading titled ``heading`` up to the next heading of
    its level or higher (fenced blocks are not searched for headings)."""
    lines, level, out, fenced = text.splitlines(), None, [], False
    for line in lines:
        if line.startswith("```"):
            fenced = not fenced
        m = None if fenced else HEADING.match(line)
        if level is None:
            if m and m.group(2).strip() == heading:
                level = len(m.group(1))
            continue
        if m and len(m.group(1)) <= level:
            break
        out.append(line)
    if level is None:
        raise ValueError(f"no heading {heading!r}")
    return "\n".join(out)


def page_text(page: str) -> str:
    """The text ``PAGES`` names by ``page``: a whole file or one section."""
    file, _, heading = page.partition("#")
    text = (ROOT / file).read_text(encoding="utf-8")
    return section(text, heading) if heading else text


def blocks(text: str) -> list[tuple[str, int, str]]:
    """The fenced blocks of ``text``: (language, first line, body)."""
    out, lang, body, first = [], None, [], 0
    for i, line in enumerate(text.splitlines()):
        if line.startswith("```"):
            if lang is None:
                lang, body, first = line[3:].strip(), [], i + 2
            else:
                out.append((lang, first, "\n".join(body)))
                lang = None
        elif lang is not None:
            body.append(line)
    return out


def commands(body: str) -> list[tuple[str, list[str]]]:
    """A ``sh`` block's commands, each with the output lines it promises."""
    out: list[tuple[str, list[str]]] = []
    pending, after = "", False
    for raw in body.splitlines():
        line = raw.rstrip()
        if line.lstrip().startswith("#"):
            if after:
                out[-1][1].append(" ".join(line.lstrip()[1:].split()))
            continue
        if not line.strip():
            after = False
            continue
        pending += line.strip()
        if pending.endswith("\\"):
            pending = pending[:-1].rstrip() + " "
            continue
        out.append((pending, []))
        pending, after = "", True
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--wheel", type=Path, help="the wheel pip installs for ./python (required unless --list)")
    ap.add_argument("--venv", type=Path, help="where to make the environment (default: a temporary folder)")
    ap.add_argument("--list", action="store_true", help="print what would run, page by page, and exit")
    args = ap.parse_args()
    if args.list:
        for page in PAGES:
            for lang, first, body in blocks(page_text(page)):
                if lang == "sh":
                    for command, expect in commands(body):
                        print(f"{page}: $ {command}" + "".join(f"\n{page}:   # {e}" for e in expect))
                elif lang == "python":
                    print(f"{page}: python block at line {first} of the page's text ({len(body.splitlines())} lines)")
        return 0
    if args.wheel is None:
        ap.error("--wheel is required")
    wheel = args.wheel.resolve()
    if not wheel.is_file():
        print(f"run_readme: --wheel: {wheel}: no such file", file=sys.stderr)
        return 2
    env_dir = args.venv or Path(tempfile.mkdtemp(prefix="motioncone-readme-venv-"))
    venv.EnvBuilder(with_pip=True, clear=True).create(env_dir)
    env = {
        "PATH": f"{env_dir / 'bin'}:/usr/bin:/bin",
        "VIRTUAL_ENV": str(env_dir),
        "HOME": os.environ.get("HOME", "/tmp"),
        "LANG": "C.UTF-8",
        # Matplotlib draws to files only.
        "MPLBACKEND": "Agg",
        "PIP_DISABLE_PIP_VERSION_CHECK": "1",
    }
    for k in ("PIP_CERT", "PIP_INDEX_URL", "PIP_FIND_LINKS", "SSL_CERT_FILE", "REQUESTS_CA_BUNDLE", "PIP_DEFAULT_TIMEOUT"):
        if k in os.environ:
            env[k] = os.environ[k]
    ran = 0
    for page in PAGES:
        ran_here = 0
        for lang, first, body in blocks(page_text(page)):
            where = f"{page}, block at line {first} of the page's text"
            if lang == "sh":
                for command, expect in commands(body):
                    run = PIP_SOURCE.sub(lambda m: f"pip install '{wheel}{m.group(2) or ''}'", command)
                    print(f"$ {run}", flush=True)
                    p = subprocess.run(["bash", "-c", run], cwd=ROOT, env=env, capture_output=True, text=True)
                    if p.returncode != 0:
                        print(f"{where}: `{command}` exited {p.returncode}:\n{p.stdout}\n{p.stderr}", file=sys.stderr)
                        return 1
                    lines = [" ".join(line.split()) for line in p.stdout.splitlines()]
                    at = 0
                    for want in expect:
                        try:
                            at = lines.index(want, at) + 1
                        except ValueError:
                            print(f"{where}: `{command}` should print\n  {want}\nbut printed:\n{p.stdout}", file=sys.stderr)
                            return 1
                    ran_here += 1
            elif lang == "python":
                print(f"$ python <<{page}, block at line {first}>>", flush=True)
                with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as f:
                    f.write(body)
                p = subprocess.run(
                    [str(env_dir / "bin" / "python"), f.name], cwd=ROOT, env=env, capture_output=True, text=True
                )
                if p.returncode != 0:
                    print(f"{where}: the Python block failed:\n{p.stdout}\n{p.stderr}", file=sys.stderr)
                    return 1
                ran_here += 1
        if ran_here == 0:
            print(f"run_readme: {page} holds no sh or python block", file=sys.stderr)
            return 1
        ran += ran_here
    print(f"run_readme: {ran} commands and blocks of {', '.join(PAGES)} ran in {env_dir}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
