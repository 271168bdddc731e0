"""The documentation: the site builds with warnings as errors, every link and image of the README and the
docs resolves, and every code block runs at a tiny budget unless it says why not.

A block that cannot run in a test is followed by ``<!-- not run: REASON -->``. The others run in the site's
order, in one folder, so that a page may use the run an earlier page made (``logs/td3/...``); training
commands get a budget of 300 env steps, evaluations and scripted runs one episode.
"""

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)\)")
FENCE = re.compile(r"^\s*```(\w*)\s*$")
NOT_RUN = re.compile(r"^<!-- not run: (.+) -->$")
AS_FILE = re.compile(r"^<!-- file: ([\w.]+) -->$")  # a block the reader saves as a file: the test writes it
TINY_TRAIN = ("-n 300 --eval-freq 150 --eval-episodes 1 --checkpoint-freq -1 --no-progress "
              "--hyperparams learning_starts:100 batch_size:32")


def pages() -> list[Path]:
    """The README, then the docs pages in the site's order."""
    nav = yaml.safe_load((ROOT / "mkdocs.yml").read_text())["nav"]

    def walk(entries):
        for entry in entries:
            for value in entry.values():
                yield from walk(value) if isinstance(value, list) else [DOCS / value]

    return [ROOT / "README.md", *walk(nav)]


def code_blocks(path: Path) -> list[tuple[int, str, str, str | None]]:
    """``(line, language, code, reason not run or None)`` of every fenced block of ``path``; a block saved as a
    file has the reason ``file: NAME``."""
    lines = path.read_text().splitlines()
    blocks, i = [], 0
    while i < len(lines):
        match = FENCE.match(lines[i])
        if match and match.group(1):
            end = next(j for j in range(i + 1, len(lines)) if lines[j].strip().startswith("```"))
            after = next((line.strip() for line in lines[end + 1:end + 4] if line.strip()), "")
            reason = NOT_RUN.match(after)
            saved = AS_FILE.match(after)
            reason = reason.group(1) if reason else f"file: {saved.group(1)}" if saved else None
            blocks.append((i + 1, match.group(1), "\n".join(lines[i + 1:end]), reason))
            i = end
        i += 1
    return blocks


def test_every_page_is_in_the_site_and_the_site_builds_with_warnings_as_errors(tmp_path):
    pytest.importorskip("mkdocs", reason="mkdocs-material and mkdocstrings are in the dev extras")
    listed = set(pages()[1:])
    unlisted = [p.name for p in DOCS.glob("*.md") if p not in listed]
    assert not unlisted, f"docs pages not in mkdocs.yml's nav: {unlisted}"
    result = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
                            cwd=ROOT, capture_output=True, text=True, env={**os.environ, "NO_MKDOCS_2_WARNING": "1"})
    assert result.returncode == 0, result.stderr[-3000:]
    inline_lists = []  # a list without a blank line before it renders as one paragraph of "- ..." text
    for page in (tmp_path / "site").rglob("*.html"):
        for paragraph in re.findall(r"<p>(.*?)</p>", page.read_text(), flags=re.S):
            if re.search(r"(^|\n)\s*(- |\d+\. )\S", paragraph):
                inline_lists.append(f"{page.relative_to(tmp_path / 'site')}: {paragraph[:80]!r}")
    assert not inline_lists, "lists rendered as paragraphs (add a blank line before them):\n" + "\n".join(inline_lists)


def test_every_link_and_image_resolves():
    broken = []
    for page in [*pages(), ROOT / "sweeps" / "README.md"]:
        for number, line in enumerate(page.read_text().splitlines(), 1):
            for target in LINK.findall(line):
                if re.match(r"[a-z]+:", target) or target.startswith("#"):
                    continue  # a web address or an anchor of the same page (the site build checks those)
                path = (page.parent / target.split("#")[0]).resolve()
                if not path.exists():
                    broken.append(f"{page.relative_to(ROOT)}:{number}: {target}")
    assert not broken, "broken links or images:\n" + "\n".join(broken)


