#!/usr/bin/env python3
"""tools/check_method_citations.py SOURCE_DIR

Every citation of the method's page in the sources and documents resolves inside the
repository: docs/method.md exists, and each section (method.md §N, §N-§M, "§N, §M") and
table (method.md Table N) cited has its heading "## N." or its "Table N" there. Prints one
line per citation that does not resolve; exit 0 when all do.
"""
import pathlib
import re
import sys

CITE = re.compile(r"method\.md(?:'s)?\s*((?:§\d+(?:\s*-\s*§\d+)?(?:\s*,\s*|\s+and\s+)?)+|Table\s+\d+)")
SECTION = re.compile(r"^##\s+(\d+)\.", re.M)


def main(argv):
    if len(argv) != 2:
        print(__doc__.splitlines()[0], file=sys.stderr)
        return 2
    root = pathlib.Path(argv[1])
    method = root / "docs" / "method.md"
    if not method.is_file():
        print("docs/method.md: missing, but the sources cite it")
        return 1
    text = method.read_text()
    sections = {int(n) for n in SECTION.findall(text)}
    tables = {int(n) for n in re.findall(r"\bTable (\d+)\b", text)}
    errors, cited = [], 0
    files = [p for d in ("src", "include", "tests", "docs", "tools") for p in (root / d).rglob("*")
             if p.is_file() and p.suffix in (".h", ".cpp", ".inc", ".md", ".cmake", ".sh", ".py")]
    files.append(root / "README.md")
    for path in sorted(files):
        if path == method:
            continue
        for lineno, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            for m in CITE.finditer(line):
                cited += 1
                where = f"{path.relative_to(root)}:{lineno}"
                ref = m.group(1)
                if ref.startswith("Table"):
                    n = int(ref.split()[1])
                    if n not in tables:
                        errors.append(f"{where}: cites method.md Table {n}, which docs/method.md does not have")
                    continue
                numbers = set()
                for a, b in re.findall(r"§(\d+)(?:\s*-\s*§(\d+))?", ref):
                    numbers.update(range(int(a), int(b or a) + 1))
                for n in sorted(numbers - sections):
                    errors.append(f"{where}: cites method.md §{n}, which docs/method.md does not have")
    if cited == 0:
        errors.append("no citation of method.md found: is SOURCE_DIR the source tree?")
    for e in errors:
        print(e)
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
