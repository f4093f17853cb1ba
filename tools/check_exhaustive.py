#!/usr/bin/env python3
"""A new value of a closed set is a compile error in every place that must handle it.

glint dispatches each closed set (shading model, light kind, blend, camera kind) by one
exhaustive `switch` with no `default:`, built with -Werror=switch (issue 25). This shows it:
scratch copies of the sets' headers, each enum with one value more (kProbeShadingModel, ...),
come first on the include path, and every translation unit of the library, the CLI, the ports
and the studies that names a set's type is compiled with them (-fsyntax-only, the build's own
flags from compile_commands.json). Each error names a place: a file and the function whose
switch does not handle the new value. Nothing in the tree is changed.

  tools/check_exhaustive.py BUILD                 the places, set by set, on stdout
  tools/check_exhaustive.py BUILD --expect FILE   exit 1 unless the places are FILE's
  tools/check_exhaustive.py BUILD --write FILE    FILE made from the places found

FILE (tools/exhaustive_switches.txt) holds one line per place, "SET | PATH | FUNCTION" (no line
numbers, so that edits elsewhere in a file do not change it). A switch that gains a `default:`,
or becomes an if-chain, drops its place and fails the check; so does any other compile error
the probe causes; --expect compiles only the files FILE names. Progress on stderr; about 20 s
on two cores (the 11 files of --expect: about 15 s).
"""
import argparse
import concurrent.futures
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile

# (set, header under include/, enum, the value added to it). The values differ, so that one
# compile of a translation unit tries every set.
SETS = [
    ("shading model", "glint/shading/material.h", "ShadingModel", "kProbeShadingModel"),
    ("light kind (shading)", "glint/shading/material.h", "LightKind", "kProbeShadingLight"),
    ("light kind (highlight)", "glint/highlight/specular_points.h", "LightKind",
     "kProbeHighlightLight"),
    ("blend", "glint/raster/pipeline.h", "BlendMode", "kProbeBlend"),
    ("camera kind", "glint/scene/scene.h", "Projection", "kProbeProjection"),
]
SET_OF_PROBE = {probe: name for name, _, _, probe in SETS}
# Where the places that must handle a value live (tests switch on nothing they must handle).
PLACES = ("src/", "ports/", "studies/", "tools/")
CONTEXT = re.compile(r"^(?P<path>[^:]+): In (?:static member |member )?(?P<kind>function|constructor|"
                     r"destructor|lambda function)(?: '(?P<name>.*)')?:$")
MISSING = re.compile(r"^(?P<path>[^:]+):(?P<line>\d+):\d+: error: enumeration value "
                     r"'(?P<probe>kProbe\w+)' not handled in switch")
ERROR = re.compile(r"^(?P<path>[^:]+):(?P<line>\d+):\d+: error: ")


def function_name(signature):
    """'glm::dmat4 glint::render::projection(const Camera&)' -> 'glint::render::projection'."""
    depth, cut = 0, len(signature)
    for i, c in enumerate(signature):  # the parameter list: the first '(' outside <...>
        if c == "<":
            depth += 1
        elif c == ">":
            depth -= 1
        elif c == "(" and depth == 0:
            cut = i
            break
    head = signature[:cut]
    return head.split(" ")[-1] if " " in head and not head.endswith("operator") else head


def probe_headers(root, overlay):
    """Every set's header, its enum with one value more, under `overlay`."""
    texts = {}
    for _, header, enum, probe in SETS:
        text = texts.get(header) or open(os.path.join(root, "include", header)).read()
        pattern = re.compile(r"(enum class " + enum + r"\b[^{]*\{[^}]*?)(\s*)\}")
        texts[header], count = pattern.subn(lambda m: m[1] + ", " + probe + m[2] + "}", text, 1)
        if count != 1:
            sys.exit(f"check_exhaustive: include/{header}: no 'enum class {enum}'")
    for header, text in texts.items():
        path = os.path.join(overlay, header)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        open(path, "w").write(text)


def syntax_command(entry, overlay):
    words = entry["arguments"] if "arguments" in entry else shlex.split(entry["command"])
    out, skip = [words[0], "-I" + overlay], False
    for w in words[1:]:
        if skip:
            skip = False
        elif w == "-o":
            skip = True
        else:
            out.append(w)
    return out + ["-fsyntax-only", "-Werror=switch"]


