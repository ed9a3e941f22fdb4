#!/usr/bin/env python3
"""Trailing doc comments that clang-format split: a ///< comment continued on ///<-only lines, or a
declaration broken after '=' to make room for its ///< comment. Such a comment belongs above its
declaration as /// lines (which clang-format reflows without touching the code).
Usage: check_comment_layout.py SOURCE_DIR; exit 1 listing every place."""
import pathlib
import re
import sys

root = pathlib.Path(sys.argv[1])
found = []
for folder in ("pcl_terrain", "apps", "tests", "samples"):
    for path in sorted((root / folder).rglob("*")):
        if path.suffix not in (".cpp", ".h", ".hpp"):
            continue
        lines = path.read_text(encoding="utf-8", errors="replace").split("\n")
        for i, line in enumerate(lines):
            if "///<" not in line or i == 0:
                continue
            before = lines[i - 1]
            continued = re.match(r"^\s*///<", line) is not None
            split = re.search(r"=\s*$", before) is not None and "//" not in before
            if continued or split:
                found.append(f"{path.relative_to(root)}:{i + 1}: {line.strip()[:80]}")
for place in found:
    print(place)
if found:
    print(f"{len(found)} trailing ///< comments split by the formatter: move them above their "
          "declarations as /// lines")
    sys.exit(1)
print("no split trailing comments")
