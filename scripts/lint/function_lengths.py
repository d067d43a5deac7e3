#!/usr/bin/env python3
"""Lists the functions of egotask's C++ sources longer than a limit.

A function is a brace block opened outside any other function whose header
(the text since the previous ';', '{' or '}') has a parameter list. Lambdas
and local classes count towards the function they are in. The count is the
lines from the header's first line to the closing brace.

  scripts/lint/function_lengths.py [--max 120] [--allow NAME ...] [PATH ...]

Exits 1 when a function that is not allowed is over the limit.
"""
import argparse
import pathlib
import re
import sys

ROOTS = ["core", "datasets", "tasks", "apps", "tests", "fuzz"]
CONTROL = {"if", "for", "while", "switch", "catch", "do", "else", "return"}


def strip(text):
    """Comments, strings and character literals blanked, newlines kept."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            delim = ")" + (m.group(1) if m else "") + '"'
            j = text.find(delim, i)
            j = n if j < 0 else j + len(delim)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and (text[i - 1].isalnum()):  # digit separator 1'000
                out.append(" ")
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """(name, first line, length) of each top-level function body."""
    text = strip(path.read_text(errors="replace"))
    result = []
    stack = []  # True where the block is a function body (or inside one)
    header_start = 0
    for i, c in enumerate(text):
        if c == "{":
            inside = bool(stack) and stack[-1][0]
            if inside:
                stack.append((True, None, 0))
            else:
                header = text[header_start:i]
                is_function = False
                name = None
                m = re.search(r"([~\w:<>=!+\-*/\[\]]+)\s*\((?:[^()]|\([^()]*\))*\)[^(){}]*$", header)
                if m and not re.search(r"\b(class|struct|namespace|enum|union)\b[^()]*$", header[: m.start()] + " "):
                    name = m.group(1).split("::")[-1] if m.group(1) else None
                    if name not in CONTROL and not header.strip().endswith("="):
                        is_function = True
                start_line = text.count("\n", 0, header_start + len(header) - len(header.lstrip())) + 1
                stack.append((is_function, name, start_line))
            header_start = i + 1
        elif c == "}":
            if stack:
                is_function, name, start_line = stack.pop()
                if is_function and (not stack or not stack[-1][0]):
                    end_line = text.count("\n", 0, i) + 1
                    result.append((name, start_line, end_line - start_line + 1))
            header_start = i + 1
        elif c == ";":
            if not (stack and stack[-1][0]):
                header_start = i + 1
    return result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max", type=int, default=120, help="longest allowed function [lines]")
    parser.add_argument("--allow", nargs="*", default=[], help="function names exempt (hot pixel loops)")
    parser.add_argument("paths", nargs="*", help="files or folders (default: the source folders)")
    args = parser.parse_args()
    root = pathlib.Path(__file__).resolve().parents[2]
    paths = [pathlib.Path(p) for p in args.paths] or [root / r for r in ROOTS]
    files = []
    for p in paths:
        files += sorted(p.rglob("*")) if p.is_dir() else [p]
    over = []
    for f in files:
        if f.suffix not in (".cc", ".h"):
            continue
        for name, line, length in functions(f):
            if length > args.max:
                over.append((length, f, line, name))
    failed = False
    for length, f, line, name in sorted(over, reverse=True):
        allowed = name in args.allow
        failed |= not allowed
        rel = f.resolve().relative_to(root) if f.resolve().is_relative_to(root) else f
        print(f"{length:5d} {rel}:{line} {name}{' (allowed)' if allowed else ''}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
