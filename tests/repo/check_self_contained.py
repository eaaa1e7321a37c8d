#!/usr/bin/env python3
"""Guard: the repository stands alone.

Fails (exit 1, one line per finding: file:line: what) when a tracked text file
  1. names a folder beside the checkout (a relative path that climbs out of the repository, the
     team's reference shelf, or ${PROJECT_SOURCE_DIR}/.. in CMake),
  2. names an absolute path of one machine (/work/..., /home/..., /root/..., /Users/..., /mnt/...,
     C:\\Users\\...), or
  3. names a Markdown document that is not in the tree (a `*.md` name, or a Markdown link target),
     or links to an anchor (`doc.md#anchor`) that the document does not define.

Usage:
  check_self_contained.py [ROOT]     check the tree at ROOT (default: the repository of this file)
  check_self_contained.py --self-test
                                     plant one offending file of each kind in a scratch copy of a
                                     small clean tree and require that each one is reported

Tracked files are listed by `git ls-files` when ROOT is a git work tree, otherwise every file
under ROOT except build trees and results that are not published.
"""
import os
import re
import subprocess
import sys
import tempfile

TEXT_SUFFIXES = {
    ".cpp", ".hpp", ".h", ".c", ".cc", ".py", ".sh", ".txt", ".cmake", ".md", ".yaml", ".yml",
    ".csv", ".json", ".in", ".cfg", ".toml", ".gitignore", "",
}
SKIP_DIRS = {".git", "build", "build-asan", "__pycache__"}

# 1. folders beside the checkout. The team's shelf is matched by name: from a deep folder,
#    "<up>/shared" may not climb out of the tree but still means the shelf beside it.
UP = r"\.\./"
SHELF = re.compile(UP + r"shared\b|(?<![\w-])shared/(data|seed|hooks)/")
CMAKE_UP = re.compile(r"(PROJECT|CMAKE)_SOURCE_DIR\}?/\.\.(/|\b)")
RELATIVE = re.compile(r"(?<![\w./-])((?:" + UP + r")+[\w.+-][\w./+-]*)")
# 2. absolute paths of one machine
ABSOLUTE = re.compile(r"(?<![\w.:/~-])(/(?:work|home|root|Users|mnt)/[\w.+-]+|[A-Z]:\\\\?Users\\)")
# 3. documents
MD_NAME = re.compile(r"(?<![\w/.-])([\w./-]*[A-Za-z0-9_]\.md)\b")
MD_LINK = re.compile(r"\]\(([^)\s]+)\)")
HEADING = re.compile(r"^#{1,6}\s+(.*?)\s*#*\s*$")
EXPLICIT_ANCHOR = re.compile(r"""\bid=["']([^"']+)["']""")


def anchors(path, cache={}):
    """Anchors a Markdown file defines: GitHub heading slugs and explicit id="..." attributes."""
    if path not in cache:
        found = set()
        with open(path, encoding="utf-8") as fh:
            for line in fh:
                found.update(EXPLICIT_ANCHOR.findall(line))
                m = HEADING.match(line)
                if m:
                    text = re.sub(r"[`*_]|\[([^\]]*)\]\([^)]*\)", lambda g: g.group(1) or "", m.group(1))
                    slug = re.sub(r"[^\w\- ]", "", text.strip().lower()).replace(" ", "-")
                    found.add(slug)
        cache[path] = found
    return cache[path]


def tracked_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], check=True,
                             capture_output=True).stdout
        files = [f for f in out.decode("utf-8", "replace").split("\0") if f]
        if files:
            return files
    except (OSError, subprocess.CalledProcessError):
        pass
    files = []
    for d, dirs, names in os.walk(root):
        rel = os.path.relpath(d, root)
        dirs[:] = [x for x in dirs if x not in SKIP_DIRS and not
                   (rel == "results" and x != "published")]
        files += [os.path.normpath(os.path.join(rel, n)) for n in names]
    return files


def is_text(path):
    _, ext = os.path.splitext(path)
    return ext in TEXT_SUFFIXES or os.path.basename(path) in {"run", "CMakeLists.txt"}


