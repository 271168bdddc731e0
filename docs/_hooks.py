"""MkDocs hook: pages may link to files of the repository outside ``docs/`` (a study's figures under
``sweeps/results/``, a sweep file), as they do on GitHub with ``../``. The hook copies each linked file into
the site at the same path and points the link there; a link to a file that does not exist stays as it was,
so the strict build fails on it."""

from __future__ import annotations

import re
from pathlib import Path

from mkdocs.structure.files import File

OUTSIDE_LINK = re.compile(r"(\]\()\.\./([^)#\s]+)")


def _root(config) -> Path:
    return Path(config.config_file_path).parent


def on_files(files, config):
    root, docs = _root(config), Path(config.docs_dir)
    for page in docs.glob("*.md"):
        for match in OUTSIDE_LINK.finditer(page.read_text()):
            target = root / match.group(2)
            if target.is_file() and files.get_file_from_path(match.group(2)) is None:
                files.append(File(match.group(2), src_dir=str(root), dest_dir=config.site_dir,
                                  use_directory_urls=config.use_directory_urls))
    return files


def on_page_markdown(markdown, page, config, files):
    root = _root(config)
    return OUTSIDE_LINK.sub(lambda m: f"{m.group(1)}{m.group(2)}" if (root / m.group(2)).is_file() else m.group(0),
                            markdown)
