"""Rerunning a chapter with papermill: parameter checks, execution, the HTML page."""

from __future__ import annotations

import json

import nbformat
import pytest

from tbal.booktools import rerun

PARAMETERS = """altitude_ft = 5000.0  # [ft] float altitude
n_links = 3
show_table = True
label = "published"
volumes_ft3 = [46000.0, 80000.0]  # [ft³]
"""


def _notebook(path, parameters=PARAMETERS, tag=True):
    nb = nbformat.v4.new_notebook()
    nb.metadata["kernelspec"] = {"name": "python3", "display_name": "Python 3", "language": "python"}
    params = nbformat.v4.new_code_cell(parameters)
    if tag:
        params.metadata["tags"] = ["parameters"]
    nb.cells = [
        nbformat.v4.new_markdown_cell("# A chapter\n\nMath: $x^2$."),
        params,
        nbformat.v4.new_code_cell(
            "from myst_nb import glue\n"
            "glue('test-rerun-altitude', float(altitude_ft), display=False)\n"
            "print(repr(altitude_ft), n_links, show_table, label, volumes_ft3)"
        ),
    ]
    nbformat.write(nb, path)
    return path


@pytest.fixture
def chapter(tmp_path):
    return _notebook(tmp_path / "chapter.ipynb")


def test_parameters_read_the_tagged_cell(chapter):
    params = rerun.parameters(chapter)
    assert list(params) == ["altitude_ft", "n_links", "show_table", "label", "volumes_ft3"]
    assert params["altitude_ft"].default == 5000.0 and params["altitude_ft"].type_name == "float"
    assert params["n_links"].type_name == "int"
    assert params["volumes_ft3"].default == [46000.0, 80000.0]
    assert params["altitude_ft"].help == "float altitude" and params["altitude_ft"].unit == "ft"
    assert params["n_links"].unit is None  # declares none
    frame = rerun.parameters_frame(chapter)
    assert list(frame.columns) == ["name", "type", "default", "unit", "help"]
    rows = frame.set_index("name")
    assert rows.loc["altitude_ft", "unit"] == "ft" and rows.loc["altitude_ft", "help"] == "float altitude"
    assert rows.loc["volumes_ft3", "unit"] == "ft³" and rows.loc["n_links", "unit"] == ""
    assert all(rows["help"])  # a description from the name when there is no comment


@pytest.mark.parametrize("comment, unit, text", [
    ("[lb·ft/rad] connector stiffness", "lb·ft/rad", "connector stiffness"),
    ("[slug·ft²]", "slug·ft²", ""),
    ("[-] runs, 1..5", "", "runs, 1..5"),
    ("  [ ft ]  altitude ", "ft", "altitude"),
    ("altitude in ft [R1]", None, "altitude in ft [R1]"),
    ("", None, ""),
])
def test_units_are_the_declared_ones(comment, unit, text):
    assert rerun.declared_unit(comment) == (unit, text)


def test_a_name_gives_only_the_description():
    assert rerun.describe("k2_lb_ft_rad") == "k2 lb ft rad"


@pytest.mark.parametrize("source, value", [
    ("250.0", 250.0), ("[1, 2]", [1, 2]), ("None", None), ("5.0 / 3.0", 5.0 / 3.0),
    ("-2 * 3 + 1", -5.0),
])
def test_defaults_are_literals_or_plain_arithmetic(source, value):
    assert rerun.default_value(source) == value


@pytest.mark.parametrize("source", ["open('x')", "2 ** 1000", "1 / 0", "x + 1", "[1, 2"])
def test_other_defaults_are_refused(source):
    with pytest.raises(ValueError, match="not a literal or arithmetic"):
        rerun.default_value(source)


def test_rerun_refuses_a_file_as_output_folder(chapter, tmp_path):
    target = tmp_path / "a_file"
    target.write_text("x")
    with pytest.raises(ValueError, match="exists and is not a folder"):
        rerun.rerun(chapter, {}, target)