def compile_places(entry, overlay, root):
    env = dict(os.environ, LC_ALL="C")  # plain quotes in the messages
    run = subprocess.run(syntax_command(entry, overlay), cwd=entry["directory"], text=True,
                         capture_output=True, env=env)
    places, others, context = [], [], {}
    for line in run.stderr.splitlines():
        if m := CONTEXT.match(line):
            if m["kind"] == "lambda function":
                outer = context.get(m["path"], "")
                context[m["path"]] = "lambda in " + outer if outer else "a lambda"
            else:
                context[m["path"]] = function_name(m["name"] or "")
        elif m := MISSING.match(line):
            path = os.path.relpath(os.path.realpath(m["path"]), root)
            places.append((SET_OF_PROBE[m["probe"]], path, int(m["line"]),
                           context.get(m["path"], "?")))
        elif m := ERROR.match(line):
            others.append(line)
    return run.returncode, places, others


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build", help="a configured and built build folder (compile_commands.json)")
    ap.add_argument("--expect", help="the places there must be (tools/exhaustive_switches.txt)")
    ap.add_argument("--write", help="write the places found to this file (after a change)")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    root = os.path.realpath(os.path.join(os.path.dirname(__file__), ".."))
    commands = os.path.join(args.build, "compile_commands.json")
    if not os.path.exists(commands):
        sys.exit(f"check_exhaustive: {commands}: missing (configure with "
                 "CMAKE_EXPORT_COMPILE_COMMANDS=ON)")
    entries, seen = [], set()
    for e in json.load(open(commands)):  # a source's first command: fault builds come later
        path = os.path.relpath(os.path.realpath(e["file"]), root)
        if path.startswith(PLACES) and path not in seen:
            seen.add(path)
            entries.append((path, e))

    found, failures = [], []
    types = re.compile(r"\b(" + "|".join(sorted({e for _, _, e, _ in SETS})) + r")\b")
    jobs = [(p, e) for p, e in entries if types.search(open(os.path.join(root, p)).read())]
    if args.expect:  # only the files it lists: the check is of those places
        listed = {l.split(" | ")[1] for l in open(args.expect) if " | " in l}
        jobs = [(p, e) for p, e in jobs if p in listed]
    with tempfile.TemporaryDirectory(prefix="check_exhaustive.") as overlay:
        probe_headers(root, overlay)
        print(f"check_exhaustive: {len(SETS)} sets, {len(jobs)} translation units",
              file=sys.stderr)
        with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
            results = pool.map(lambda j: (j[0], compile_places(j[1], overlay, root)), jobs)
            for done, (path, (rc, places, others)) in enumerate(results, 1):
                print(f"check_exhaustive: [{done}/{len(jobs)}] {path}", file=sys.stderr)
                found += places
                failures += others
                if rc == 0 and places:
                    failures.append(f"{path}: compiled despite the errors above")

    for name, _, enum, probe in SETS:
        print(f"{name}: {enum}::{probe} added; the build fails at")
        for _, path, line, function in sorted(p for p in found if p[0] == name):
            print(f"  {path}:{line}  {function}")
        if not any(p[0] == name for p in found):
            print("  nowhere (no exhaustive switch over it)")
    status = 0
    for f in failures:
        print(f"check_exhaustive: another error: {f}", file=sys.stderr)
        status = 1
    got = {f"{n} | {p} | {fn}" for n, p, _, fn in found}
    if args.write:
        with open(args.write, "w") as f:
            f.write("# tools/check_exhaustive.py --write: SET | PATH | FUNCTION, one exhaustive switch "
                    "each\n" + "".join(g + "\n" for g in sorted(got)))
    if args.expect:
        want = {l.strip() for l in open(args.expect) if l.strip() and not l.startswith("#")}
        built = {p for p, _ in entries}  # a machine without EGL or Vulkan builds no port
        for place in sorted(w for w in want if w.split(" | ")[1] not in built):
            print(f"check_exhaustive: not built here, not checked: {place}", file=sys.stderr)
        want = {w for w in want if w.split(" | ")[1] in built}
        for place in sorted(want - got):
            print(f"check_exhaustive: {args.expect}: no longer a compile error: {place} "
                  "(a default:, or no switch?)", file=sys.stderr)
        for place in sorted(got - want):
            print(f"check_exhaustive: {args.expect}: a place it does not list: {place} "
                  "(a new switch: --write it)", file=sys.stderr)
        status = status or int(got != want)
    return status


if __name__ == "__main__":
    sys.exit(main())
