"""Run every ``benchmarks/bench_*.py`` and print time and ratio to baseline (``make bench``).

All benchmarks are measured in one run, on one machine, so the ratios compare
like with like.  A benchmark file may be written in either of two ways.

Plain functions (preferred)
    Functions named ``bench_<name>()`` taking no argument, timed in file order.
    Optional module attributes:

    * ``BASELINES = {"bench_ode": "bench_difference"}`` — the benchmark each one
      is compared with (default: the first function of the file);
    * ``REPEAT = 1`` — time each call once (for slow benchmarks such as the book
      build); otherwise a call is repeated until about a second has passed and
      the best time is kept;
    * ``SLOW = True`` — skipped by ``--quick``;
    * ``setup_module()`` / ``teardown_module()`` — run before / after the file.

pytest-benchmark tests
    ``test_<name>(benchmark)`` functions are run through pytest-benchmark; the
    first test of each ``group`` (``@pytest.mark.benchmark(group=...)``) is the
    baseline of that group.

A file with neither is run as a script (``python bench_x.py``): its wall time
is listed and its own printed lines (which carry its ratios) are shown below
the table.

Usage::

    python benchmarks/run.py [--quick] [-k SUBSTRING] [--json FILE]
                             [--format table|csv|json|markdown]
"""

from __future__ import annotations

import argparse
import importlib.util
import inspect
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
import traceback
from dataclasses import asdict, dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent


@dataclass
class Result:
    """One timed benchmark."""

    file: str
    name: str
    seconds: float
    calls: int
    baseline: str
    ratio: float
    error: str = ""
    output: str = ""


def machine() -> dict[str, str]:
    """What the numbers were measured on."""
    cpu = platform.processor() or ""
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    mem = ""
    try:
        kb = int(Path("/proc/meminfo").read_text().split()[1])
        mem = f"{kb / 1024**2:.0f} GiB"
    except (OSError, ValueError, IndexError):
        pass
    import numpy
    import scipy

    return {
        "cpu": cpu,
        "cores": str(os.cpu_count()),
        "memory": mem,
        "os": f"{platform.system()} {platform.release()}",
        "python": platform.python_version(),
        "numpy": numpy.__version__,
        "scipy": scipy.__version__,
    }


def _time(fn, repeat: int | None) -> tuple[float, int]:
    """Best time of one call, s, and how many calls were made."""
    t0 = time.perf_counter()
    fn()
    first = time.perf_counter() - t0
    if repeat == 1 or first > 1.0:
        return first, 1
    n = repeat or max(3, min(200, int(1.0 / max(first, 1e-6))))
    best = first
    for _ in range(n - 1):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best, n


def _load(path: Path):
    spec = importlib.util.spec_from_file_location(f"benchmarks.{path.stem}", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    sys.path.insert(0, str(path.parent))
    try:
        spec.loader.exec_module(module)
    finally:
        sys.path.remove(str(path.parent))
    return module


def run_plain(path: Path, module, pattern: str) -> list[Result]:
    """Time the ``bench_*`` functions of one file."""
    funcs = [(n, f) for n, f in inspect.getmembers(module, inspect.isfunction)
             if n.startswith("bench_") and f.__module__ == module.__name__]
    funcs.sort(key=lambda nf: inspect.getsourcelines(nf[1])[1])
    funcs = [(n, f) for n, f in funcs if pattern in f"{path.stem}::{n}"]
    if not funcs:
        return []
    baselines = dict(getattr(module, "BASELINES", {}))
    repeat = getattr(module, "REPEAT", None)
    if hasattr(module, "setup_module"):
        module.setup_module()
    times: dict[str, Result] = {}
    try:
        for name, fn in funcs:
            try:
                seconds, calls = _time(fn, repeat)
                err = ""
            except Exception as exc:  # report and go on with the other benchmarks
                seconds, calls, err = float("nan"), 0, f"{type(exc).__name__}: {exc}"
                traceback.print_exc(file=sys.stderr)
            base = baselines.get(name, funcs[0][0])
            times[name] = Result(path.name, name, seconds, calls, base, float("nan"), err)
    finally:
        if hasattr(module, "teardown_module"):
            module.teardown_module()
    for r in times.values():
        base = times.get(r.baseline)
        if base is not None and base.seconds > 0:
            r.ratio = r.seconds / base.seconds
    return list(times.values())


def run_pytest_benchmark(path: Path, pattern: str) -> list[Result]:
    """Run one file's pytest-benchmark tests and read their mean times."""
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "bench.json"
        cmd = [sys.executable, "-m", "pytest", str(path), "-q", "-p", "no:cacheprovider",
               "--benchmark-only", f"--benchmark-json={report}", "--benchmark-disable-gc"]
        if pattern:
            cmd += ["-k", pattern]
        proc = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT)
        if not report.is_file() and proc.returncode == 5:  # nothing selected by -k
            return []
        if not report.is_file():
            return [Result(path.name, "(pytest)", float("nan"), 0, "", float("nan"),
                           proc.stdout[-500:] + proc.stderr[-500:])]
        data = json.loads(report.read_text())
    out: list[Result] = []
    first: dict[str, Result] = {}
    for b in data["benchmarks"]:
        group = b.get("group") or ""
        r = Result(path.name, b["name"], b["stats"]["min"], b["stats"]["rounds"], "", float("nan"))
        base = first.setdefault(group, r)
        r.baseline = base.name
        r.ratio = r.seconds / base.seconds if base.seconds > 0 else float("nan")
        out.append(r)
    return out