def test_rerun_kernels_log_only_errors(chapter, tmp_path, capfd):
    rerun.rerun(chapter, {}, tmp_path / "quiet", html=False)
    assert "without encryption" not in capfd.readouterr().err
    assert "--IPKernelApp.log_level=ERROR" in rerun.KERNEL_ARGUMENTS


def test_notebook_without_parameters_cell_is_an_error(tmp_path):
    path = _notebook(tmp_path / "untagged.ipynb", tag=False)
    with pytest.raises(ValueError, match="no code cell tagged 'parameters'"):
        rerun.parameters(path)


@pytest.mark.parametrize(
    "name, text, expected",
    [
        ("altitude_ft", "8000", 8000.0),
        ("altitude_ft", "1e4", 10000.0),
        ("n_links", "5", 5),
        ("n_links", "5.0", 5),
        ("show_table", "false", False),
        ("show_table", "yes", True),
        ("label", "mine", "mine"),
        ("volumes_ft3", "[1, 2.5]", [1, 2.5]),
    ],
)
def test_values_take_the_default_type(chapter, name, text, expected):
    out = rerun.check_parameters(chapter, {name: text})[name]
    assert out == expected and type(out) is type(expected)


@pytest.mark.parametrize(
    "name, value",
    [("altitude_ft", "high"), ("n_links", "2.5"), ("show_table", "maybe"),
     ("volumes_ft3", "[1, "), ("volumes_ft3", "{'a': 1}"), ("altitude_ft", True)],
)
def test_bad_values_name_the_parameter(chapter, name, value):
    with pytest.raises(ValueError, match=f"parameter '{name}' expects"):
        rerun.check_parameters(chapter, {name: value})


def test_unknown_name_lists_the_valid_ones(chapter):
    with pytest.raises(ValueError) as exc:
        rerun.check_parameters(chapter, {"altitude_m": "100"})
    text = str(exc.value)
    assert "'altitude_m'" in text and "valid parameters: altitude_ft (default 5000.0)" in text


def test_find_chapter_forms(chapter):
    root = chapter.parent
    assert rerun.find_chapter(chapter) == chapter
    assert rerun.find_chapter("chapter", root) == root / "chapter.ipynb"
    assert rerun.find_chapter("book/chapter.ipynb", root) == root / "chapter.ipynb"
    with pytest.raises(FileNotFoundError, match="chapters: chapter"):
        rerun.find_chapter("other", root)


def test_find_chapter_ambiguous_stem(tmp_path):
    for sub in ("r1", "r2"):
        (tmp_path / sub).mkdir()
        _notebook(tmp_path / sub / "same.ipynb")
    with pytest.raises(ValueError, match="ambiguous"):
        rerun.find_chapter("same", tmp_path)
    assert rerun.chapters(tmp_path) == ["r1/same", "r2/same"]


def test_book_chapters_are_found():
    assert "r1/s1_introduction" in rerun.chapters()
    assert rerun.find_chapter("r1/s1_introduction").name == "s1_introduction.ipynb"


def test_rerun_writes_notebook_and_page(chapter, tmp_path):
    out = tmp_path / "out"
    result = rerun.rerun(chapter, {"altitude_ft": "8000", "label": "mine"}, out)
    assert result.parameters == {"altitude_ft": 8000.0, "label": "mine"}
    nb = nbformat.read(result.notebook, as_version=4)
    injected = [c for c in nb.cells if "injected-parameters" in c.metadata.get("tags", [])]
    assert injected and "altitude_ft = 8000.0" in injected[0].source
    printed = "".join(o.get("text", "") for o in nb.cells[-1].outputs)
    assert printed.startswith("8000.0 3 True mine")
    html = result.html.read_text()
    assert "<title>chapter</title>" in html and "8000.0 3 True mine" in html
    assert "mathjax" in html.lower() and "require.js" not in html
    assert "papermill.record" not in html  # glue values are not shown
    frame = result.to_frame()
    assert "parameter altitude_ft" in set(frame["item"])


