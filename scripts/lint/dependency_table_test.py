#!/usr/bin/env python3
"""Tests of dependency_table.py on a small CMake tree whose table is known."""

import contextlib
import io
import os
import sys
import tempfile
import textwrap
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import dependency_table  # noqa: E402

TOP = """\
project(x)
add_subdirectory(core)  # the engine
add_subdirectory(apps)
"""
CORE = """\
add_subdirectory(base)
egotask_add_library(ego_engine
  SRCS engine.cc
  PUBLIC_DEPS
    ego_base   # ours
    Eigen3::Eigen
  PRIVATE_DEPS ${OpenCV_LIBS} ego_base)
egotask_add_test(engine_test SRCS engine_test.cc DEPS ego_engine)
"""
BASE = "egotask_add_library(ego_base SRCS status.cc)\n"
APPS = """\
egotask_add_executable(tool SRCS main.cc DEPS ego_engine CLI11::CLI11)
target_link_libraries(tool PRIVATE ego_base)
"""
DOC = """\
# Doc

<!-- dependency-table:begin (generated) -->
| target | folder | depends on (ours) | what it holds |
|---|---|---|---|
| `ego_base` | `core/base` | — | the status type, `a \\| b` |
| `ego_gone` | `gone` | — | a target that no longer exists |
<!-- dependency-table:end -->

Text after.
"""


class DependencyTableTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()
        self.root = self.dir.name
        for folder, text in [(".", TOP), ("core", CORE), ("core/base", BASE), ("apps", APPS)]:
            os.makedirs(os.path.join(self.root, folder), exist_ok=True)
            with open(os.path.join(self.root, folder, "CMakeLists.txt"), "w") as f:
                f.write(text)
        os.makedirs(os.path.join(self.root, "docs"))
        self.doc = os.path.join(self.root, "docs", "architecture.md")
        self.write_doc(DOC)

    def tearDown(self):
        self.dir.cleanup()

    def write_doc(self, text):
        with open(self.doc, "w") as f:
            f.write(text)

    def read_doc(self):
        with open(self.doc) as f:
            return f.read()

    def run_script(self, *args):
        out, err = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            status = dependency_table.main(["--root", self.root, *args])
        return status, out.getvalue(), err.getvalue()

    def test_targets_in_definition_order_with_their_own_dependencies(self):
        cells = dependency_table.dependency_cells(dependency_table.read_targets(self.root))
        self.assertEqual(list(cells), ["ego_base", "ego_engine", "tool"])
        self.assertEqual(cells["ego_base"], ("core/base", "—"))
        self.assertEqual(cells["ego_engine"], ("core", "base"))
        # DEPS of the call and a later target_link_libraries, in definition order.
        self.assertEqual(cells["tool"], ("apps", "base, engine"))

    def test_write_keeps_texts_drops_gone_targets_and_marks_new_ones(self):
        status, _, err = self.run_script("--write")
        self.assertEqual(status, 0)
        doc = self.read_doc()
        self.assertIn("| `ego_base` | `core/base` | — | the status type, `a \\| b` |", doc)
        self.assertNotIn("ego_gone", doc)
        self.assertIn(f"| `tool` | `apps` | base, engine | {dependency_table.PLACEHOLDER} |", doc)
        self.assertIn("fill in what `tool` holds", err)
        self.assertTrue(doc.startswith("# Doc\n\n<!-- dependency-table:begin"))
        self.assertTrue(doc.endswith("<!-- dependency-table:end -->\n\nText after.\n"))

    def test_check_fails_until_every_new_target_is_described(self):
        self.run_script("--write")
        status, _, err = self.run_script("--check")
        self.assertEqual(status, 1)
        self.assertIn("does not say what `ego_engine` holds", err)
        doc = self.read_doc().replace(dependency_table.PLACEHOLDER, "something", 2)
        self.write_doc(doc)
        status, out, err = self.run_script("--check")
        self.assertEqual((status, out, err), (0, "", ""))

    def test_check_fails_with_a_diff_when_a_dependency_changes(self):
        self.run_script("--write")
        self.write_doc(self.read_doc().replace(dependency_table.PLACEHOLDER, "something"))
        with open(os.path.join(self.root, "core", "CMakeLists.txt"), "a") as f:
            f.write("egotask_add_library(ego_extra SRCS x.cc PUBLIC_DEPS ego_engine)\n")
        status, out, err = self.run_script("--check")
        self.assertEqual(status, 1)
        self.assertIn("+| `ego_extra` | `core` | engine |", out)
        self.assertIn("stale", err)
        before = self.read_doc()
        self.run_script("--check")
        self.assertEqual(self.read_doc(), before)  # --check never writes

    def test_missing_markers_is_an_error(self):
        self.write_doc("# Doc without a table\n")
        status, _, err = self.run_script("--check")
        self.assertEqual(status, 1)
        self.assertIn("expected one", err)

    def test_comments_and_quotes_are_not_arguments(self):
        text = textwrap.dedent("""\
            egotask_add_library(a SRCS "x # y.cc" # ego_b
              PUBLIC_DEPS ego_c)
            """)
        calls = list(dependency_table.commands(text))
        self.assertEqual(calls, [("egotask_add_library", ["a", "SRCS", "x # y.cc", "PUBLIC_DEPS", "ego_c"])])


if __name__ == "__main__":
    unittest.main()
