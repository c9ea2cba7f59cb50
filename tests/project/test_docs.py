"""The docs site builds with every link and anchor whole, and its generated reference
pages say what the command line and the console say of themselves."""

from __future__ import annotations

import importlib.util
import os
import re
import subprocess
import sys

import pytest
from typer.testing import CliRunner

from app.cli import app


def _reference(repo_root):
    spec = importlib.util.spec_from_file_location("docs_reference", repo_root / "docs" / "reference.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_docs_build_strict(tmp_path, repo_root):
    """`mkdocs build --strict`: a page missing from the nav, a broken link or anchor, or a
    generator that fails stops the build."""
    env = {**os.environ, "NO_MKDOCS_2_WARNING": "1"}
    res = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
                         cwd=repo_root, capture_output=True, text=True, timeout=300, env=env)
    assert res.returncode == 0, res.stdout + res.stderr
    cli = (tmp_path / "site" / "cli" / "index.html").read_text()
    assert "askhelp train gate" in cli and "--lambda-h" in cli
    api = (tmp_path / "site" / "api" / "index.html").read_text()
    assert "/api/state" in api and "/api/coordinator/session" in api
    assert (tmp_path / "site" / "results" / "pareto.png").is_file()  # the results' pictures travel with the pages


def _panel(text: str, title: str) -> list[str]:
    """The lines of one of rich's boxed panels (``╭─ Options ─…``) of a ``--help`` text."""
    lines, inside = [], False
    for line in text.splitlines():
        if line.startswith(f"╭─ {title} "):
            inside = True
        elif inside and line.startswith("╰"):
            inside = False
        elif inside:
            lines.append(line)
    return lines


def _help(args: list[str]) -> str:
    res = CliRunner().invoke(app, [*args, "--help"], env={"COLUMNS": "240"}, terminal_width=240)
    assert res.exit_code == 0, res.output
    return res.output


def _listed(lines: list[str]) -> list[list[str]]:
    """Each entry's first column: the words a row starts with (a row's continuation lines
    start with spaces, so they are not entries)."""
    rows = []
    for line in lines:
        body = line[1:].rstrip(" │")
        if len(body) > 1 and body[0] == " " and body[1] != " ":
            rows.append(body.split())
    return rows


def help_tree() -> dict[str, set[str]]:
    """What ``askhelp --help`` and each command's ``--help`` list: every command (as its
    words after ``askhelp``) with the option names it shows."""
    found: dict[str, set[str]] = {}
    todo: list[list[str]] = [[]]
    while todo:
        path = todo.pop()
        text = _help(path)
        options = set()
        for words in _listed(_panel(text, "Options")):
            for w in words:
                if not re.fullmatch(r"--?[a-z][\w-]*,?", w):
                    break
                options.add(w.rstrip(","))
        found[" ".join(path)] = options - {"--help"}
        todo += [[*path, words[0]] for words in _listed(_panel(text, "Commands"))]
    return found


def test_cli_reference_lists_every_command_and_option(repo_root):
    """Everything ``--help`` lists, command by command, is in the generated reference, in
    that command's own section."""
    page = _reference(repo_root).cli_markdown()
    sections = {m.group(1).strip(): m.group(2) for m in re.finditer(r"^## (askhelp[^\n]*)\n(.*?)(?=^## |\Z)", page,
                                                                        re.S | re.M)}
    tree = help_tree()
    assert {"run", "console", "train gate", "study report", "interventions export"} <= set(tree)
    for command, options in tree.items():
        name = " ".join(["askhelp", command]).strip()
        assert name in sections, f"{name} is not in the command-line reference"
        missing = [o for o in sorted(options) if f"`{o}`" not in sections[name]]
        assert not missing, f"{name}: the reference lacks {missing}"
    assert set(sections) == {" ".join(["askhelp", c]).strip() for c in tree}, "the reference lists a command --help does not"


def test_api_reference_has_every_route(repo_root):
    """The HTTP API page lists every route of the console's OpenAPI document, with each
    method."""
    ref = _reference(repo_root)
    page = ref.api_markdown()
    doc = ref.openapi()
    for path, methods in doc["paths"].items():
        for method in methods:
            assert f"`{method.upper()} {path}`" in page


@pytest.mark.parametrize("page", ["console.md", "studies.md", "formats.md", "columns.md", "metrics.md", "table1.md",
                                  "table2.md", "fleet.md", "experiment-log.md", "ray.md", "docker.md",
                                  "architecture.md", "performance.md", "examples.md", "counterfactual.md"])
def test_every_topic_has_its_page_in_the_nav(repo_root, page):
    assert (repo_root / "docs" / page).is_file()
    assert f": {page}" in (repo_root / "mkdocs.yml").read_text()


def test_the_readme_is_short_and_its_links_lead_somewhere(repo_root):
    """The README stays an entry point (the rest lives in docs/), and every file it links
    to exists."""
    text = (repo_root / "README.md").read_text()
    assert len(text.splitlines()) <= 250
    links = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text)
    local = [link for link in links if "://" not in link]
    assert "docs/console-help.png" in local and "docs/counterfactual.md" in local
    missing = [link for link in local if not (repo_root / link).exists()]
    assert not missing, f"the README links to files that are not there: {missing}"


SPLITS = ("train", "val", "transfer", "deploy", "test")


def test_the_results_index_names_everything_in_results(repo_root):
    """results/README.md names every table, plot and run folder in results/ (a table of a
    split by its pattern, ``table3-<split>``), so nothing lies there unexplained."""
    index = (repo_root / "results" / "README.md").read_text()
    unnamed = []
    for entry in sorted((repo_root / "results").iterdir()):
        if entry.name == "README.md":
            continue
        stem = entry.stem if entry.is_file() else entry.name
        pattern = re.sub(rf"-({'|'.join(SPLITS)})(?=-|$)", "-<split>", stem)  # table4-<split>-h200 too
        if stem not in index and pattern not in index:
            unnamed.append(entry.name)
    assert not unnamed, f"results/README.md does not say what these are: {unnamed}"
