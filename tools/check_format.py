#!/usr/bin/env python3
"""tools/check_format.py CLANG_FORMAT SOURCE_DIR

Every C++ file of the tree (*.cpp, *.h, *.inc under include/, src/, tests/, studies/, ports/)
is as `clang-format` (the .clang-format at the top) would write it: docs/architecture.md's
"format with clang-format -i", held. Prints each file that is not, with the lines
clang-format would change, and exits 1; exit 0 when every file is clean. Generated
tables say `// clang-format off` (tools/make_colour_map.py).
"""
import pathlib
import re
import subprocess
import sys

FOLDERS = ("include", "src", "tests", "studies", "ports")
SUFFIXES = {".cpp", ".h", ".inc"}


def main(argv):
    if len(argv) != 3:
        print(__doc__.splitlines()[0], file=sys.stderr)
        return 2
    clang_format, root = argv[1], pathlib.Path(argv[2])
    files = sorted(p for d in FOLDERS for p in (root / d).rglob("*")
                   if p.suffix in SUFFIXES and p.is_file())
    if not files:
        print(f"check_format: no C++ files under {root}")
        return 1
    # One process for every file: --dry-run --Werror names each change as FILE:LINE:COL.
    r = subprocess.run([clang_format, "--style=file", "--dry-run", "--Werror", *map(str, files)],
                       capture_output=True, text=True)
    found = {}
    for line in r.stderr.splitlines():
        m = re.match(r"^(.+?):(\d+):\d+: (?:error|warning): ", line)
        if m:
            found.setdefault(m.group(1), []).append(int(m.group(2)))
    if r.returncode != 0 and not found:
        print(f"check_format: clang-format failed: {r.stderr.strip()[:500]}")
        return 1
    for name, lines in sorted(found.items()):
        shown = ", ".join(map(str, sorted(set(lines))[:8]))
        print(f"{pathlib.Path(name).relative_to(root)}: not clang-format clean at lines {shown} "
              "(`clang-format -i` it)")
    bad = len(found)
    print(f"check_format: {len(files)} files, {bad} not clean")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
