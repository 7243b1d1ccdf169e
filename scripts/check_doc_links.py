#!/usr/bin/python3
"""Checks that the documentation's links and the citations of its pages resolve (ctest: test_doc_links).

* Every relative markdown link `[text](target)` in README.md, CHANGELOG.md, DEVELOPERS.md and
  docs/**/*.md names an existing file or directory, relative to the page that holds it (an
  `#anchor` is cut off; links with a scheme, such as https:, and pure anchors are skipped).
* Every path `docs/<folder>/<name>.md` or `.png` cited in a source, script, build, interface
  or documentation file of the repository exists (relative to the repository root).
* Every page cited by its bare name (`DRIFT_METHODS.md`, upper case) exists somewhere in the
  repository, so a reader can find it.

test_documentation_references (a gtest) checks the quoted tests and figures and the flat docs/
paths; this script covers the pages' own folders. Standard library only.

usage: scripts/check_doc_links.py [--root DIR]
"""
import argparse
import os
import re
import sys

SKIPPED_DIRECTORIES = {".git", "build", "out", "__pycache__"}
QUOTING_EXTENSIONS = {".cpp", ".hpp", ".h", ".py", ".sh", ".md", ".txt", ".launch", ".test", ".msg", ".srv",
                      ".yaml", ".cfg", ".xml", ".cmake", ".csv"}
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")
DOCS_PATH = re.compile(r"(?<![\w./-])(docs/[A-Za-z0-9_./-]+\.(?:md|png))\b")
BARE_PAGE = re.compile(r"(?<![\w./-])([A-Z][A-Z0-9_]*\.md)\b")
PLACEHOLDERS = {"NAME.md"}  # a pattern's name in a comment, not a page


def skipped(name):
    return name in SKIPPED_DIRECTORIES or name.startswith("build-")


def repository_files(root):
    for directory, subdirectories, files in os.walk(root):
        subdirectories[:] = sorted(d for d in subdirectories if not skipped(d))
        for name in sorted(files):
            yield os.path.join(directory, name)


def read_lines(path):
    try:
        with open(path, encoding="utf-8") as f:
            return f.read().splitlines()
    except (UnicodeDecodeError, OSError):
        return []


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    root = parser.parse_args().root
    files = list(repository_files(root))
    page_names = {os.path.basename(path) for path in files if path.endswith(".md")}
    pages = [os.path.join(root, name) for name in ("README.md", "CHANGELOG.md", "DEVELOPERS.md")]
    pages += [path for path in files if path.startswith(os.path.join(root, "docs") + os.sep) and path.endswith(".md")]
    failures = []
    links = 0
    for page in pages:
        if not os.path.exists(page):
            failures.append(f"{os.path.relpath(page, root)}: missing")
            continue
        for number, line in enumerate(read_lines(page), 1):
            for match in LINK.finditer(line):
                target = match.group(1).split("#", 1)[0]
                if not target or re.match(r"[A-Za-z][A-Za-z0-9+.-]*:", target):
                    continue
                links += 1
                if not os.path.exists(os.path.join(os.path.dirname(page), target)):
                    failures.append(f"{os.path.relpath(page, root)}:{number}: link '{match.group(1)}' does not resolve")
    citations = 0
    for path in files:
        if os.path.splitext(path)[1] not in QUOTING_EXTENSIONS and os.path.basename(path) != "run":
            continue
        for number, line in enumerate(read_lines(path), 1):
            for match in DOCS_PATH.finditer(line):
                citations += 1
                if not os.path.exists(os.path.join(root, match.group(1))):
                    failures.append(f"{os.path.relpath(path, root)}:{number}: '{match.group(1)}' does not exist")
            for match in BARE_PAGE.finditer(line):
                citations += 1
                if match.group(1) not in page_names | PLACEHOLDERS:
                    failures.append(f"{os.path.relpath(path, root)}:{number}: no page named '{match.group(1)}'")
    for failure in failures:
        print(failure)
    print(f"{links} links in {len(pages)} pages and {citations} citations of pages checked, {len(failures)} broken")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
