#!/usr/bin/python3
"""Fails when the project cites a document, file or section that does not exist, or anything outside the
repository: every citation must lead a reader to something in this repository.

    check_citations.py [REPO]        REPO: the repository's root (default: the one this script is in)

Scans the text files git tracks or would add (`git ls-files --cached --others --exclude-standard`: the tree as
it would be committed, build outputs excluded) and checks:

  (a) the design record: `docs/design.md N` or `N.M` (also `N, M`, `N-M`, `N and M`) must name a numbered
      heading of docs/design.md, and its headings must be numbered once each; the record cited without its
      folder (a file that is not in the repository) is an error everywhere but in the record itself.
  (b) repository paths: a token that starts with a top-level folder of the repository (`docs/hostsim.md`,
      `tests/target/runner.hpp`, `hostsim/sim/`) must exist, from the root or from the citing file's folder;
      a glob (`missions/*.toml`) must match something; placeholders (`<name>`, `{a,b}`, `...`, an all-capitals
      component such as `NAME.toml`) are skipped. Headers: `srpctl/DIR/NAME.hpp` must be the tail of a
      repository file and a bare `NAME.hpp` the name of one, except the headers the build generates. Markdown
      links must lead to a file or folder.
  (c) the outside: a `../` path that leaves the repository (one that stays inside must exist), or an
      absolute path into a user's or a machine's own folders (OUTSIDE_ROOTS).

Prints FILE:LINE: WHAT for every failure and exits 1 if there is one, else prints a summary and exits 0.
Standard library only.
"""
import bisect
import fnmatch
import os
import posixpath
import re
import subprocess
import sys

RECORD = "docs/design.md"
# Absolute paths that belong to a machine or a user, never to the project: /ROOT/... for these roots.
# (System paths the tools use, such as the interpreter under /usr/bin or /dev/null, are not citations.)
OUTSIDE_ROOTS = ("work", "home", "root", "mnt", "media", "srv", "scratch", "shared", "Users")
# Headers made by the build, not stored: the generated tables of every mission (srpctl/gains/NAME.hpp,
# NAME.hpp), the programs' view of them (srpctl/mission.hpp), hostsim's SIL sources (sil.hpp).
GENERATED_HEADER_PREFIXES = ("srpctl/gains/",)
GENERATED_HEADERS = {"srpctl/mission.hpp", "mission.hpp", "sil.hpp"}
# Folders whose files are data, not text to read for citations (make bench's captures hold the machine's paths).
SKIPPED_FOLDERS = ("tests/fuzz/corpus/", "bench/results/captured/")

PATH_CHAR = r"[\w.\-/<>*…+]"
BRACES = r"\{[^}\s]*\}"
NUMBER = r"\d+(?:\.\d+)*"
# Not preceded by a character that would make the match the middle of a longer path or of code
# (`${DIR}/tests/...`, `$here/../..`, `<bin>/../include`, `.../x`).
NOT_IN_PATH = r"(?<![\w.\-/$}{@%~\\])"
RECORD_CITATION = re.compile(NOT_IN_PATH + r"(docs/)?design\.md\b")
SECTION_AFTER = re.compile(r"(?:\s*§\s*|\s+sections?\s+|\s+)(" + NUMBER + r")")
MORE_SECTIONS = re.compile(r"\s*(?:,|-|–|\band\b)\s*(" + NUMBER + r")(?![\w-])")
HEADING = re.compile(r"^#{1,6}\s+(" + NUMBER + r")\.?\s", re.M)
INCLUDE_PATH = re.compile(NOT_IN_PATH + r"(srpctl/[\w./\-]+\.(?:hpp|h))\b")
BARE_HEADER = re.compile(NOT_IN_PATH + r"([A-Za-z_][\w\-]*\.hpp)\b(?![\w/\-])")
MARKDOWN_LINK = re.compile(r"\]\(([^)\s]+)\)")
PARENT_PATH = re.compile(NOT_IN_PATH + r"((?:\.\./)+" + PATH_CHAR + r"*)")
OUTSIDE_PATH = re.compile(NOT_IN_PATH + r"(/(?:" + "|".join(OUTSIDE_ROOTS) + r")(?:/" + PATH_CHAR + r"*)?)(?![\w])")
PLACEHOLDER_COMPONENT = re.compile(r"^[A-Z][A-Z0-9_]*$")


def listed_files(root):
    """The repository's files as git would commit them; without git, every file outside build outputs."""
    try:
        out = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"], cwd=root,
                             capture_output=True, check=True).stdout.decode("utf-8")
        names = [n for n in out.split("\0") if n]
    except (OSError, subprocess.CalledProcessError):
        names = []
        for folder, subfolders, files in os.walk(root):
            rel = os.path.relpath(folder, root)
            subfolders[:] = [d for d in subfolders if not (rel == "." and d in (".git", "build", "out"))]
            names += [posixpath.normpath(posixpath.join(rel.replace(os.sep, "/"), f)) for f in files]
    return sorted(n for n in set(names) if os.path.isfile(os.path.join(root, n)))


def text_of(path):
    with open(path, "rb") as f:
        data = f.read()
    if b"\0" in data[:8192]:
        return None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return None


