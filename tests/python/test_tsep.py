"""The Python package tsep (python/tsep) against the built libtsep: run by ctest with
TSEP_LIBRARY naming the library, TSEP_CLI the command and PYTHONPATH the package. Every
verdict is compared with the command's on the same file, plans move for move."""
import json
import os
import subprocess
import sys
import tempfile
import threading
import unittest

import tsep

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(ROOT, "examples")
CLI = os.environ.get("TSEP_CLI")


def example(*parts):
    return os.path.join(EXAMPLES, *parts)


def cli_document(path, *args):
    p = subprocess.run([CLI, "check", path, "--json", *args], capture_output=True, text=True)
    if p.returncode not in (0, 1, 2):
        raise AssertionError(f"tsep check {path}: exit {p.returncode}: {p.stderr}")
    return json.loads(p.stdout)


def comparable(doc):
    """The fields of a tsep-result document that do not depend on timing."""
    out = dict(doc)
    out.pop("stats", None)
    return out


class Versions(unittest.TestCase):
    def test_versions_and_library(self):
        self.assertEqual(tsep.abi_version(), 1)
        self.assertRegex(tsep.version(), r"^\d+\.\d+\.\d+$")
        self.assertTrue(os.path.exists(tsep.library_path()), tsep.library_path())


@unittest.skipUnless(CLI, "TSEP_CLI not set")
class SameAsCommand(unittest.TestCase):
    """The package's documents equal the command's (apart from the statistics' timings)."""
    CASES = [
        (("2d", "two_hands.json"), "oneshot"),
        (("2d", "block_on_table.json"), "single"),
        (("2d", "fig2_6a.json"), "sequence"),
        (("2d", "boxes_in_slots_3_closed.json"), "disassemble"),
        (("2d", "fig6_3b_interlocked.json"), "sequence"),
        (("3d", "box_in_cage.json"), "disassemble"),
    ]

    def test_examples(self):
        for parts, query in self.CASES:
            with self.subTest(file=parts[-1], query=query):
                path = example(*parts)
                with tsep.Context() as ctx, ctx.load(path) as a:
                    r = a.check(query)
                    self.assertEqual(comparable(r.document),
                                     comparable(cli_document(path, "--query", query)))
                    if r.separable:
                        self.assertTrue(r.plan and r.verified)

    def test_options(self):
        path = example("2d", "fig2_6a.json")
        with tsep.Context() as ctx:
            a = ctx.load(path)
            names = a.parts
            r = a.check("sequence", fixed=[names[1]], order="h", dnode_reduction="triples")
            doc = cli_document(path, "--query", "sequence", "--fixed", names[1], "--order", "h",
                               "--dnode-reduction", "triples")
            self.assertEqual(comparable(r.document), comparable(doc))
            # The moving parts never include the one held.
            self.assertTrue(all(m["part"] != names[1] for step in r.plan for m in step))


