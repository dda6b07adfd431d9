#!/usr/bin/python3
"""Fails when a code block of the documentation has no compiled counterpart.

Usage: check_readme_sync.py [--fence LANG] DOC... --sources SOURCE...

DOC is a markdown file or a directory (its *.md files). Every ```LANG block (default: cpp) of
every DOC must be contained, line for line (ignoring indentation and blank lines), in one of the
SOURCE files, which the test suite compiles and runs. There must be at least one such block."""
import os
import re
import sys


def parse(args):
    fence = "cpp"
    if args[:1] == ["--fence"]:
        if len(args) < 2:
            sys.exit("--fence needs a language")
        fence, args = args[1], args[2:]
    if "--sources" not in args:
        sys.exit("usage: check_readme_sync.py [--fence LANG] DOC... --sources SOURCE...")
    split = args.index("--sources")
    docs, sources = args[:split], args[split + 1:]
    if not docs or not sources:
        sys.exit("usage: check_readme_sync.py [--fence LANG] DOC... --sources SOURCE...")
    return fence, docs, sources


def markdown_files(docs):
    files = []
    for doc in docs:
        if os.path.isdir(doc):
            files += sorted(os.path.join(doc, f) for f in os.listdir(doc) if f.endswith(".md"))
        else:
            files.append(doc)
    return files


def blocks(path, fence):
    """(first line number, stripped non-blank lines) of each ```fence block of the file."""
    text = open(path).read()
    for match in re.finditer(r"^```" + re.escape(fence) + r"\n(.*?)^```", text, re.S | re.M):
        line = text.count("\n", 0, match.start()) + 1
        yield line, [l.strip() for l in match.group(1).splitlines() if l.strip()]


def main():
    fence, docs, sources = parse(sys.argv[1:])
    compiled = {s: {l.strip() for l in open(s).read().splitlines()} for s in sources}
    failures, count = [], 0
    for doc in markdown_files(docs):
        for line, block in blocks(doc, fence):
            count += 1
            # The source holding most of the block names what is missing.
            best = max(sources, key=lambda s: sum(l in compiled[s] for l in block))
            missing = [l for l in block if l not in compiled[best]]
            if missing:
                failures.append("%s:%d: %s block not in any source (closest: %s); missing:\n  %s"
                                % (doc, line, fence, best, "\n  ".join(missing)))
    if count == 0:
        print("no " + fence + " block in " + ", ".join(docs))
        return 1
    if failures:
        print(*failures, sep="\n")
        return 1
    print("%d %s blocks of %s are in %s" % (count, fence, ", ".join(docs), ", ".join(sources)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
