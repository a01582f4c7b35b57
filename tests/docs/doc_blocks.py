"""Turns the code blocks of a docs/ page into a program, so that CI compiles
and runs every example the manual shows.

    doc_blocks.py cpp PAGE.md OUT.cc [SETUP.cc]   write the C++ program
    doc_blocks.py python PAGE.md                 run the Python blocks

C++: the page's ```c++ / ```cpp blocks, in order, make one program. Top-level
declarations (#include, struct, class, template, namespace, using aliases
and the comments just above them) go to file scope; every other line goes
into main(), after SETUP (the setup a page assumes, such as a `problem`
built on an earlier page). Nothing is written when the page has no C++.

Python: the page's ```python blocks run as one script in a fresh folder in
which `scenarios` is the repository's scenarios folder. Exit status: the
script's.
"""

import os
import pathlib
import re
import subprocess
import sys
import tempfile

FENCE = re.compile(r"^```\s*([A-Za-z+]*)\s*$")
DECLARATION = re.compile(r"^(struct|class|template|namespace|enum)\b|^using \w+ =")
PRELUDE = """// Generated from {page} by tests/docs/doc_blocks.py; do not edit.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <vigil/vigil.h>
"""


def blocks(page, languages):
    """The bodies of the page's fenced blocks in one of `languages`."""
    found, current = [], None
    for line in pathlib.Path(page).read_text().splitlines():
        fence = FENCE.match(line)
        if fence and current is None:
            current = [] if fence.group(1) in languages else False
        elif fence:
            if current is not False:
                found.append(current)
            current = None
        elif current:
            current.append(line)
        elif current == []:
            current.append(line)
    return found


def declaration_end(lines, start):
    """Index after the top-level declaration that starts at lines[start]."""
    if lines[start].startswith("using "):
        end = start
        while not lines[end].rstrip().endswith(";"):
            end += 1
        return end + 1
    end = start
    while not (lines[end].startswith("}") or
               (end == start and lines[end].rstrip().endswith(("};", ";")))):
        end += 1
    return end + 1


def split_cpp(lines):
    """(includes, declarations, statements) of one block."""
    includes, declarations, statements, comments = [], [], [], []
    i = 0
    while i < len(lines):
        line = lines[i]
        if line.startswith("#include"):
            includes.append(line)
            i += 1
        elif line.startswith("//"):
            comments.append(line)
            i += 1
        elif DECLARATION.match(line):
            end = declaration_end(lines, i)
            declarations += comments + lines[i:end] + [""]
            comments, i = [], end
        else:
            statements += comments + [line]
            comments, i = [], i + 1
    return includes, declarations, statements + comments


def write_cpp(page, out, setup):
    parts = [split_cpp(block) for block in blocks(page, {"c++", "cpp"})]
    if not parts:
        return
    includes = [line for part in parts for line in part[0]]
    declarations = [line for part in parts for line in part[1]]
    statements = [line for part in parts for line in part[2]]
    setup_lines = pathlib.Path(setup).read_text().splitlines() if setup else []
    text = PRELUDE.format(page=pathlib.Path(page).name)
    text += "\n".join(includes + [""] + declarations)
    text += "\nint main() {\n"
    text += "\n".join("  " + line for line in setup_lines + statements)
    text += "\n  return 0;\n}\n"
    pathlib.Path(out).write_text(text)


def run_python(page):
    script = "\n\n".join("\n".join(b) for b in blocks(page, {"python"}))
    if not script:
        return 0
    source = pathlib.Path(page).resolve().parents[1]
    with tempfile.TemporaryDirectory() as folder:
        os.symlink(source / "scenarios", pathlib.Path(folder) / "scenarios")
        return subprocess.run([sys.executable, "-c", script],
                              cwd=folder).returncode


def main(argv):
    if len(argv) >= 3 and argv[0] == "cpp":
        write_cpp(argv[1], argv[2], argv[3] if len(argv) > 3 else None)
        return 0
    if len(argv) == 2 and argv[0] == "python":
        return run_python(argv[1])
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
