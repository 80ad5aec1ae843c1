"""``tbal rerun`` outputs a user can trust: exclusive, atomic, and clean when a run fails or stops.

Each test executes a two-cell notebook written under ``tmp_path`` (its kernel starts in about
a second), so the chapters of the book are not run here.
"""

from __future__ import annotations

import io
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import nbformat
import pytest

from tbal import cli
from tbal.booktools import rerun_output

#: longest wait for a subprocess rerun's kernel to start or for the rerun to end, s
#: (a guard against a hung test, not a timing assertion)
WAIT_S = 120.0


def _notebook(path: Path) -> Path:
    """A chapter whose one cell writes ``marker`` (once its kernel runs), sleeps, may raise."""
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    params = nbformat.v4.new_code_cell(
        "marker = ''  # file written when the cell starts\n"
        "sleep_s = 0.0  # [s] how long the cell runs\n"
        "release = ''  # file the cell waits for after sleeping\n"
        "fail = False  # raise after sleeping\n"
    )
    params.metadata["tags"] = ["parameters"]
    nb.cells = [params, nbformat.v4.new_code_cell(
        "import pathlib, time\n"
        "if marker:\n"
        "    pathlib.Path(marker).write_text('started')\n"
        "time.sleep(sleep_s)\n"
        "while release and not pathlib.Path(release).exists():\n"
        "    time.sleep(0.05)\n"
        "if fail:\n"
        "    raise ValueError('the chapter failed\\non two lines')\n"
        "print('sleep_s', sleep_s)"
    )]
    nbformat.write(nb, path)
    return path


@pytest.fixture
def chapter(tmp_path):
    return _notebook(tmp_path / "quick.ipynb")


def _start(chapter: Path, out: Path, *params: str) -> subprocess.Popen:
    cmd = [sys.executable, "-m", "tbal", "rerun", str(chapter), "-o", str(out), "--no-html"]
    for name, value in zip(params[::2], params[1::2]):
        cmd += ["-p", name, value]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _wait_for(marker: Path, proc: subprocess.Popen) -> None:
    deadline = time.monotonic() + WAIT_S
    while not marker.exists():
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "the rerun's kernel did not start"
        time.sleep(0.05)


def _main(*argv: str) -> tuple[int, str]:
    out = io.StringIO()
    return cli.main(["rerun", *argv], out=out), out.getvalue()


def _completed_looking(folder: Path) -> list[str]:
    """Notebooks in ``folder`` not marked failed, by name or metadata."""
    found = []
    for path in folder.glob("*.ipynb"):
        meta = json.loads(path.read_text())["metadata"]
        if meta.get("tbal_rerun", {}).get("status") != "failed" and ".failed." not in path.name:
            found.append(path.name)
    return found


def test_a_second_rerun_into_the_same_output_refuses(chapter, tmp_path):
    out, marker, release = tmp_path / "out", tmp_path / "started", tmp_path / "release"
    first = _start(chapter, out, "marker", str(marker), "sleep_s", "0.5", "release", str(release))
    try:
        _wait_for(marker, first)
        second = subprocess.run(
            [sys.executable, "-m", "tbal", "rerun", str(chapter), "-o", str(out), "--no-html",
             "-p", "sleep_s", "0"],
            capture_output=True, text=True, timeout=WAIT_S)
    finally:
        release.write_text("go")  # the first run holds its lock until here
        stdout, stderr = first.communicate(timeout=WAIT_S)
    assert second.returncode == 2 and second.stdout == ""
    lines = second.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("tbal rerun: error: output ")
    assert lines[0].startswith(f"tbal rerun: error: output {out / 'quick.ipynb'}: another rerun "
                               f"(process {first.pid}) is writing it")
    assert first.returncode == 0, stderr
    nb = nbformat.read(out / "quick.ipynb", as_version=4)
    assert "sleep_s 0.5" in "".join(o.get("text", "") for o in nb.cells[-1].outputs)
    assert sorted(p.name for p in out.iterdir()) == ["quick.ipynb"]  # lock and staging removed


