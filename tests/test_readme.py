"""The README's examples are the repository's files and its two commands are what CI runs."""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
README = (REPO / "README.md").read_text()
#: the README and the pages it links: their examples are held to the repository's files
DOCS = README + "".join(
    p.read_text() for p in sorted((REPO / "docs").glob("*.md")) + [REPO / "CHANGELOG.md"]
)
FENCE = re.compile(r"^```(\w*)\n(.*?)^```$", re.S | re.M)


def _blocks(text: str, lang: str) -> list[str]:
    return [body for kind, body in FENCE.findall(text) if kind == lang]


def _named_file(block: str) -> Path:
    """The repository file a snippet comes from, named by its first line: ``# path ...``."""
    m = re.match(r"#\s*(\S+)", block)
    assert m, f"a README snippet must start with '# <its file in the repository>':\n{block}"
    path = REPO / m.group(1).rstrip(":")
    assert path.is_file(), f"README snippet names {m.group(1)}, which is not in the repository"
    return path


def _contained(part: object, whole: object, where: str = "") -> None:
    if isinstance(part, dict):
        assert isinstance(whole, dict), where
        for key, value in part.items():
            assert key in whole, f"{where}.{key} is not in the file"
            _contained(value, whole[key], f"{where}.{key}")
    else:
        assert part == whole, f"{where}: README {part!r}, file {whole!r}"


def test_quick_start_gives_two_commands_and_ci_runs_them_as_written():
    quick = README.split("## Quick start", 1)[1].split("\n## ", 1)[0]
    blocks = FENCE.findall(quick)
    assert [kind for kind, _ in blocks] == ["bash", "bash"], blocks
    commands = [body.strip() for _, body in blocks]
    assert all("\n" not in c for c in commands), commands
    main_job, tests = commands
    assert "drivermodel warm-up" in main_job and "drivermodel batch" in main_job
    assert "drivermodel report" in main_job
    assert tests.endswith("pytest") and "pip install -e '.[test]'" in tests
    ci = [
        line
        for line in (REPO / ".ci" / "run").read_text().splitlines()
        if not line.lstrip().startswith("#")
    ]
    for command in commands:
        assert any(command in line for line in ci), f".ci/run does not run: {command}"
    # the batch and report the first command names exist and belong together
    batch = re.search(r"drivermodel batch (\S+)", main_job).group(1)
    report = re.search(r"drivermodel report (\S+)", main_job).group(1)
    name = tomllib.loads((REPO / batch).read_text())["batch"]["name"]
    assert report == f"results/{name}"


def test_toml_snippets_parse_and_are_in_their_files():
    blocks = _blocks(DOCS, "toml")
    assert blocks, "the README and docs/ have TOML examples"
    for block in blocks:
        path = _named_file(block)
        snippet = tomllib.loads(block)  # parses
        _contained(snippet, tomllib.loads(path.read_text()), path.name)


def test_python_snippets_parse_and_are_their_files():
    blocks = _blocks(DOCS, "python")
    assert blocks, "the README and docs/ have Python examples"
    for block in blocks:
        path = _named_file(block)
        compile(block, str(path), "exec")
        assert block in path.read_text(), f"the README's copy of {path} differs from the file"


def test_every_fenced_example_is_a_file_a_command_or_output():
    # toml/python: files (checked above); bash: commands; unlabelled: printed output
    kinds = {kind for kind, _ in FENCE.findall(DOCS)}
    assert kinds <= {"toml", "python", "bash", ""}, kinds


def test_the_contained_check_can_fail():
    try:
        _contained({"batch": {"seeds": [1, 2]}}, {"batch": {"n_seeds": 10}})
    except AssertionError:
        return
    raise AssertionError("a snippet with a field the file lacks passed")


def test_the_readme_links_resolve():
    """Every relative link and image of the README and docs/ names a file of the repository."""
    link = re.compile(r"\]\(([^)#]+)(#[^)]*)?\)")
    for page in [REPO / "README.md", REPO / "CHANGELOG.md", *sorted((REPO / "docs").glob("*.md"))]:
        for target, _ in link.findall(page.read_text()):
            if target.startswith(("http://", "https://")):
                continue
            assert (page.parent / target).exists(), f"{page.name} links {target}, not a file"
