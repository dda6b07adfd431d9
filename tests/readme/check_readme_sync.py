#!/usr/bin/python3
"""Fails when a C++ block of the README is not contained, line for line, in the test sources."""
import re
import sys

readme, *sources = sys.argv[1:]
text = open(readme).read()
compiled = "\n".join(open(s).read() for s in sources)
compiled_lines = {l.strip() for l in compiled.splitlines()}
missing = []
for block in re.findall(r"```cpp\n(.*?)```", text, re.S):
    for line in block.splitlines():
        if line.strip() and line.strip() not in compiled_lines:
            missing.append(line.strip())
if missing:
    print("README C++ lines not compiled by tests/readme:", *missing, sep="\n  ")
    sys.exit(1)
print("README examples are in sync with tests/readme")