@pytest.mark.parametrize("sig, code", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_an_interrupted_rerun_leaves_no_completed_notebook(chapter, tmp_path, sig, code):
    out, marker = tmp_path / "out", tmp_path / "started"
    proc = _start(chapter, out, "marker", str(marker), "sleep_s", "60")
    _wait_for(marker, proc)
    proc.send_signal(sig)
    stdout, stderr = proc.communicate(timeout=WAIT_S)
    assert proc.returncode == code
    assert "Traceback" not in stderr and "Error" not in stderr
    assert stderr.strip() == (
        f"tbal rerun: interrupted by {sig.name}; the partly executed notebook is kept as "
        f"{out / 'quick.failed.ipynb'} (marked failed); {out / 'quick.ipynb'} was not written")
    assert not (out / "quick.ipynb").exists() and _completed_looking(out) == []
    nb = nbformat.read(out / "quick.failed.ipynb", as_version=4)
    assert nb.metadata.tbal_rerun == {"status": "failed", "reason": f"interrupted by {sig.name}"}
    assert nb.metadata.papermill.exception is True
    assert nb.cells[-1].metadata.papermill.status == "failed"  # the cell that was running
    assert "did not complete" in nb.cells[0].source
    assert sorted(p.name for p in out.iterdir()) == ["quick.failed.ipynb"]


def test_a_failing_cell_leaves_no_final_file_and_one_line(chapter, tmp_path, capsys):
    out = tmp_path / "out"
    code, text = _main(str(chapter), "-p", "fail", "true", "-o", str(out))
    err = capsys.readouterr().err
    assert code == 1 and text == ""
    assert err.count("\n") == 1 and "Traceback" not in err
    assert err.startswith(f"tbal rerun: error: {chapter}: cell ")
    assert "raised ValueError: the chapter failed on two lines; the partly executed notebook " \
        f"is kept as {out / 'quick.failed.ipynb'} (marked failed)" in err
    assert not (out / "quick.ipynb").exists() and not (out / "quick.html").exists()
    assert _completed_looking(out) == []
    # a later successful run publishes the notebook and page and drops the failed one
    code, text = _main(str(chapter), "-o", str(out))
    assert code == 0 and str(out / "quick.html") in text
    assert sorted(p.name for p in out.iterdir()) == ["quick.html", "quick.ipynb"]
    nb = nbformat.read(out / "quick.ipynb", as_version=4)
    assert nb.metadata.papermill.output_path == str(out / "quick.ipynb")  # not the staging path


def test_a_timed_out_cell_is_a_failure_and_the_old_output_stays(chapter, tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / "quick.ipynb").write_text("earlier run")
    code, _ = _main(str(chapter), "-p", "sleep_s", "30", "-o", str(out), "--no-html",
                    "--timeout-s", "0.5")
    err = capsys.readouterr().err
    assert code == 1 and "Traceback" not in err and err.count("\n") == 1
    assert "a cell ran longer than the timeout of 1 s (0.5 s rounded up to whole seconds)" in err
    assert (out / "quick.ipynb").read_text() == "earlier run"
    failed = nbformat.read(out / "quick.failed.ipynb", as_version=4)
    assert failed.metadata.tbal_rerun["status"] == "failed"


def test_a_stale_lock_of_a_dead_process_is_taken_over(chapter, tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True)
    pid = int(dead.stdout)
    rerun_output.lock_path(out, "quick").write_text(f"{pid}\n")
    (out / ".quick.rerun-leftover").mkdir()  # the staging folder of a killed run
    code, _ = _main(str(chapter), "-o", str(out), "--no-html")
    err = capsys.readouterr().err
    assert code == 0
    assert err == (f"tbal rerun: note: took over the lock on {out} left by rerun process {pid}, "
                   "which ended without releasing it\n")
    assert sorted(p.name for p in out.iterdir()) == ["quick.ipynb"]


def test_a_held_lock_refuses_before_any_kernel_starts(chapter, tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    with rerun_output.exclusive(out, "quick") as stale:
        assert stale is None
        code, _ = _main(str(chapter), "-o", str(out))
        with pytest.raises(rerun_output.OutputBusyError, match="another rerun"):
            with rerun_output.exclusive(out, "quick"):
                pass
    err = capsys.readouterr().err
    assert code == 2 and err == (
        f"tbal rerun: error: output {out / 'quick.ipynb'}: another rerun (process {os.getpid()}) "
        "is writing it; "
        "wait for it to finish or give another -o/--output-dir\n")
    assert list(out.iterdir()) == []  # the lock is released and removed
    with rerun_output.exclusive(out, "quick") as stale:  # and can be taken again
        assert stale is None


@pytest.mark.parametrize("value", ["0", "-1", "-1e3", "2e6", "nan"])
def test_timeout_out_of_range_is_a_clean_error(chapter, tmp_path, capsys, value):
    code, _ = _main(str(chapter), "-o", str(tmp_path / "never"), f"--timeout-s={value}")
    err = capsys.readouterr().err
    assert code == 2 and err.startswith("tbal rerun: error: --timeout-s ")
    assert "internal error" not in err and err.count("\n") == 1
    assert not (tmp_path / "never").exists()


def test_timeout_is_not_a_number(chapter, capsys):
    with pytest.raises(SystemExit) as exc:
        _main(str(chapter), "--timeout-s", "soon")
    assert exc.value.code == 2
    assert "--timeout-s: invalid float value: 'soon'" in capsys.readouterr().err


def test_timeout_takes_scientific_notation(chapter, tmp_path, capsys):
    code, text = _main(str(chapter), "-o", str(tmp_path / "out"), "--no-html",
                       "--timeout-s", "1.5e1")
    assert code == 0 and capsys.readouterr().err == ""
    assert (tmp_path / "out" / "quick.ipynb").is_file()


def test_a_failing_page_leaves_neither_file(chapter, tmp_path, monkeypatch):
    from tbal.booktools import rerun

    def broken_page(notebook, html):
        Path(html).write_text("half a page")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(rerun, "to_html", broken_page)
    out = tmp_path / "out"
    with pytest.raises(rerun_output.RerunFailed, match="No space left") as exc:
        rerun.rerun(chapter, {}, out)
    assert exc.value.notebook == out / "quick.ipynb" and exc.value.kept == out / "quick.failed.ipynb"
    assert sorted(p.name for p in out.iterdir()) == ["quick.failed.ipynb"]
    nb = nbformat.read(exc.value.kept, as_version=4)
    assert {c.metadata.papermill.status for c in nb.cells[1:]} == {"completed"}  # every cell ran


def test_a_rerun_never_overwrites_its_own_chapter(chapter, capsys):
    before = chapter.read_text()
    code, _ = _main(str(chapter), "-o", str(chapter.parent))
    err = capsys.readouterr().err
    assert code == 2 and "holds the chapter itself" in err and err.count("\n") == 1
    assert chapter.read_text() == before
