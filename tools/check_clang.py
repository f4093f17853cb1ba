#!/usr/bin/env python3
"""tools/check_clang.py CLANGXX BUILD_DIR -- every source file of the build that holds an AVX2
block (GLINT_AVX2_BEGIN, core/vector_isa.h) or a function built for AVX2 (target("avx2"))
compiles with clang as well as with GCC: the build's own command for it (BUILD_DIR's
compile_commands.json, less any -Werror: GCC's warnings are the build's business, clang's are
not this check's), run by CLANGXX to LLVM IR (discarded). Prints each file that does not, with
clang's first errors, and exits 1; exit 0 when every one compiles.

Why: tools/fuzz.sh builds the whole tree with clang (libFuzzer), and the two compilers spell
"compile this block for AVX2" differently: GCC takes `#pragma GCC target`, which clang
ignores, so such a block compiled under GCC and failed under clang (20 errors in
specular_points.cpp: the fuzz build stopped there). The AVX2 code is where the two
compilers part; the rest of the tree is plain C++20. Two files at a time.
"""
import concurrent.futures
import json
import os
import pathlib
import re
import shlex
import subprocess
import sys

MARKERS = re.compile(r'GLINT_AVX2_BEGIN|target\("avx2')


def clang_command(entry, clangxx):
    """The build's command for the entry, run by clang to LLVM IR (no object)."""
    args = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    out = [clangxx]
    skip = False
    for a in args[1:]:
        if skip:
            skip = False
            continue
        if a == "-o":
            skip = True
            continue
        if a == "-c" or a.startswith("-Werror"):  # clang's own warnings are not the check's
            continue
        out.append(a)
    # LLVM IR, not -fsyntax-only: clang checks a call's target features (an AVX2 intrinsic
    # inlined into a function not built for AVX2) as it emits code. -O0: the same checks.
    return out + ["-O0", "-S", "-emit-llvm", "-o", os.devnull, "-Wno-unknown-warning-option"]


def main(argv):
    if len(argv) != 3:
        print(__doc__.splitlines()[0], file=sys.stderr)
        return 2
    clangxx, build = argv[1], pathlib.Path(argv[2])
    db = build / "compile_commands.json"
    if not db.is_file():
        print(f"check_clang: {db}: missing (configure with CMAKE_EXPORT_COMPILE_COMMANDS)")
        return 1
    entries = []
    for e in json.loads(db.read_text()):
        path = pathlib.Path(e["directory"], e["file"])
        if path.suffix == ".cpp" and MARKERS.search(path.read_text(errors="replace")):
            entries.append(e)
    if not entries:
        print("check_clang: no source with an AVX2 block in the build (nothing to check?)")
        return 1

    def run(e):
        r = subprocess.run(clang_command(e, clangxx), cwd=e["directory"], capture_output=True,
                           text=True)
        return e, r

    bad = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        for e, r in pool.map(run, entries):
            if r.returncode == 0:
                continue
            bad += 1
            errors = [l for l in r.stderr.splitlines() if ": error: " in l][:4]
            print(f"{e['file']}: does not compile with {os.path.basename(clangxx)}:")
            for line in errors or r.stderr.strip().splitlines()[:4]:
                print(f"  {line}")
    print(f"check_clang: {len(entries)} compile commands with AVX2 code, {bad} failing with clang")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