def test_rerun_without_html(chapter, tmp_path):
    result = rerun.rerun(chapter, {}, tmp_path / "plain", html=False)
    assert result.html is None and result.notebook.is_file()
    assert json.loads(result.notebook.read_text())["cells"]


def test_rerun_checks_before_running(chapter, tmp_path):
    with pytest.raises(ValueError, match="no parameter"):
        rerun.rerun(chapter, {"nope": 1}, tmp_path / "never")
    assert not (tmp_path / "never").exists()
    with pytest.raises(ValueError, match="timeout_s"):
        rerun.rerun(chapter, {}, tmp_path / "never", timeout_s=0)


def test_page_shows_figures_and_resolves_the_book_roles(tmp_path, monkeypatch):
    monkeypatch.setenv("MPLBACKEND", "Agg")  # as under pytest: the kernel must not inherit it
    path = _notebook(tmp_path / "roles.ipynb")
    nb = nbformat.read(path, as_version=4)
    fig = nbformat.v4.new_code_cell("import matplotlib.pyplot as plt\nplt.plot([1, 2])\nplt.show()")
    fig.metadata["mystnb"] = {"figure": {"caption": "Two points.", "name": "fig-test-two"}}
    nb.cells += [fig, nbformat.v4.new_markdown_cell(
        "Altitude {glue:text}`test-rerun-altitude:,.0f` ft, raw {glue:text}`test-rerun-altitude`, "
        "see {numref}`fig-test-two` and {numref}`Plot %s <fig-test-two>` "
        "{cite}`myers1971definition, redd1973stability`, {math}`x^2`, {ref}`the text <sec-x>`.")]
    nbformat.write(nb, path)
    result = rerun.rerun(path, {"altitude_ft": "8000"}, tmp_path / "out")
    outputs = nbformat.read(result.notebook, as_version=4).cells[-2].outputs
    assert any("image/png" in o.get("data", {}) for o in outputs)
    html = result.html.read_text()
    assert "data:image/png;base64" in html
    assert "Altitude 8,000 ft, raw 8000.0" in html
    assert "see Figure 1 and Plot 1" in html and "Figure 1.</strong> Two points." in html
    assert "[myers1971definition, redd1973stability]" in html and "the text." in html
    assert "{glue" not in html and "{numref}" not in html and "{cite}" not in html


def test_cli_reports_a_failing_cell(tmp_path, capsys):
    import io

    from tbal import cli

    path = _notebook(tmp_path / "fails.ipynb", parameters="limit_ft = 10.0\n")
    nb = nbformat.read(path, as_version=4)
    nb.cells[2].source = "if limit_ft > 5:\n    raise ValueError('limit_ft too high')"
    nbformat.write(nb, path)
    code = cli.main(["rerun", str(path), "-p", "limit_ft", "6", "-o", str(tmp_path / "o"),
                     "--no-html"], out=io.StringIO())
    err = capsys.readouterr().err
    assert code == 1 and "ValueError: limit_ft too high" in err
    assert not (tmp_path / "o" / "fails.ipynb").exists()  # nothing under the final name
    assert (tmp_path / "o" / "fails.failed.ipynb").is_file()  # the partial notebook, marked


@pytest.mark.parametrize("line", [
    "heading_deg = 30.0  # [deg] heading at t = 0",
    "a = b = 1.0",
    "x, y = 1.0, 2.0",
])
def test_a_parameter_papermill_cannot_read_is_an_error(tmp_path, line, caplog):
    path = _notebook(tmp_path / "unparsed.ipynb", parameters=f"altitude_ft = 5000.0\n{line}\n")
    with pytest.raises(ValueError, match="papermill cannot read line 2 of the parameters cell"):
        rerun.parameters(path)
    assert not [r for r in caplog.records if r.name.startswith("papermill")]


def test_a_parameters_cell_that_is_not_python_is_an_error(tmp_path):
    path = _notebook(tmp_path / "broken.ipynb", parameters="altitude_ft = 5000.0\nif\n")
    with pytest.raises(ValueError, match="not valid Python"):
        rerun.parameters(path)
