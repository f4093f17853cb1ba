#!/usr/bin/env python3
"""tests/raster/check_inlined.py LIBGLINT_RASTER.A -- the raster stage's hot files call none of the
helpers that issue 27's steps brought inline: coverage.cpp and fragment_batch.cpp no out-of-line
std::min, std::max, std::fill or std::fill_n (GCC does not inline a function defined before a
'#pragma GCC optimize' into code after it, so each file opens with its pragma, before every
include), fragment_batch.cpp no memset (a batch's padding lanes are not cleared: fragment_batch.h),
setup.cpp no nearbyint (snapping rounds with cvtss2si where SSE2 is there), and setup.cpp's
window_vertices neither outcode nor to_window (forced inline: one call each a vertex). Reads the
archive's relocations with objdump -dr; each named member must be there, so the check cannot pass
on a library it did not read. Exit 0 when clean, 1 naming each call, 2 on a usage error."""
import re
import subprocess
import sys

MIN_MAX_FILL = r"_ZSt3(min|max)I|_ZSt4fillI|_ZSt6fill_nI"
# (member, calling function's symbol or None for any, callee): no such call may be there.
FORBIDDEN = [
    ("coverage.cpp.o", None, MIN_MAX_FILL),
    ("fragment_batch.cpp.o", None, MIN_MAX_FILL + r"|\bmemset\b"),
    ("setup.cpp.o", None, r"\bnearbyintf?\b"),
    ("setup.cpp.o", r"window_vertices", r"_ZN5glint6raster6detail(7outcode|9to_window)E"),
]
MEMBERS = {member for member, _, _ in FORBIDDEN}


def main() -> int:
    if len(sys.argv) != 2:
        print(__doc__.split("\n")[0], file=sys.stderr)
        return 2
    out = subprocess.run(["objdump", "-dr", "--no-show-raw-insn", sys.argv[1]], capture_output=True,
                         text=True, check=True).stdout
    member, function, seen, bad = None, None, set(), []
    for line in out.splitlines():
        m = re.match(r"^(\S+\.o):\s+file format", line)
        if m:
            member = m.group(1)
            seen.add(member)
            continue
        m = re.match(r"^[0-9a-f]+ <(.+)>:$", line)
        if m:
            function = m.group(1)
            continue
        m = re.search(r"R_X86_64_(?:PLT32|PC32|GOTPCREL\w*)\s+([^\s+-]+)", line)
        if not m:
            continue
        for rule_member, caller, callee in FORBIDDEN:
            if (member == rule_member and (caller is None or re.search(caller, function or ""))
                    and re.search(callee, m.group(1))):
                bad.append(f"{member}: {function} calls {m.group(1)}")
                break
    missing = sorted(MEMBERS - seen)
    for name in missing:
        print(f"check_inlined: {sys.argv[1]} has no member {name}", file=sys.stderr)
    for b in bad:
        print(f"check_inlined: {b}", file=sys.stderr)
    if missing or bad:
        return 1
    print(f"check_inlined: {', '.join(sorted(MEMBERS))} call none of the inlined helpers")
    return 0


if __name__ == "__main__":
    sys.exit(main())
