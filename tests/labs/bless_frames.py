#!/usr/bin/env python3
"""Merges what GLGRADE_BLESS_FRAMES=DIR wrote (labs_corpus_test.cpp, one file per program) into
tests/labs/frames.json. Look at the captures first: the file says which frames are right."""
import json
import pathlib
import sys

if len(sys.argv) != 2:
    sys.exit("usage: bless_frames.py DIR")
programs, mesa = {}, set()
for f in sorted(pathlib.Path(sys.argv[1]).glob("*.json")):
    part = json.loads(f.read_text())
    mesa.add(part["mesa"])
    programs.update(part["programs"])
if len(mesa) != 1:
    sys.exit(f"the files come from different Mesa builds: {sorted(mesa)}")
out = pathlib.Path(__file__).with_name("frames.json")
out.write_text(json.dumps({"mesa": mesa.pop(), "programs": programs}, indent=1, sort_keys=True) + "\n")
print(f"{len(programs)} programs, {sum(len(v) for v in programs.values())} captures -> {out}")
