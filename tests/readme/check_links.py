#!/usr/bin/python3
"""Fails when a relative link of the documentation names a file or a heading that does not exist.

Usage: check_links.py DOC...   (a markdown file, or a directory: its *.md files)

A link [text](path#anchor) outside code is checked: path relative to the linking file must
exist, and an anchor must be a heading of the target, spelled as GitHub makes anchors (lower
case, punctuation but - and _ dropped, spaces as -)."""
import os
import re
import sys

from check_readme_sync import markdown_files


def prose(path):
    """(line number, line) of the lines outside ``` blocks."""
    code = False
    for number, line in enumerate(open(path).read().splitlines(), 1):
        if line.startswith("```"):
            code = not code
        elif not code:
            yield number, line


def anchors(path):
    found = set()
    for _, line in prose(path):
        match = re.match(r"#+ (.*)", line)
        if match:
            heading = re.sub(r"[^\w\- ]", "", match.group(1).strip().lower())
            found.add(heading.replace(" ", "-"))
    return found


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: check_links.py DOC...")
    broken, count = [], 0
    for doc in markdown_files(sys.argv[1:]):
        for number, line in prose(doc):
            for target in re.findall(r"\]\(([^)\s]+)\)", re.sub(r"`[^`]*`", "``", line)):
                if re.match(r"[a-z]+:", target):
                    continue  # an absolute URL
                count += 1
                path, _, anchor = target.partition("#")
                resolved = os.path.normpath(os.path.join(os.path.dirname(doc), path)) if path else doc
                if not os.path.exists(resolved):
                    broken.append("%s:%d: %s: no such file" % (doc, number, target))
                elif anchor and (os.path.isdir(resolved) or anchor not in anchors(resolved)):
                    broken.append("%s:%d: %s: no such heading" % (doc, number, target))
    if broken:
        print(*broken, sep="\n")
        return 1
    print("%d links of %s resolve" % (count, ", ".join(sys.argv[1:])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
