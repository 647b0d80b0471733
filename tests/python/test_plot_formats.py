"""`--plots png,pdf,svg`: every figure of a run, a sweep and a comparison in each format, each a
whole file of its kind, drawn from one script per kind whose labels carry symbols."""

import pathlib
import re
import xml.etree.ElementTree as ElementTree

import pytest

FORMATS = ("png", "pdf", "svg")


def check_figure(path):
    data = path.read_bytes()
    if path.suffix == ".png":
        assert data.startswith(b"\x89PNG\r\n\x1a\n") and data.endswith(b"IEND\xaeB`\x82"), path
    elif path.suffix == ".pdf":
        assert data.startswith(b"%PDF-") and data.rstrip().endswith(b"%%EOF"), path
    else:
        root = ElementTree.fromstring(data)  # raises on anything that is not whole XML
        assert root.tag == "{http://www.w3.org/2000/svg}svg", path


def figures_by_format(folder):
    found = {}
    for path in pathlib.Path(folder).rglob("*"):
        if path.suffix[1:] in FORMATS:
            found.setdefault(path.with_suffix("").relative_to(folder), set()).add(path.suffix[1:])
    return found


@pytest.mark.parametrize("command", [
    ["run", "scenarios/mixed.yaml", "--plant", "kinematic,bullet"],
    ["sweep", "scenarios/mixed.yaml", "--param", "controller.k_theta", "--values", "-1,-5",
     "--plant", "kinematic"],
    ["compare", "scenarios/mixed.yaml", "--controllers", "carrot_iol,pure_pursuit", "--plant",
     "kinematic"],
], ids=["run", "sweep", "compare"])
def test_every_figure_is_drawn_in_every_format(cli, tmp_path, command):
    out = tmp_path / "out"
    code, _, err = cli(*command, "--set", "duration=6", "--plots", "png,pdf,svg", "--out", out,
                       "--quiet")
    assert code == 0, err
    figures = figures_by_format(out)
    # Frames are PNGs alone; every figure that gnuplot draws comes in all three.
    drawn = {name: formats for name, formats in figures.items() if "frame_" not in str(name)}
    assert len(drawn) >= 2
    for name, formats in drawn.items():
        assert formats == set(FORMATS), name
        for format in FORMATS:
            check_figure(out / f"{name}.{format}")
    for script in out.rglob("*.gp"):
        text = script.read_text()
        assert "formats = 'png pdf svg'" in text, script
        # Symbols, not ASCII names, in every label.
        assert not re.search(r"label '[^']*(e_theta|e_l\b|abs\()", text), script


@pytest.mark.parametrize("bad, message", [
    ("png,eps", '--plots: "eps" is not a format'),
    ("pdf,pdf", "--plots: pdf is given twice"),
    ("", "--plots: give at least one format"),
])
def test_a_bad_format_list_is_refused_before_the_run(cli, tmp_path, bad, message):
    code, _, err = cli("run", "scenarios/mixed.yaml", "--plots", bad, "--out", tmp_path / "o")
    assert code == 2 and err.startswith("wmr: " + message), err
    assert not (tmp_path / "o").exists()