def check(root):
    root = os.path.realpath(root)
    files = tracked_files(root)
    tracked = set(files)
    md_basenames = {os.path.basename(f) for f in files if f.endswith(".md")}
    this = os.path.relpath(os.path.realpath(__file__), root)
    findings = []
    for rel in files:
        full = os.path.join(root, rel)
        if rel == this or not is_text(rel) or not os.path.isfile(full):
            continue
        try:
            with open(full, encoding="utf-8") as fh:
                lines = fh.read().splitlines()
        except UnicodeDecodeError:
            continue
        here = os.path.dirname(full)
        for n, line in enumerate(lines, 1):
            where = f"{rel}:{n}"
            for m in SHELF.finditer(line):
                findings.append(f"{where}: names the reference shelf beside the checkout ({m.group(0)})")
            for m in CMAKE_UP.finditer(line):
                findings.append(f"{where}: names a folder beside the source tree ({m.group(0)})")
            for m in RELATIVE.finditer(line):
                target = os.path.realpath(os.path.join(here, m.group(1)))
                if os.path.commonpath([target, root]) != root:
                    findings.append(f"{where}: relative path leaves the repository ({m.group(1)})")
            for m in ABSOLUTE.finditer(line):
                findings.append(f"{where}: absolute path of one machine ({m.group(1)})")
            for m in MD_NAME.finditer(line):
                name = m.group(1)
                candidates = [os.path.normpath(os.path.join(os.path.dirname(rel), name)),
                              os.path.normpath(name.lstrip("/"))]
                if not (any(c in tracked for c in candidates) or
                        ("/" not in name and name in md_basenames)):
                    findings.append(f"{where}: names a document that is not in the tree ({name})")
            if rel.endswith(".md"):
                for m in MD_LINK.finditer(line):
                    target, _, anchor = m.group(1).partition("#")
                    if re.match(r"^[a-z]+:", target):
                        continue
                    path = (os.path.normpath(os.path.join(os.path.dirname(rel), target))
                            if target else rel)
                    if not (path in tracked or os.path.isdir(os.path.join(root, path))):
                        findings.append(f"{where}: link to a file that is not in the tree ({target})")
                    elif anchor and path.endswith(".md") and \
                            anchor not in anchors(os.path.join(root, path)):
                        findings.append(f"{where}: link to an anchor that {path} does not define "
                                        f"(#{anchor})")
    return findings


def self_test():
    """Each planted reference must be found; the clean tree must pass."""
    up = ".." + "/"
    plants = {
        "shelf": ("tests/a_test.cpp", "// data: " + up + "shared" + "/data/x.csv\n"),
        "cmake": ("tests/CMakeLists.txt", "set(D ${PROJECT_SOURCE_DIR}/" + ".." + "/elsewhere)\n"),
        "relative": ("studies/case.yaml", "file: " + up + up + "other/table.csv\n"),
        "absolute": ("solver/x.hpp", "/// see /" + "home/alice/notes.txt\n"),
        "document": ("solver/y.hpp", "/// see NOTES_" + "ELSEWHERE.md section 2\n"),
        "link": ("README.md", "![plot](results/" + "missing.png)\n"),
        "anchor": ("README.md", "[case](docs/theory.md#" + "no-such-section)\n"),
        "own anchor": ("docs/theory.md", "see [above](#" + "nowhere)\n"),
    }
    clean = {
        "README.md": "# t\nSee [docs](docs/theory.md), [kernels](docs/theory.md#11-flat-panels),\n"
                     "[S3](docs/theory.md#s3) and studies/README.md.\n",
        "docs/theory.md": "# theory\n## 1.1 Flat panels\n<a id=\"s3\"></a>\n[up](#theory)\n",
        "studies/README.md": "cases in `cases/`; ../studies/README.md\n",
        "studies/case.yaml": "reference_csv: ../data/ref.csv\n",
        "studies/data/ref.csv": "# header\n",
        "tests/CMakeLists.txt": "set(D ${PROJECT_SOURCE_DIR}/studies/data)\n",
        "solver/x.hpp": "/// std::make_shared, shared nodes; docs/theory.md 5.1\n",
        "solver/y.hpp": "/// nothing here\n",
        "tests/a_test.cpp": "// studies/data/ref.csv\n",
    }
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        def write(tree):
            for rel, text in tree.items():
                path = os.path.join(tmp, rel)
                os.makedirs(os.path.dirname(path), exist_ok=True)
                with open(path, "w", encoding="utf-8") as fh:
                    fh.write(text)
        write(clean)
        found = check(tmp)
        if found:
            print("self-test: the clean tree was reported:\n  " + "\n  ".join(found))
            failures += 1
        for kind, (rel, text) in plants.items():
            write(clean)
            write({rel: clean.get(rel, "") + text})
            found = check(tmp)
            if not any(f.startswith(rel + ":") for f in found):
                print(f"self-test: planted {kind} reference in {rel} was not reported")
                failures += 1
            else:
                print(f"self-test: planted {kind} reference reported: {found[0]}")
    print("self-test " + ("failed" if failures else "passed"))
    return 1 if failures else 0


def main(argv):
    if len(argv) > 1 and argv[1] == "--self-test":
        return self_test()
    root = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
    findings = check(root)
    for f in findings:
        print(f)
    print(f"{len(findings)} reference(s) outside the repository" if findings else
          "the repository stands alone: no reference outside the tree")
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
