#!/usr/bin/env python3
"""List the longest C++ functions of the tree (lines from the signature to the closing brace).

Usage: python3 scripts/function_lengths.py [--top N] [dirs...]   (default: core optim studies app)

A heuristic for this repository's style (clang-format, Google): a function definition starts
at column 0 (namespaces are not indented) with a line that is not a comment, a preprocessor
line or a type/namespace opener, and its body is the brace block that follows; lambdas and
member functions defined inside a class body count as part of their enclosing block.
Braces inside string and character literals and comments are ignored.
"""
import argparse
import os
import re

OPENERS = re.compile(r"^(namespace|class|struct|enum|union|extern|template\s*<[^>]*>\s*(class|struct))\b")


def strip_code(text):
    """The text with comments and string/char literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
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
            end = text.find(")" + (m.group(1) if m else "") + '"', i)
            j = n if end < 0 else end + len(m.group(1) if m else "") + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    lines = strip_code(open(path, encoding="utf-8", errors="replace").read()).split("\n")
    result, i = [], 0
    while i < len(lines):
        line = lines[i]
        starts = line[:1] not in ("", " ", "#", "}", "{", "\t") and not OPENERS.match(line)
        if starts and "(" in line:
            # The signature runs until '{' (a definition) or ';' (a declaration).
            j, sig = i, ""
            while j < len(lines):
                sig += lines[j]
                if "{" in lines[j] or ";" in lines[j]:
                    break
                j += 1
            if j < len(lines) and "{" in lines[j] and (";" not in sig or sig.find("{") < sig.find(";")):
                depth, k = 0, j
                while k < len(lines):
                    depth += lines[k].count("{") - lines[k].count("}")
                    if depth <= 0:
                        break
                    k += 1
                name = re.sub(r"\s+", " ", sig.split("(")[0]).strip().split(" ")[-1]
                result.append((k - i + 1, f"{path}:{i + 1}", name))
                i = k + 1
                continue
        i += 1
    return result


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--top", type=int, default=10)
    ap.add_argument("dirs", nargs="*", default=["core", "optim", "studies", "app"])
    a = ap.parse_args()
    found = []
    for d in a.dirs:
        for root, _, files in os.walk(d):
            for f in files:
                if f.endswith(".cpp") or f.endswith(".h"):
                    found += functions(os.path.join(root, f))
    for length, where, name in sorted(found, reverse=True)[: a.top]:
        print(f"{length:5d}  {name}  {where}")


if __name__ == "__main__":
    main()