class Repository:
    def __init__(self, root):
        self.root = root
        self.files = listed_files(root)
        self.file_set = set(self.files)
        self.folders = {""}
        for f in self.files:
            parts = f.split("/")[:-1]
            for i in range(1, len(parts) + 1):
                self.folders.add("/".join(parts[:i]))
        self.top_folders = sorted({f.split("/")[0] for f in self.files if "/" in f})
        self.basenames = {posixpath.basename(f) for f in self.files}
        generated = {posixpath.splitext(posixpath.basename(f))[0].replace("-", "_") + ".hpp"
                     for f in self.files if f.endswith(".toml")}  # a mission's tables: NAME.hpp
        self.generated_headers = GENERATED_HEADERS | generated
        tops = "|".join(re.escape(t) for t in self.top_folders)
        # A path from the root: one of the top-level folders, then path characters and {a,b} alternatives.
        self.path_token = re.compile(NOT_IN_PATH + r"(?:\./)?((?:" + tops + r")/(?:" + PATH_CHAR + "|" + BRACES
                                     + r")*)")

    def exists(self, path, folder_only=False):
        path = posixpath.normpath(path)
        return path in self.folders or (not folder_only and path in self.file_set)

    def matches(self, pattern):
        return any(fnmatch.fnmatchcase(p, pattern) for p in self.file_set | self.folders)

    def header_exists(self, name):
        return any(f == name or f.endswith("/" + name) or f.endswith("/" + name + ".in") for f in self.files)


def record_sections(repo):
    """The section numbers of docs/design.md's headings, and the failures of its numbering."""
    if RECORD not in repo.file_set:
        return set(), [f"{RECORD}: missing: every citation of it is dangling"]
    numbers = HEADING.findall(text_of(os.path.join(repo.root, RECORD)) or "")
    duplicates = sorted({n for n in numbers if numbers.count(n) > 1})
    return set(numbers), [f"{RECORD}: section {n} is numbered more than once" for n in duplicates]


def is_placeholder(path):
    if any(mark in path for mark in ("<", ">", "{", "}", "...", "…")):
        return True
    return any(PLACEHOLDER_COMPONENT.match(posixpath.splitext(c)[0]) for c in path.split("/") if c)


def check_file(repo, name, text, sections, report):
    line_starts = [0] + [i + 1 for i, c in enumerate(text) if c == "\n"]
    folder = posixpath.dirname(name)

    def fail(offset, what):
        report(f"{name}:{bisect.bisect_right(line_starts, offset)}: {what}")

    def exists_here(path, folder_only=False):
        return repo.exists(path, folder_only) or repo.exists(posixpath.join(folder, path), folder_only)

    # (a) the design record and its sections.
    for m in RECORD_CITATION.finditer(text):
        if not m.group(1):
            if name != RECORD:
                fail(m.start(), f"cites {m.group(0)}, which is not in the repository; cite {RECORD}")
            continue
        s = SECTION_AFTER.match(text, m.end())
        if not s:
            continue
        cited, end = [s.group(1)], s.end()
        while (more := MORE_SECTIONS.match(text, end)):
            cited.append(more.group(1))
            end = more.end()
        for number in cited:
            if number not in sections:
                fail(m.start(), f"cites {RECORD} {number}: no such section")

    # (b) paths into the repository.
    for m in repo.path_token.finditer(text):
        path = m.group(1).rstrip(".")
        if is_placeholder(path):
            continue
        if "*" in path:
            if not repo.matches(path.rstrip("/")) and not repo.matches(posixpath.join(folder, path.rstrip("/"))):
                fail(m.start(1), f"{path}: matches no file")
            continue
        if not exists_here(path.rstrip("/"), folder_only=path.endswith("/")):
            fail(m.start(1), f"{path}: no such {'folder' if path.endswith('/') else 'file'}")
    for m in INCLUDE_PATH.finditer(text):
        header = m.group(1)
        if header.startswith(GENERATED_HEADER_PREFIXES) or header in repo.generated_headers or is_placeholder(header):
            continue
        if not repo.header_exists(header):
            fail(m.start(1), f"{header}: no such header")
    for m in BARE_HEADER.finditer(text):
        header = m.group(1)
        if is_placeholder(header) or header in repo.basenames or header in repo.generated_headers:
            continue
        if not repo.header_exists(header):
            fail(m.start(1), f"{header}: no such header")
    if name.endswith(".md"):
        for m in MARKDOWN_LINK.finditer(text):
            target = m.group(1).split("#")[0]
            if not target or re.match(r"^[a-z]+:", target) or is_placeholder(target):
                continue
            if not exists_here(target.rstrip("/")):
                fail(m.start(1), f"link to {target}: no such file")

    # (c) the outside.
    for m in PARENT_PATH.finditer(text):
        path = m.group(1).rstrip(".")
        resolved = posixpath.normpath(posixpath.join(folder, path))
        if resolved == ".." or resolved.startswith("../"):
            fail(m.start(1), f"{path}: a path outside the repository")
        elif not is_placeholder(path) and "*" not in path and not repo.exists(resolved):
            fail(m.start(1), f"{path}: no such file or folder")
    for m in OUTSIDE_PATH.finditer(text):
        fail(m.start(1), f"{m.group(1)}: a path outside the repository")


def main(argv):
    root = os.path.abspath(argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
    repo = Repository(root)
    sections, failures = record_sections(repo)
    scanned = 0
    for name in repo.files:
        if name.startswith(SKIPPED_FOLDERS):
            continue
        text = text_of(os.path.join(root, name))
        if text is None:
            continue
        scanned += 1
        check_file(repo, name, text, sections, failures.append)
    for failure in failures:
        print(failure)
    if failures:
        print(f"check_citations: {len(failures)} dangling citation(s) in {scanned} files")
        return 1
    print(f"check_citations: {scanned} files, every citation resolves ({len(sections)} sections in {RECORD})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