def run_script(path: Path, pattern: str, timeout_s: float = 1800.0) -> list[Result]:
    """Run a benchmark file as a script; its printed lines are its report."""
    if pattern and pattern not in path.stem:
        return []
    env = dict(os.environ, PYTHONPATH=str(ROOT), MPLBACKEND="Agg")
    t0 = time.perf_counter()
    try:
        proc = subprocess.run([sys.executable, str(path)], capture_output=True, text=True,
                              cwd=ROOT, env=env, timeout=timeout_s)
        err = "" if proc.returncode == 0 else f"exit {proc.returncode}: {proc.stderr[-400:]}"
        output = proc.stdout.rstrip()
    except subprocess.TimeoutExpired:
        err, output = f"timed out after {timeout_s:g} s", ""
    seconds = time.perf_counter() - t0
    return [Result(path.name, "(script)", seconds, 1, "(script)", float("nan"), err, output)]


def run_all(quick: bool = False, pattern: str = "") -> list[Result]:
    """Every benchmark file, in name order."""
    results: list[Result] = []
    for path in sorted(HERE.glob("bench_*.py")):
        module = _load(path)
        if quick and getattr(module, "SLOW", False):
            print(f"skipping {path.name} (--quick)", file=sys.stderr)
            continue
        if any(n.startswith("bench_") for n in dir(module)):
            results += run_plain(path, module, pattern)
        elif any(n.startswith("test_") for n in dir(module)):
            results += run_pytest_benchmark(path, pattern)
        else:
            results += run_script(path, pattern)
        print(f"done {path.name}", file=sys.stderr)
    return results


def _fmt_time(s: float) -> str:
    if s != s:  # NaN
        return "failed"
    if s >= 1:
        return f"{s:.2f} s"
    if s >= 1e-3:
        return f"{s * 1e3:.2f} ms"
    return f"{s * 1e6:.1f} µs"


def table(results: list[Result]) -> str:
    """The results as aligned text."""
    rows = [("file", "benchmark", "time", "calls", "baseline", "ratio")]
    for r in results:
        ratio = "" if r.ratio != r.ratio else f"{r.ratio:.3g}×"
        rows.append((r.file, r.name, _fmt_time(r.seconds), str(r.calls),
                     "" if r.name == "(script)" else
                     r.baseline if r.baseline != r.name else "(baseline)", ratio))
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    lines = ["  ".join(c.rjust(w) if i in (2, 3, 5) else c.ljust(w)
                       for i, (c, w) in enumerate(zip(row, widths))).rstrip() for row in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    errors = [f"  {r.file}::{r.name}: {r.error}" for r in results if r.error]
    outputs = []
    for r in results:
        if r.output:
            outputs += ["", f"{r.file} (its own report):"] + ["  " + x for x in r.output.splitlines()]
    return "\n".join(lines + outputs + (["", "errors:"] + errors if errors else []))


def markdown(results: list[Result]) -> str:
    """The results as a Markdown table (scripts' own reports as indented lines below)."""
    lines = ["| file | benchmark | time | baseline | ratio |", "|---|---|---:|---|---:|"]
    for r in results:
        if r.name == "(script)":
            continue
        ratio = "" if r.ratio != r.ratio or r.baseline == r.name else f"{r.ratio:.3g}×"
        base = "" if r.baseline == r.name else f"`{r.baseline}`"
        lines.append(f"| {r.file} | `{r.name}` | {_fmt_time(r.seconds)} | {base} | {ratio} |")
    for r in results:
        if r.output:
            lines += ["", f"`{r.file}` reports:", "", "```text", r.output, "```"]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Run the benchmarks and print the table; exit 1 if one failed."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="skip files marked SLOW")
    parser.add_argument("-k", dest="pattern", default="", help="only benchmarks whose "
                        "'file::name' contains this")
    parser.add_argument("--json", type=Path, help="also write the results and machine here")
    parser.add_argument("--format", choices=("table", "csv", "json", "markdown"), default="table")
    args = parser.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    info = machine()
    results = run_all(args.quick, args.pattern)
    payload = {"machine": info, "results": [asdict(r) for r in results]}
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(payload, indent=2))
    if args.format == "json":
        print(json.dumps(payload, indent=2))
    elif args.format == "markdown":
        print(markdown(results))
    elif args.format == "csv":
        print("file,benchmark,seconds,calls,baseline,ratio")
        for r in results:
            print(f"{r.file},{r.name},{r.seconds:.6g},{r.calls},{r.baseline},{r.ratio:.6g}")
    else:
        print("machine: " + ", ".join(f"{k} {v}" for k, v in info.items()))
        print(table(results) if results else "no benchmarks found")
    return 1 if any(r.error for r in results) or not results else 0


if __name__ == "__main__":
    sys.exit(main())
