#!/usr/bin/env python3
"""The module picture of docs/ARCHITECTURE.md, held against the code: every #include of a
pcl_terrain header from a module folder names a module that folder may use, the tools' folder
(apps/) is included by no module and by the Python bindings neither, and the module table of
docs/ARCHITECTURE.md has a row for every folder under pcl_terrain/.
Usage: check_module_layering.py SOURCE_DIR; exit 1 listing every broken rule."""
import pathlib
import re
import sys

# Who may include whom (besides itself), as docs/ARCHITECTURE.md draws it. A new module adds its
# row here and in the docs' table and picture.
ALLOWED = {
    "common": set(),
    "hough": {"common"},
    "ground": {"common", "hough"},
    "sim": {"common"},
    "stepfield": {"common"},
    "texton": {"common"},
    "driving": {"common", "stepfield"},
    "viz": {"common", "hough", "ground", "stepfield"},
    # The option layer: under the tools and the Python module, over every algorithm module.
    "options": {"common", "hough", "ground", "stepfield", "texton"},
    "python": {"common", "hough", "ground", "stepfield", "driving", "texton", "options"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]pcl_terrain/([a-z_]+)/')

root = pathlib.Path(sys.argv[1])
broken = []
folders = sorted(p.name for p in (root / "pcl_terrain").iterdir() if p.is_dir())
for folder in folders:
    if folder not in ALLOWED:
        broken.append(f"pcl_terrain/{folder}/: a module folder the layering does not know "
                      "(add it to tests/docs/check_module_layering.py and docs/ARCHITECTURE.md)")
        continue
    for path in sorted((root / "pcl_terrain" / folder).rglob("*")):
        if path.suffix not in (".cpp", ".h", ".hpp", ".in"):
            continue
        text = path.read_text(encoding="utf-8", errors="replace").split("\n")
        for number, line in enumerate(text, start=1):
            match = INCLUDE.match(line)
            if not match or match.group(1) == folder:
                continue
            used = match.group(1)
            if used not in ALLOWED[folder]:
                what = "the tools' layer" if used == "apps" else f"module '{used}'"
                broken.append(f"{path.relative_to(root)}:{number}: {folder} includes {what}")

architecture = (root / "docs" / "ARCHITECTURE.md").read_text(encoding="utf-8")
rows = set(re.findall(r"^\| ([a-z_]+) \| `", architecture, flags=re.MULTILINE))
for folder in folders:
    if folder != "python" and folder not in rows:
        broken.append(f"docs/ARCHITECTURE.md: no row for module '{folder}' in the module table")

for rule in broken:
    print(rule)
if broken:
    print(f"{len(broken)} break(s) of the module layering (docs/ARCHITECTURE.md, Modules)")
    sys.exit(1)
