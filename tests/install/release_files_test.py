#!/usr/bin/env python3
"""The release files agree with the project's version (CMakeLists.txt's, passed in):
CITATION.cff is CFF 1.2.0 with its required keys, this version and the paper it
reproduces among its references; CHANGELOG.md has a section for this version; LICENSE is
the BSD 3-Clause license of the granpipe developers.

release_files_test.py SOURCE VERSION
"""
import os
import re
import sys

import yaml

problems = []


def main():
    source, version = sys.argv[1], sys.argv[2]
    with open(os.path.join(source, "CITATION.cff"), encoding="utf-8") as f:
        cff = yaml.safe_load(f)
    missing = {"cff-version", "message", "title", "authors"} - set(cff)
    if missing:
        problems.append(f"CITATION.cff lacks {sorted(missing)}")
    if cff.get("cff-version") != "1.2.0":
        problems.append(f"CITATION.cff: cff-version {cff.get('cff-version')!r}, not 1.2.0")
    if str(cff.get("version")) != version:
        problems.append(f"CITATION.cff: version {cff.get('version')!r}, the project's is {version}")
    if cff.get("license") != "BSD-3-Clause":
        problems.append("CITATION.cff: license is not BSD-3-Clause")
    papers = [r for r in cff.get("references", []) if r.get("type") == "article" and
              "Recurrent clogging" in r.get("title", "")]
    if not papers or papers[0].get("start") != 499 or papers[0].get("year") != 1994:
        problems.append("CITATION.cff: no reference to Pöschel, J. Phys. I France 4, 499 (1994)")
    with open(os.path.join(source, "CHANGELOG.md"), encoding="utf-8") as f:
        if not re.search(rf"^## \[{re.escape(version)}\]", f.read(), re.M):
            problems.append(f"CHANGELOG.md has no section '## [{version}]'")
    with open(os.path.join(source, "LICENSE"), encoding="utf-8") as f:
        text = f.read()
    if not text.startswith("BSD 3-Clause License") or "the granpipe developers" not in text:
        problems.append("LICENSE is not the BSD 3-Clause license of the granpipe developers")
    for p in problems:
        print(f"release_files_test: {p}")
    if not problems:
        print(f"release_files_test: CITATION.cff, CHANGELOG.md and LICENSE agree with {version}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