def test_every_block_that_is_not_run_says_why():
    unmarked = [f"{page.relative_to(ROOT)}:{line}" for page in pages()
                for line, language, _, reason in code_blocks(page)
                if language not in ("bash", "python") and reason is None]
    assert not unmarked, f"blocks in a language the test cannot run, without <!-- not run: REASON -->: {unmarked}"


def test_the_commands_that_do_not_run_still_match_the_code():
    """A study or benchmark a page shows but the test cannot run: the files it names exist, and each sweep or tune
    config it runs loads (so a moved, renamed or broken file fails here, with the page and line)."""
    from sb3_vic.sweep import load_sweep
    from sb3_vic.tune import load_tune_config

    drifted = []
    for page in pages():
        for line, language, code, reason in code_blocks(page):
            if language != "bash" or reason is None or reason.startswith("file: "):
                continue
            for command in re.sub(r"\\\n\s*", " ", code).splitlines():
                command = command.split("#")[0]
                for path in re.findall(r"(?<![\w./-])((?:sweeps|benchmarks)/[\w./-]+\.(?:yml|py))", command):
                    if not (ROOT / path).is_file():
                        drifted.append(f"{page.relative_to(ROOT)}:{line}: {path} does not exist")
                    elif "sb3_vic.sweep" in command and path.endswith(".yml"):
                        load_sweep(ROOT / path)
                    elif "sb3_vic.tune" in command and path.endswith(".yml"):
                        load_tune_config(ROOT / path)
    assert not drifted, "\n".join(drifted)


def tiny(language: str, code: str) -> str:
    """``code`` at a test's budget."""
    if language == "python":
        code = re.sub(r"\.learn\(\s*[\d_]+", ".learn(300", code)
        return re.sub(r"learning_starts=\d+", "learning_starts=100", code)
    code = re.sub(r"\\\n\s*", " ", code)  # one line per command
    commands = []
    for command in code.splitlines():
        command = command.split("  #")[0].rstrip()
        if re.search(r"python -m sb3_vic\.train\b", command):
            command += f" {TINY_TRAIN}"
        elif re.search(r"python -m rl_zoo3\.train\b", command):
            command += " -n 300 --eval-freq -1 --hyperparams learning_starts:100"
        command = re.sub(r"--episodes \d+", "--episodes 1", command)
        commands.append(command)
    return "\n".join(commands)


RUNNABLE = [(page, line, language, code, reason) for page in pages()
            for line, language, code, reason in code_blocks(page) if reason is None or reason.startswith("file: ")]


@pytest.mark.slow
def test_the_blocks_run_at_a_tiny_budget_in_the_sites_order(tmp_path):
    """Each block that runs, as a user following the pages would, in one folder; a failure names its file and line."""
    for name in ("zoo_configs", "sweeps", "benchmarks"):
        (tmp_path / name).symlink_to(ROOT / name)
    env = {**os.environ, "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}", "MPLBACKEND": "Agg"}
    for page, line, language, code, reason in RUNNABLE:
        if reason is not None:  # "file: NAME": saved where the page tells the reader to save it
            (tmp_path / reason.removeprefix("file: ")).write_text(code + "\n")
            continue
        script = tiny(language, code)
        command = [sys.executable, "-c", script] if language == "python" else ["bash", "-euo", "pipefail", "-c", script]
        result = subprocess.run(command, cwd=tmp_path, capture_output=True, text=True, env=env)
        assert result.returncode == 0, (f"{page.relative_to(ROOT)}:{line}: the {language} block failed "
                                        f"({result.returncode}):\n{script}\n{result.stderr[-3000:]}")


def test_the_verdicts_page_matches_the_committed_reports():
    """docs/verdicts.md is generated from the sweeps' stats.json (benchmarks/verdicts.py): a report regenerated or a
    study added without regenerating the page fails here."""
    result = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "verdicts.py"), "--check"], cwd=ROOT,
                            capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
