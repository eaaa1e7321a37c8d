#!/usr/bin/env python3
"""The module graph stays as docs/architecture.md draws it.

Checks, over every tracked .cpp/.hpp outside tests/:
  1. includes point down the layers only (core <- parametrization <- solver <- optimizer <- studies,
     docs/conventions.md 9.1): a folder includes only folders of its own or a lower layer, and no
     two folders include each other;
  2. solver/bem and solver/fem do not include each other; they meet only in solver/coupling;
  3. optimizer/ includes nothing from solver/bem or solver/fem directly (it reaches the solvers
     through solver/coupling/propeller_evaluation.hpp);
  4. studies/config includes no solver and no optimizer header but their option headers
     (solver/*/*_options.hpp, optimizer/*/*_options.hpp: structs with in-class defaults, no code),
     and an option header includes no solver or optimizer header but other option headers, so the
     configuration links no solver;
  5. the BEM's internal shaft speed kSolverRps is named only inside solver/bem;
  6. no source file is longer than 600 lines.
Prints every violation with file:line and exits 1 when there is one.

    python3 tests/repo/check_layers.py [ROOT]
    python3 tests/repo/check_layers.py --self-test   # the checks find planted violations
"""
import os
import re
import shutil
import sys
import tempfile

MAX_LINES = 600
SOURCE_DIRS = ("parametrization", "solver", "optimizer", "studies")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def layer(folder):
    """Rank of a folder in the layer order (lower = more basic)."""
    if folder.startswith("parametrization/core"):
        return 0
    if folder.startswith("parametrization"):
        return 1
    if folder.startswith("solver/coupling"):
        return 3
    if folder.startswith("solver"):
        return 2
    if folder.startswith("optimizer/core"):
        return 4
    if folder.startswith("optimizer"):
        return 5
    if folder.startswith("studies/config"):
        return 6
    if folder.startswith("studies"):
        return 7
    return None


def sources(root):
    for top in SOURCE_DIRS:
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if name.endswith((".cpp", ".hpp")):
                    path = os.path.join(dirpath, name)
                    yield os.path.relpath(path, root).replace(os.sep, "/")


def check(root):
    problems = []
    edges = {}
    for rel in sources(root):
        folder = os.path.dirname(rel)
        with open(os.path.join(root, rel), encoding="utf-8") as f:
            lines = f.read().split("\n")
        if len(lines) - 1 > MAX_LINES:
            problems.append(f"{rel}: {len(lines) - 1} lines (at most {MAX_LINES})")
        for number, line in enumerate(lines, 1):
            if "kSolverRps" in line and not folder.startswith("solver/bem"):
                problems.append(f"{rel}:{number}: kSolverRps outside solver/bem")
            m = INCLUDE.match(line)
            if not m:
                continue
            target = os.path.dirname(m.group(1))
            if rel.startswith(("solver", "optimizer")) and rel.endswith("_options.hpp") \
                    and target.startswith(("solver", "optimizer")) \
                    and not m.group(1).endswith("_options.hpp"):
                problems.append(f"{rel}:{number}: includes {m.group(1)} (an option header includes option headers only)")
            if not target or target == folder or layer(target) is None:
                continue
            edges.setdefault((folder, target), f"{rel}:{number}")
            where = f"{rel}:{number}: includes {m.group(1)}"
            if layer(target) > layer(folder):
                problems.append(f"{where} (a higher layer)")
            if folder.startswith("optimizer") and target in ("solver/bem", "solver/fem"):
                problems.append(f"{where} (the optimiser reaches the solvers through solver/coupling)")
            if {folder, target} == {"solver/bem", "solver/fem"}:
                problems.append(f"{where} (BEM and FEM meet only in solver/coupling)")
            option_header = target.startswith(("solver", "optimizer")) and m.group(1).endswith("_options.hpp")
            if folder == "studies/config" and target.startswith(("solver", "optimizer")) and not option_header:
                problems.append(f"{where} (the configuration links no solver)")

    for (a, b), where in sorted(edges.items()):
        if (b, a) in edges and a < b:
            problems.append(f"{a} and {b} include each other ({where}, {edges[(b, a)]})")
    return problems


def self_test():
    tmp = tempfile.mkdtemp()
    try:
        def write(rel, text):
            path = os.path.join(tmp, rel)
            os.makedirs(os.path.dirname(path), exist_ok=True)
            with open(path, "w", encoding="utf-8") as f:
                f.write(text)
        write("parametrization/core/a.hpp", '#include "parametrization/geometry/b.hpp"\n')
        write("parametrization/geometry/b.hpp", '#include "parametrization/core/a.hpp"\n')
        write("optimizer/propeller/c.cpp", '#include "solver/fem/assembler.hpp"\n')
        write("solver/fem/d.cpp", '#include "solver/bem/kernels.hpp"\n')
        write("studies/config/e.cpp", '#include "solver/bem/steady_solver.hpp"\n#include "solver/bem/bem_options.hpp"\n')
        write("solver/fem/h_options.hpp", '#include "solver/fem/assembler.hpp"\n')
        write("studies/config/i.cpp", '#include "solver/bem/bem_options.hpp"\n')
        write("solver/coupling/f.cpp", "constexpr double kSolverRps = 10.0;\n")
        write("studies/app/g.cpp", "int x;\n" * (MAX_LINES + 1))
        found = "\n".join(check(tmp))
        expected = ["a.hpp:1: includes parametrization/geometry/b.hpp (a higher layer)",
                    "include each other", "the optimiser reaches the solvers",
                    "BEM and FEM meet only", "e.cpp:1: includes solver/bem/steady_solver.hpp (the configuration links no solver)",
                    "an option header includes option headers only",
                    "f.cpp:1: kSolverRps outside solver/bem", f"g.cpp: {MAX_LINES + 1} lines"]
        missed = [e for e in expected if e not in found]
        if "i.cpp" in found:
            missed.append("(false alarm) studies/config may include an option header")
        for e in missed:
            print(f"self-test: the check missed: {e}")
        return 1 if missed else 0
    finally:
        shutil.rmtree(tmp)


def main():
    if len(sys.argv) > 1 and sys.argv[1] == "--self-test":
        return self_test()
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
    problems = check(os.path.abspath(root))
    for p in problems:
        print(p)
    print(f"check_layers: {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