class BuiltAssemblies(unittest.TestCase):
    def test_block_on_table_lifts_off(self):
        with tsep.Context() as ctx:
            a = ctx.assembly(2)
            a.add_polygon("table", [[(0, 0), (10, 0), (10, 1), (0, 1)]], fixed=True)
            a.add_boxes("block", [(2, 1, 4, 3)])
            self.assertEqual(a.parts, ["table", "block"])
            self.assertEqual(a.index("block"), 1)
            r = a.check("single")
            self.assertEqual(r.verdict, "separable")
            (step,) = r.plan
            (move,) = step
            self.assertEqual(move["part"], "block")
            # Up and away from the table: never into it.
            self.assertGreaterEqual(move["translation"][1], 0)
            self.assertNotEqual(move["translation"], [0, 0])

    @staticmethod
    def box_mesh(x0, y0, z0, x1, y1, z1):
        v = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
        t = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
             (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
        return v, t

    def test_peg_in_blind_hole_comes_out_upwards_only(self):
        # A cup (a box with a square well open at the top) and a peg in the well.
        with tsep.Context() as ctx:
            a = ctx.assembly(3)
            a.add_boxes("cup", [(0, 0, 0, 3, 3, 1), (0, 0, 1, 1, 3, 3), (2, 0, 1, 3, 3, 3),
                                (1, 0, 1, 2, 1, 3), (1, 2, 1, 2, 3, 3)], fixed=True)
            a.add_mesh("peg", *self.box_mesh(1, 1, 1, 2, 2, 4))
            r = a.check("single")
            self.assertEqual(r.verdict, "separable")
            (move,) = r.plan[0]
            self.assertEqual(move["part"], "peg")
            t = move["translation"]
            self.assertEqual((t[0], t[1]), (0, 0))
            self.assertGreater(t[2], 0)

    def test_convex_pieces_as_the_file_gives_them(self):
        # The same part as convex pieces built here and read from a tsep-assembly document:
        # the same answer.
        cage = [[(x, y, z) for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]
                for x0, y0, z0, x1, y1, z1 in [(0, 0, 0, 3, 3, 1), (0, 0, 1, 1, 3, 3),
                                               (2, 0, 1, 3, 3, 3), (1, 0, 1, 2, 1, 3)]]
        peg = [[(x, y, z) for x in (1, 2) for y in (1, 2) for z in (1, 4)]]
        doc = {"format": "tsep-assembly", "version": 1, "dimension": 3, "parts": [
            {"name": "cage", "fixed": True,
             "convex_pieces": [{"vertices": [list(v) for v in p]} for p in cage]},
            {"name": "peg", "convex_pieces": [{"vertices": [list(v) for v in p]} for p in peg]}]}
        with tsep.Context() as ctx:
            a = ctx.assembly(3)
            a.add_convex("cage", cage, fixed=True)
            a.add_convex("peg", peg)
            built = a.check("single").document
            read = ctx.loads(doc).check("single").document
            self.assertEqual(comparable(built), comparable(read))
            self.assertEqual(built["verdict"], "separable")
            # The wall at y in [0, 1] is there, y in [2, 3] is open: the peg may leave along +y.
            (move,) = built["plan"]["steps"][0]["moves"]
            self.assertEqual(move["part"], "peg")
            self.assertGreaterEqual(move["translation"][1], 0)
            with self.assertRaises(tsep.BadInputError):
                a.add_convex("flat", [[(0, 0, 0), (1, 0, 0), (0, 1, 0)]])

    def test_axis_blocking_of_a_stuck_assembly(self):
        # Two cubes stacked in a tube closed at both ends: nothing comes out, and along z each
        # cube meets the other or the tube's end.
        with tsep.Context() as ctx:
            a = ctx.assembly(3)
            a.add_boxes("tube", [(0, 0, 0, 3, 3, 1), (0, 0, 5, 3, 3, 6), (0, 0, 1, 1, 3, 5),
                                 (2, 0, 1, 3, 3, 5), (1, 0, 1, 2, 1, 5), (1, 2, 1, 2, 3, 5)])
            a.add_boxes("low", [(1, 1, 1, 2, 2, 3)])
            a.add_boxes("high", [(1, 1, 3, 2, 2, 5)])
            r = a.check("single")
            self.assertEqual(r.verdict, "not_separable")
            b = r.axis_blocking
            self.assertEqual(sorted(b), ["high", "low", "tube"])
            self.assertEqual(b["low"]["+z"], ["tube", "high"])
            self.assertEqual(b["low"]["-z"], ["tube"])
            self.assertEqual(b["high"]["-z"], ["tube", "low"])
            self.assertTrue(all(b["low"][d] == ["tube"] for d in ("+x", "-x", "+y", "-y")))
            # A separable answer has none.
            ok = ctx.load(example("3d", "box_in_cage.json")).check("single")
            self.assertEqual(ok.axis_blocking, {})

    def test_interlocked_is_not_separable(self):
        with tsep.Context() as ctx:
            r = ctx.load(example("2d", "fig6_3b_interlocked.json")).check("sequence")
            self.assertEqual(r.verdict, "not_separable")
            self.assertEqual(r.plan, [])


class Errors(unittest.TestCase):
    def test_missing_file(self):
        with tsep.Context() as ctx:
            with self.assertRaises(tsep.FileError) as e:
                ctx.load(os.path.join(EXAMPLES, "no such file.json"))
            self.assertIsInstance(e.exception, OSError)
            self.assertIn("no such file", str(e.exception))

    def test_bad_document(self):
        with tsep.Context() as ctx:
            with self.assertRaises(tsep.BadInputError):
                ctx.loads('{"schema": "tsep-assembly"')

    def test_overlap_is_bad_input_naming_the_pair(self):
        with tsep.Context() as ctx:
            a = ctx.assembly(2)
            a.add_boxes("left", [(0, 0, 2, 2)])
            a.add_boxes("right", [(1, 0, 3, 2)])
            with self.assertRaises(tsep.BadInputError) as e:
                a.check("single")
            self.assertIn("left", str(e.exception))
            self.assertIn("right", str(e.exception))

    def test_bad_arguments(self):
        with tsep.Context() as ctx:
            a = ctx.load(example("2d", "two_hands.json"))
            with self.assertRaises(tsep.InvalidArgumentError):
                a.check("teleport")
            with self.assertRaises(tsep.InvalidArgumentError):
                a.check("sequence", target="nobody")
            with self.assertRaises(tsep.InvalidArgumentError):
                a.check("sequence", time_limit=-1)
            with self.assertRaises(tsep.BadInputError):
                a.add_boxes("", [(20, 20, 21, 21)])

    def test_closed_objects(self):
        ctx = tsep.Context()
        a = ctx.load(example("2d", "two_hands.json"))
        ctx.close()  # closes the assembly first
        self.assertTrue(a.closed)
        with self.assertRaises(tsep.InvalidArgumentError):
            a.check()
        ctx.close()  # twice is harmless
        a.close()


class Progress(unittest.TestCase):
    def test_cancel_from_callback(self):
        calls = []

        def progress(p):
            calls.append(p)
            return len(calls) >= 2  # cancel at the second call

        with tsep.Context() as ctx:
            a = ctx.load(example("2d", "partition_22266.json"))
            r = a.check("sequence", progress=progress)
        self.assertEqual((r.verdict, r.reason), ("undecided", "cancelled"))
        self.assertEqual(len(calls), 2)
        self.assertLess(calls[0].seconds, calls[1].seconds)
        self.assertEqual(r.plan, [])

    def test_exception_in_callback_is_raised(self):
        def progress(p):
            raise KeyboardInterrupt

        with tsep.Context() as ctx:
            a = ctx.load(example("2d", "partition_22266.json"))
            with self.assertRaises(KeyboardInterrupt):
                a.check("sequence", progress=progress)

    def test_memory_limit(self):
        with tsep.Context() as ctx:
            r = ctx.load(example("2d", "partition_22266.json")).check("sequence", max_memory=1)
        self.assertEqual((r.verdict, r.reason), ("undecided", "memory_limit"))

    def test_time_limit(self):
        with tsep.Context() as ctx:
            r = ctx.load(example("2d", "partition_22266.json")).check("sequence", time_limit=0.3)
        self.assertEqual((r.verdict, r.reason), ("undecided", "time_limit"))


class Threads(unittest.TestCase):
    def test_two_contexts_at_once(self):
        # Separate contexts from two threads at the same time give the single-thread answers.
        path = example("2d", "boxes_in_slots_3_closed.json")
        with tsep.Context() as ctx:
            want = comparable(ctx.load(path).check("disassemble").document)
        got, errors = [None, None], []

        def work(k):
            try:
                with tsep.Context() as ctx:
                    for _ in range(3):
                        got[k] = comparable(ctx.load(path).check("disassemble").document)
            except Exception as e:  # reported below
                errors.append(e)

        threads = [threading.Thread(target=work, args=(k,)) for k in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(errors, [])
        self.assertEqual(got, [want, want])


class Cells(unittest.TestCase):
    def test_cell_file_and_built(self):
        with tsep.Context() as ctx:
            c = ctx.load_cell(example("cells", "lemma10_step1.json"))
            r = c.test()
            self.assertEqual(r.verdict, "unbounded")
            self.assertEqual(r.direction, [0.0, 1.0])
            # x >= 0, y >= 0, x + y <= 1: bounded.
            b = ctx.cell(2)
            b.add_row([1, 0], 0)
            b.add_row([0, 1], 0)
            b.add_row([-1, -1], -1)
            self.assertEqual(b.test().verdict, "bounded")
            self.assertEqual(b.test(method="simple").verdict, "bounded")
            with self.assertRaises(tsep.InvalidArgumentError):
                b.add_row([1, 2, 3], 0)


class WithoutOpenCascade(unittest.TestCase):
    def test_meshes_and_json_never_load_opencascade(self):
        # Run in a process of its own: whether this one has read a STEP file already does not
        # matter. JSON, meshes and a check of them leave OpenCASCADE unloaded; a STEP file
        # loads it (so the probe can see it).
        # (Not importing this module: its CadFiles decorator asks tsep.cad_support(), which
        # loads the adapter by design.)
        code = (
            "import sys, tsep\n"
            "def occt_loaded():\n"
            "    with open('/proc/self/maps') as f:\n"
            "        return 'libTKernel' in f.read()\n"
            "with tsep.Context() as ctx:\n"
            "    ctx.load(sys.argv[2]).check('disassemble')\n"
            "    a = ctx.assembly(3)\n"
            "    a.add_boxes('cage', [(0, 0, 0, 3, 3, 1)])\n"
            "    a.add_boxes('lid', [(0, 0, 1, 3, 3, 2)])\n"
            "    a.check('single')\n"
            "    print('before', occt_loaded())\n"
            "    try:\n"
            "        ctx.load(sys.argv[1]).check('single')\n"
            "        print('after', occt_loaded())\n"
            "    except tsep.UnsupportedError:\n"
            "        pass  # built without the adapter\n")
        step = os.path.join(ROOT, "tests", "data", "cad", "as1-tu-203.stp")
        p = subprocess.run([sys.executable, "-c", code, step, example("3d", "box_in_cage.json")],
                           capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("before False", p.stdout)
        if "after" in p.stdout:
            self.assertIn("after True", p.stdout)


@unittest.skipUnless(CLI and tsep.cad_support()[0], "no STEP/BREP adapter")
class CadFiles(unittest.TestCase):
    def test_overlapping_brep_names_the_pairs(self):
        with tsep.Context() as ctx:
            with self.assertRaises(tsep.BadInputError) as e:
                ctx.load(os.path.join(ROOT, "tests", "data", "cad", "Motor-c.brep"))
            self.assertIn('"solid5" and "solid14"', str(e.exception))

    def test_as1_single(self):
        path = os.path.join(ROOT, "tests", "data", "cad", "as1-tu-203.stp")
        with tsep.Context() as ctx:
            a = ctx.load(path)
            self.assertEqual(a.file_format, "step")
            self.assertEqual(len(a), 18)
            info = a.cad_info()
            self.assertEqual(info["units"], "mm")
            self.assertGreater(info["tolerance"], 0)
            r = a.check("single")
            self.assertEqual(comparable(r.document),
                             comparable(cli_document(path, "--query", "single")))


class Overlap(unittest.TestCase):
    """The overlap query and pair rules through the package (docs/overlap.md)."""

    def peg_and_cover(self, ctx):
        a = ctx.assembly(2)
        a.add_boxes("frame", [(-10, -5, -1, 0), (1, -5, 10, 0), (-1, -5, 1, -2)], fixed=True)
        a.add_boxes("cover", [(-6, 2.75, 6, 4)], fixed=True)
        a.add_boxes("P", [(-4, 0, 4, 1), (-1, -2, 1, 0)])
        return a

    def test_peg_too_long(self):
        with tsep.Context() as ctx, self.peg_and_cover(ctx) as a:
            with a.check("overlap") as r:
                self.assertEqual(r.verdict, "not_separable")
                o = r.overlap
                self.assertEqual((o["total"], o["least_contact_max"], o["minimal"]),
                                 (0.25, 0.125, True))
                self.assertEqual(sorted(tuple(p["parts"]) for p in o["pairs"]),
                                 [("cover", "P"), ("frame", "P")])
                self.assertTrue(r.plan)
            with a.check("overlap", max_overlap=0.1) as r:
                self.assertEqual(r.verdict, "not_separable")
                self.assertIsNone(r.overlap["total"])
                self.assertEqual(r.plan, [])
            with a.check("sequence") as r:
                self.assertIsNone(r.overlap)
            # The frame may not give way: the cover takes all of it.
            a.set_pair_rule("frame", "P", overlap=False)
            with a.check("overlap") as r:
                self.assertEqual(r.overlap["least_contact_max"], 0.25)
                self.assertEqual([p["parts"] for p in r.overlap["pairs"]], [["cover", "P"]])
            # A press fit between the cover and P frees it.
            a.set_pair_rule("P", "cover", tolerance=0.25)
            with a.check("sequence") as r:
                self.assertEqual(r.verdict, "separable")
            with self.assertRaises(tsep.InvalidArgumentError):
                a.set_pair_rule("P", "P", tolerance=0.25)
            with self.assertRaises(tsep.InvalidArgumentError):
                a.check("overlap", max_overlap=float("inf"))

    def test_clearance(self):
        # The peg has 1/4 on each side in the neck: the file's clearance of 1/4 lets it out.
        path = example("2d", "clearance_neck.json")
        with tsep.Context() as ctx, ctx.load(path) as a:
            with a.check("sequence") as r:
                self.assertEqual(r.verdict, "separable")
                self.assertTrue(r.verified)
            a.set_pair_clearance("P", "frame", 0.25 + 2.0 ** -20)
            with a.check("sequence") as r:
                self.assertEqual(r.verdict, "not_separable")
            a.set_pair_clearance("frame", "P", 1.5)
            with self.assertRaises(tsep.BadInputError) as e:
                a.check("sequence")
            self.assertIn("closer than their clearance", str(e.exception))
            a.set_pair_clearance("frame", "P", 0)  # no rule: contact allowed
            with a.check("single") as r:
                self.assertEqual(r.verdict, "separable")
            with self.assertRaises(tsep.InvalidArgumentError):
                a.set_pair_clearance("frame", "P", -1)

    @unittest.skipUnless(CLI, "TSEP_CLI not set")
    def test_same_as_command(self):
        path = example("2d", "lock_bolt_narrow.json")
        with tsep.Context() as ctx, ctx.load(path) as a, a.check("overlap") as r:
            self.assertEqual(comparable(r.to_dict()),
                             comparable(cli_document(path, "--query", "overlap")))


if __name__ == "__main__":
    unittest.main()
