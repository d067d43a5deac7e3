#!/usr/bin/env python3
"""The dependency table of docs/architecture.md, derived from the CMake files.

For every target made by `egotask_add_library` or `egotask_add_executable`
(tests are not listed), the table gives its folder and its direct
dependencies among egotask's own targets: the PUBLIC_DEPS, PRIVATE_DEPS or
DEPS of the call plus any later `target_link_libraries(name ...)`. The
CMake files are read from the top-level CMakeLists.txt through its
`add_subdirectory` calls, in order, so the rows follow the order in which
CMake defines the targets (lower layers first).

The rows between the two markers of docs/architecture.md

    <!-- dependency-table:begin ... -->
    <!-- dependency-table:end -->

are rewritten with `--write` and compared with `--check` (exit 1 and a
diff when they differ). The last column, "what it holds", is written by
hand: it is kept per target; a new target gets a placeholder that makes
`--check` fail until someone fills it in.

  scripts/lint/dependency_table.py --write   # after adding or changing a target
  scripts/lint/dependency_table.py --check   # what the ctest test runs
"""

import argparse
import difflib
import os
import re
import sys

BEGIN = "<!-- dependency-table:begin"
END = "<!-- dependency-table:end -->"
PLACEHOLDER = "TODO: say what it holds"
HEADER = [
    "| target | folder | depends on (ours) | what it holds |",
    "|---|---|---|---|",
]
# Keywords of the egotask_* helpers and of target_link_libraries: not targets.
KEYWORDS = {
    "SRCS", "PUBLIC_DEPS", "PRIVATE_DEPS", "DEPS", "LABELS", "TIMEOUT", "COST",
    "PUBLIC", "PRIVATE", "INTERFACE",
}
DEP_KEYWORDS = {"PUBLIC_DEPS", "PRIVATE_DEPS", "DEPS"}


class Target:
    def __init__(self, name, kind, folder):
        self.name = name
        self.kind = kind  # "library" or "executable"
        self.folder = folder
        self.deps = []  # names as written, ours or not, in order

    def add_deps(self, names):
        for name in names:
            if name not in self.deps:
                self.deps.append(name)


def strip_comments(text):
    """Removes `# ...` line comments (CMake's bracket comments are not used)."""
    lines = []
    for line in text.splitlines():
        out, quoted = [], False
        for ch in line:
            if ch == '"':
                quoted = not quoted
            if ch == "#" and not quoted:
                break
            out.append(ch)
        lines.append("".join(out))
    return "\n".join(lines)


def commands(text):
    """Yields (command name in lower case, list of argument tokens)."""
    text = strip_comments(text)
    for match in re.finditer(r"\b([A-Za-z_][A-Za-z0-9_]*)\s*\(", text):
        depth, i = 1, match.end()
        while i < len(text) and depth > 0:
            if text[i] == "(":
                depth += 1
            elif text[i] == ")":
                depth -= 1
            i += 1
        args = text[match.end():i - 1]
        tokens = [t.strip('"') for t in re.findall(r'"[^"]*"|[^\s()]+', args)]
        yield match.group(1).lower(), tokens


def deps_of_call(tokens):
    """The arguments after PUBLIC_DEPS, PRIVATE_DEPS or DEPS of a helper call."""
    deps, in_deps = [], False
    for token in tokens[1:]:
        if token in KEYWORDS:
            in_deps = token in DEP_KEYWORDS
        elif in_deps:
            deps.append(token)
    return deps


def read_targets(root):
    """The targets of the CMake tree at root, in the order CMake defines them."""
    targets = {}

    def visit(folder):
        path = os.path.join(root, folder, "CMakeLists.txt")
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for name, tokens in commands(text):
            if name == "add_subdirectory" and tokens:
                visit(os.path.normpath(os.path.join(folder, tokens[0])))
            elif name in ("egotask_add_library", "egotask_add_executable") and tokens:
                kind = "library" if name == "egotask_add_library" else "executable"
                target = Target(tokens[0], kind, folder)
                target.add_deps(deps_of_call(tokens))
                targets[target.name] = target
            elif name == "target_link_libraries" and tokens and tokens[0] in targets:
                targets[tokens[0]].add_deps([t for t in tokens[1:] if t not in KEYWORDS])

    visit(".")
    return list(targets.values())


def short_name(name):
    return name[len("ego_"):] if name.startswith("ego_") else name


def dependency_cells(targets):
    """{target name: (folder, "dep, dep" of our own targets or "—")}."""
    order = {t.name: i for i, t in enumerate(targets)}
    cells = {}
    for t in targets:
        ours = sorted((d for d in t.deps if d in order), key=order.get)
        deps = ", ".join(short_name(d) for d in ours) or "—"
        cells[t.name] = (t.folder, deps)
    return cells


def split_row(row):
    """The cells of a markdown table row; `\\|` inside a cell is kept."""
    cells = re.split(r"(?<!\\)\|", row.strip())
    return [c.strip() for c in cells[1:-1]]


def existing_texts(rows):
    """{target name: "what it holds" text} from the current table rows."""
    texts = {}
    for row in rows:
        cells = split_row(row)
        if len(cells) >= 4 and cells[0].startswith("`"):
            texts[cells[0].strip("`")] = cells[3]
    return texts


def table_rows(targets, texts):
    rows = list(HEADER)
    for name, (folder, deps) in dependency_cells(targets).items():
        text = texts.get(name) or PLACEHOLDER
        rows.append(f"| `{name}` | `{folder}` | {deps} | {text} |")
    return rows


def find_block(lines):
    """(first row index, end marker index) of the table between the markers."""
    begin = [i for i, l in enumerate(lines) if l.startswith(BEGIN)]
    end = [i for i, l in enumerate(lines) if l.strip() == END]
    if len(begin) != 1 or len(end) != 1 or end[0] < begin[0]:
        raise ValueError(f"expected one '{BEGIN} ...' line followed by one '{END}' line")
    return begin[0] + 1, end[0]


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--write", action="store_true", help="rewrite the table")
    mode.add_argument("--check", action="store_true", help="exit 1 if the table is stale")
    parser.add_argument("--root", default=os.path.normpath(os.path.join(here, "..", "..")),
                        help="the repository (default: the one holding this script)")
    parser.add_argument("--doc", help="the markdown file (default: ROOT/docs/architecture.md)")
    args = parser.parse_args(argv)
    doc = args.doc or os.path.join(args.root, "docs", "architecture.md")

    with open(doc, encoding="utf-8") as f:
        lines = f.read().split("\n")
    try:
        first, end = find_block(lines)
    except ValueError as e:
        print(f"{doc}: {e}", file=sys.stderr)
        return 1
    old = lines[first:end]
    new = table_rows(read_targets(args.root), existing_texts(old))
    todo = [split_row(r)[0] for r in new if PLACEHOLDER in r]

    if args.write:
        if new != old:
            with open(doc, "w", encoding="utf-8") as f:
                f.write("\n".join(lines[:first] + new + lines[end:]))
            print(f"{doc}: dependency table rewritten")
        for name in todo:
            print(f"{doc}: fill in what {name} holds", file=sys.stderr)
        return 0

    status = 0
    if new != old:
        sys.stdout.writelines(difflib.unified_diff(
            [l + "\n" for l in old], [l + "\n" for l in new],
            f"{doc} (as written)", "(from the CMake files)"))
        print(f"{doc}: the dependency table is stale: run {sys.argv[0]} --write",
              file=sys.stderr)
        status = 1
    for name in todo:
        print(f"{doc}: the dependency table does not say what {name} holds", file=sys.stderr)
        status = 1
    return status


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
