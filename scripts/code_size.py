#!/usr/bin/env python3
"""Files over 400 lines, functions over 80 lines and signatures over 6 parameters under src/.

    python3 scripts/code_size.py

A reading aid, not a parser: a function is a line ending in ") {" (or "const {", "override {") that
closes at the brace matching it. docs/architecture.md says why the ones it lists stay as they are.
"""
import re
import sys
from pathlib import Path

MAX_FILE, MAX_FUNCTION, MAX_PARAMS = 400, 80, 6
OPENER = re.compile(r"^\s*[^#/\s].*\)\s*(const)?\s*(override|final|noexcept)?\s*(->\s*[\w:<>]+)?\s*\{\s*$")
CONTROL = re.compile(r"^\s*(if|for|while|switch|catch|else|do)\b|^\s*\}|\]\s*\(|=\s*\[|^\s*\[")


def parameters(signature):
    """Top-level commas of the outermost parameter list + 1 (0 for "()")."""
    start = signature.find("(")
    depth, count, seen = 0, 0, False
    for ch in signature[start:]:
        if ch in "(<[{":
            depth += 1
        elif ch in ")>]}":
            depth -= 1
            if depth == 0:
                break
        elif ch == "," and depth == 1:
            count += 1
        elif depth >= 1 and not ch.isspace():
            seen = True
    return count + 1 if seen else 0


def functions(lines):
    """(first line, length, parameters, name) of each function definition."""
    out = []
    i = 0
    while i < len(lines):
        line = lines[i]
        if OPENER.match(line) and not CONTROL.search(line):
            # The signature may start on earlier lines: walk back to the line that opens its "(".
            j, sig = i, line
            while sig.count("(") > sig.count(")") or (j > 0 and sig.count("(") < sig.count(")")):
                j -= 1
                sig = lines[j] + sig
            depth, k = 0, i
            while k < len(lines):
                depth += lines[k].count("{") - lines[k].count("}")
                if depth <= 0:
                    break
                k += 1
            name = re.search(r"([\w:~]+)\s*\(", sig)
            out.append((j + 1, k - j + 1, parameters(sig), name.group(1) if name else "?"))
        i += 1
    return out


def main():
    src = Path(__file__).resolve().parent.parent / "src"
    found = 0
    for path in sorted(src.rglob("*")):
        if path.suffix not in (".h", ".cpp"):
            continue
        lines = path.read_text(errors="replace").splitlines()
        rel = path.relative_to(src.parent)
        if len(lines) > MAX_FILE:
            print(f"{rel}: {len(lines)} lines (over {MAX_FILE})")
            found += 1
        for first, length, params, name in functions(lines):
            if length > MAX_FUNCTION:
                print(f"{rel}:{first}: {name}: {length} lines (over {MAX_FUNCTION})")
                found += 1
            if params > MAX_PARAMS:
                print(f"{rel}:{first}: {name}: {params} parameters (over {MAX_PARAMS})")
                found += 1
    print(f"{found} over the aims")
    return 0


if __name__ == "__main__":
    sys.exit(main())
