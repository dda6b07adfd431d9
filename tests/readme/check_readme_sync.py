#!/usr/bin/python3
"""Fails when a C++ block of the README is not contained, line for line, in the test sources.

--fence LANG checks the README's LANG blocks instead (python: the Python examples)."""
import re
import sys

args = sys.argv[1:]
fence = "cpp"
if args[:1] == ["--fence"]:
    fence, args = args[1], args[2:]
readme, *sources = args
text = open(readme).read()
compiled = "\n".join(open(s).read() for s in sources)
compiled_lines = {l.strip() for l in compiled.splitlines()}
missing = []
blocks = re.findall(r"```" + fence + r"\n(.*?)```", text, re.S)
if not blocks:
    print("README has no " + fence + " block")
    sys.exit(1)
for block in blocks:
    for line in block.splitlines():
        if line.strip() and line.strip() not in compiled_lines:
            missing.append(line.strip())
if missing:
    print("README " + fence + " lines not in " + ", ".join(sources) + ":", *missing, sep="\n  ")
    sys.exit(1)
print("README " + fence + " examples are in sync with " + ", ".join(sources))
