"""tools/doc_section.py -- the generated sections of the docs: text between a page's
<!-- NAME:begin --> and <!-- NAME:end --> lines, rewritten by the command that made it
(tools/port_flip_study.py, tools/flip_published.py, tools/port_margins_table.py)."""
import pathlib


def replace_section(doc, name, text):
    """Replaces DOC's NAME section with `text`; False (nothing written) when it has none."""
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    page = pathlib.Path(doc).read_text()
    if begin not in page or end not in page:
        return False
    head, rest = page.split(begin, 1)
    _, tail = rest.split(end, 1)
    pathlib.Path(doc).write_text(head + begin + "\n" + text + end + tail)
    return True


def read_section(doc, name):
    """DOC's NAME section as replace_section writes it (without the marker lines); None when
    the page has none."""
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    page = pathlib.Path(doc).read_text()
    if begin not in page or end not in page:
        return None
    return page.split(begin, 1)[1].split(end, 1)[0][1:]
