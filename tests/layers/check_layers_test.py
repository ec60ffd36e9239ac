#!/usr/bin/env python3
"""check_layers.py on small source trees with one fault each: it must name the fault,
and pass the tree without it."""

import pathlib
import sys
import tempfile
import unittest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import check_layers  # noqa: E402

TABLE = """# Architecture

```layers
top:    mid | low   # a comment
mid:    low
low:
tool:   | mid
```
"""

FILES = {
    "src/low/a.hpp": "#pragma once\n",
    "src/mid/b.hpp": '#pragma once\n#include "low/a.hpp"\n',
    "src/mid/b.cpp": '#include "mid/b.hpp"\n',
    "src/top/c.hpp": '#pragma once\n#include "mid/b.hpp"\n',
    "src/top/c.cpp": '#include "top/c.hpp"\n#include "low/a.hpp"\n',
    "tool/d.cpp": '#include "mid/b.hpp"\n',
}


class CheckLayers(unittest.TestCase):
    def tree(self, table=TABLE, change=None):
        """A source tree of FILES (with `change`: path -> text, None removes) and table."""
        files = dict(FILES)
        files.update(change or {})
        root = pathlib.Path(self.enterContext(tempfile.TemporaryDirectory()))
        (root / "ARCHITECTURE.md").write_text(table)
        for path, text in files.items():
            if text is not None:
                (root / path).parent.mkdir(parents=True, exist_ok=True)
                (root / path).write_text(text)
        return root

    def problems(self, **kwargs):
        return check_layers.check(self.tree(**kwargs))

    def test_the_clean_tree_passes(self):
        self.assertEqual(self.problems(), [])

    def test_an_include_up_the_table_fails_naming_file_and_line(self):
        found = self.problems(change={"src/mid/b.cpp": '#include "mid/b.hpp"\n#include "top/c.hpp"\n'})
        self.assertEqual(len(found), 1, found)
        self.assertIn("src/mid/b.cpp:2: mid may not use top", found[0])

    def test_a_sideways_include_not_drawn_fails(self):
        found = self.problems(change={"tool/e.cpp": '#include "top/c.hpp"\n'})
        self.assertEqual(len(found), 1, found)
        self.assertIn("tool/e.cpp:1: tool may not use top", found[0])

    def test_a_header_including_a_private_layer_fails(self):
        found = self.problems(change={"src/top/c.hpp": '#pragma once\n#include "mid/b.hpp"\n#include "low/a.hpp"\n'})
        self.assertEqual(len(found), 1, found)
        self.assertIn("src/top/c.hpp:3: a header of top includes low, a private layer", found[0])

    def test_an_edge_the_code_does_not_have_fails(self):
        found = self.problems(change={"src/top/c.cpp": '#include "top/c.hpp"\n'})
        self.assertEqual(len(found), 1, found)
        self.assertIn("layer top: no file includes low, given as private", found[0])

    def test_a_public_edge_only_sources_use_fails(self):
        found = self.problems(change={"src/top/c.hpp": "#pragma once\n",
                                      "src/top/c.cpp": '#include "mid/b.hpp"\n#include "low/a.hpp"\n'})
        self.assertEqual(len(found), 1, found)
        self.assertIn("layer top: no header includes mid, given as public", found[0])

    def test_a_cycle_fails(self):
        table = TABLE.replace("low:\n", "low:    | top\n")
        found = self.problems(table=table, change={"src/low/a.cpp": '#include "top/c.hpp"\n'})
        self.assertTrue(any("cycle: " in p and "top" in p for p in found), found)

    def test_a_folder_missing_from_the_table_fails(self):
        found = self.problems(change={"src/extra/f.cpp": '#include "low/a.hpp"\n'})
        self.assertEqual(found, ["src/extra/ is not a layer of the table (ARCHITECTURE.md)"])

    def test_an_include_of_no_layer_fails(self):
        found = self.problems(change={"src/low/a.cpp": '#include "nowhere/x.hpp"\n'})
        self.assertEqual(len(found), 1, found)
        self.assertIn("src/low/a.cpp:1: includes nowhere/, which is not a layer", found[0])

    def test_a_table_line_it_cannot_read_fails(self):
        found = self.problems(table=TABLE.replace("mid:    low", "mid = low"))
        self.assertEqual(len(found), 1, found)
        self.assertIn("ARCHITECTURE.md:5: not 'name: public | private'", found[0])

    def test_the_graph_is_the_table_of_the_clean_tree(self):
        lines = check_layers.graph(self.tree())
        self.assertEqual([" ".join(l.split()) for l in lines],
                         ["top: mid | low", "mid: low", "low:", "tool: | mid"])


if __name__ == "__main__":
    unittest.main()
