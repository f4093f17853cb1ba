#!/usr/bin/env python3
"""tools/make_colour_map.py CM_LISTED NAME > src/image/colour_map_NAME.inc

Writes a 256-entry colour map of matplotlib (CC0: Nathaniel Smith and Stefan van der Walt) as
a C++ table: the display-referred sRGB values as matplotlib lists them, one R, G, B row per
entry. CM_LISTED is matplotlib's _cm_listed.py, from Debian's python3-matplotlib, e.g.
  apt-get download python3-matplotlib && dpkg -x python3-matplotlib_*.deb m &&
  tools/make_colour_map.py m/usr/lib/python3/dist-packages/matplotlib/_cm_listed.py magma
"""
import ast
import re
import sys


def main(argv):
    if len(argv) != 3:
        print(__doc__.splitlines()[0], file=sys.stderr)
        return 2
    text = open(argv[1]).read()
    name = argv[2]
    m = re.search(r"_%s_data = (\[.*?\]\])" % re.escape(name), text, re.S)
    if not m:
        print(f"{argv[1]}: no _{name}_data", file=sys.stderr)
        return 1
    rows = ast.literal_eval(m.group(1))
    if len(rows) != 256 or any(len(r) != 3 for r in rows):
        print(f"{argv[1]}: _{name}_data is not 256 RGB rows", file=sys.stderr)
        return 1
    print(f"// matplotlib's {name} colour map (CC0, Nathaniel Smith and Stefan van der Walt), 256")
    print("// display-referred sRGB entries as listed in Debian's python3-matplotlib 3.6.3")
    print(f"// (_cm_listed.py). Made by tools/make_colour_map.py; do not edit.")
    print("// One entry a line, not reflowed, to the end of the file:")
    print("// clang-format off")
    for r in rows:
        print("{%sf, %sf, %sf}," % tuple(repr(float(v)) for v in r))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
