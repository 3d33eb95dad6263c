#!/usr/bin/env python3
"""Measure the shape of the tree (docs/architecture.md).

  scripts/shape.py [--files N] [--functions N] [--includes] [ROOT]

Prints every source file of libcore/, tools/, tests/unit/ and tests/fuzz/
(.c .h .cpp) over N lines (default 600) and every function over N lines
(default 120), longest first. With --includes it prints instead the
include matrix of libcore/: for each directory, how many #include lines
name a header owned by each directory.

Method (good enough for this tree's C style, not a parser): a function
starts at a line that begins at column 0 with an identifier (a type or a
macro such as SPH_INLINE), has a '(' before any '=' or ';', and is followed,
on that line or a later one, by a '{' before any ';'; it ends at the next
line that begins with '}' at column 0. Its length counts both lines.
Lines are counted as `wc -l` counts them.

A header's owner is the directory of the file that defines the functions
it declares (lsph/X.h: the libcore file that defines lsph_* names declared
there at column 0); a local include ("state.h") is owned by the directory
that holds it: the including file's own, else the one other libcore
directory that has a file of that name (the run wing reads the core's
private headers, sph/state.h, through the build's include path); a header
that defines nothing (inline only) is owned by the directory named in
OWNER_HEADER_ONLY.
"""
import os
import re
import sys

DIRS = ["libcore", "tools", "tests/unit", "tests/fuzz"]
EXTS = (".c", ".h", ".cpp")
WINGS = ["top", "io", "geometry", "terrain", "source", "sph", "run", "report", "ensemble"]
# Inline-only public headers: who they belong to by what they hold.
OWNER_HEADER_ONLY = {"hydrostatic.h": "source", "material_values.h": "top",
                     # the controls, of which solver.h makes the core's struct
                     "run_controls.h": "sph"}

START = re.compile(r"^[A-Za-z_]")
NOT_START = re.compile(r"^(typedef|struct\s+\w+\s*\{|enum|union|extern\s+\"C\"\s*\{|namespace|using|template)")


def sources(root):
    for d in DIRS:
        for dirpath, _, names in os.walk(os.path.join(root, d)):
            for n in sorted(names):
                if n.endswith(EXTS):
                    p = os.path.join(dirpath, n)
                    yield os.path.relpath(p, root)


def read_lines(root, rel):
    with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as fh:
        text = fh.read()
    lines = text.split("\n")
    return lines[:-1] if text.endswith("\n") else lines


def functions(lines):
    """(name, first line, length) of each function in lines."""
    out = []
    i, n = 0, len(lines)
    while i < n:
        line = lines[i]
        if START.match(line) and not NOT_START.match(line) and "(" in line:
            head = line.split("(")[0]
            if "=" not in head and not line.rstrip().endswith(";"):
                # find the opening brace before any ';'
                j, opened = i, False
                while j < n:
                    t = lines[j]
                    if "{" in t:
                        opened = True
                        break
                    if t.rstrip().endswith(";"):
                        break
                    j += 1
                    if j - i > 12:
                        break
                if opened:
                    k = j
                    t = lines[j]
                    if not (t.count("{") == t.count("}") and t.rstrip().endswith("}")):
                        k = j + 1
                        while k < n and not lines[k].startswith("}"):
                            k += 1
                    m = re.search(r"([A-Za-z_]\w*)\s*\($", head + "(")
                    name = m.group(1) if m else head.strip()
                    out.append((name, i + 1, k - i + 1))
                    i = k + 1
                    continue
        i += 1
    return out


def shape(root, file_limit, fn_limit):
    files, fns = [], []
    for rel in sources(root):
        lines = read_lines(root, rel)
        if len(lines) > file_limit:
            files.append((len(lines), rel))
        for name, first, length in functions(lines):
            if length > fn_limit:
                fns.append((length, rel, first, name))
    print(f"files over {file_limit} lines: {len(files)}")
    for n, rel in sorted(files, reverse=True):
        print(f"  {n:5d}  {rel}")
    print(f"functions over {fn_limit} lines: {len(fns)}")
    for n, rel, first, name in sorted(fns, reverse=True):
        print(f"  {n:5d}  {rel}:{first}  {name}")


def wing_of(rel):
    parts = rel.split("/")
    if parts[0] != "libcore":
        return parts[0]
    if parts[1] == "include":
        return "include"
    return parts[1] if len(parts) > 2 else "top"


def header_owners(root):
    """lsph/X.h -> wing of the libcore file defining what X.h declares."""
    inc = os.path.join(root, "libcore", "include", "lsph")
    defs = {}
    for rel in sources(root):
        if not rel.startswith("libcore/") or rel.startswith("libcore/include/"):
            continue
        for line in read_lines(root, rel):
            if START.match(line):
                for name in re.findall(r"\b(lsph_\w+)\s*\(", line):
                    defs.setdefault(name, set()).add(wing_of(rel))
    owners = {}
    for h in sorted(os.listdir(inc)):
        text = open(os.path.join(inc, h), encoding="utf-8").read()
        wings = set()
        for name in set(re.findall(r"\b(lsph_\w+)\s*\(", text)):
            wings |= defs.get(name, set())
        owners[h] = "/".join(sorted(wings)) if wings else OWNER_HEADER_ONLY.get(h, "?")
    return owners


def includes(root):
    owners = header_owners(root)
    inc_re = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
    rows = WINGS + ["include", "tools"]
    local = {}  # a private header's name -> the libcore directories holding one
    for rel in sources(root):
        w = wing_of(rel)
        if rel.startswith("libcore/") and w not in ("include", "top"):
            local.setdefault(os.path.basename(rel), set()).add(w)
    count = {r: {} for r in rows}
    edges = []
    for rel in sources(root):
        w = wing_of(rel)
        if w not in count:
            continue
        for line in read_lines(root, rel):
            m = inc_re.match(line)
            if not m:
                continue
            target = m.group(1)
            if target.startswith("lsph/"):
                owner = owners.get(target[5:], "?")
            elif w == "tools":
                owner = "tools"
            elif "/" in target:  # generated, e.g. report/plots_config.h
                owner = target.split("/")[0]
            elif w in local.get(target, {w}):
                owner = w
            else:
                held = sorted(local[target])
                owner = held[0] if len(held) == 1 else "/".join(held)
            count[w][owner] = count[w].get(owner, 0) + 1
            if owner != w and owner != "top":
                edges.append((rel, target, owner))
    print("public header owners:")
    for h, o in owners.items():
        print(f"  {h:16s} {o}")
    cols = WINGS + ["tools"]
    print("include lines: row = including directory, column = owner of the header")
    print("  " + f"{'':8s}" + "".join(f"{c:>9s}" for c in cols))
    for r in rows:
        print("  " + f"{r:8s}" + "".join(f"{count[r].get(c, 0):9d}" for c in cols))
    print("includes of a header owned by another directory (not top):")
    for rel, target, owner in edges:
        if wing_of(rel) != "tools":
            print(f"  {rel} -> {target} ({owner})")


def main(argv):
    file_limit, fn_limit, inc, root = 600, 120, False, None
    args = list(argv)
    while args:
        a = args.pop(0)
        if a == "--files":
            file_limit = int(args.pop(0))
        elif a == "--functions":
            fn_limit = int(args.pop(0))
        elif a == "--includes":
            inc = True
        elif a in ("-h", "--help"):
            print(__doc__.strip())
            return 0
        else:
            root = a
    if root is None:
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    if inc:
        includes(root)
    else:
        shape(root, file_limit, fn_limit)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
