"""The tour of docs/python.md run as written: its ```pycon blocks, taken in order as one
interpreter run, are doctests run against the module under test in a temporary working folder, each
printed output compared with what the module prints. The tour rounds its outputs where a last
digit could depend on the platform's libm."""

import doctest
import pathlib
import re

DOCS = pathlib.Path(__file__).resolve().parent.parent.parent / "docs" / "python.md"


def pycon_blocks(text):
    """The contents of the ```pycon blocks of `text`, in order."""
    return re.findall(r"^```pycon\n(.*?)^```$", text, flags=re.S | re.M)


def test_the_tour_of_docs_python_md_prints_what_it_shows(monkeypatch, tmp_path, capsys):
    monkeypatch.chdir(tmp_path)  # the tour writes an animation page into the working folder
    tour = "\n".join(pycon_blocks(DOCS.read_text()))
    test = doctest.DocTestParser().get_doctest(tour, {}, "docs/python.md", str(DOCS), 0)
    report = []
    runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
    failed, tried = runner.run(test, out=report.append)
    assert tried >= 10, f"docs/python.md has {tried} examples in pycon blocks: the tour is missing"
    assert failed == 0, "".join(report)
