"""bench/contacts.py's summary: the first variant's time over each variant's, round by round
(median, min, max), and the load average of each round, against a stand-in for LAMMPS."""

import contextlib
import importlib.util
import io
import os
import sys
import unittest
from unittest import mock

BENCH = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                     "bench", "contacts.py")


def load_contacts():
    spec = importlib.util.spec_from_file_location("bench_contacts", BENCH)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


class TestContactsSummary(unittest.TestCase):
    def setUp(self):
        self.contacts = load_contacts()

    def test_over_base_is_base_over_variant(self):
        ratios, med, lo, hi = self.contacts.over_base([10.0, 12.0, 9.0], [8.0, 10.0, 10.0])
        self.assertEqual(ratios, [1.25, 1.2, 0.9])
        self.assertEqual((med, lo, hi), (1.2, 0.9, 1.25))

    def test_rounds_print_load_and_gran_over_variant(self):
        # Pair CPU seconds per run, in the order the rounds alternate them: gran, floe
        pair = iter([10.0, 8.0, 12.0, 10.0, 9.0, 10.0])
        loads = iter([(1.5, 1.0, 0.5), (2.5, 1.2, 0.6), (3.5, 1.4, 0.7)])

        def fake_run(lmp, deck, variables, extra):
            t = next(pair)
            return t, t, 1e9 / 500, None    # wall, CPU, neighbors (1 ns = 1 s here), contacts

        argv = ["contacts.py", "--scene", "chute", "--steps", "500", "--repeat", "3",
                "--variants", "gran tdamp,floe defaults simd no"]
        out = io.StringIO()
        with mock.patch.object(self.contacts, "run", fake_run), \
                mock.patch.object(self.contacts.os, "getloadavg", lambda: next(loads)), \
                mock.patch.object(sys, "argv", argv), contextlib.redirect_stdout(out):
            self.contacts.main()
        text = out.getvalue()
        self.assertIn("round 1: load average 1.50 1.00 0.50; CPU ns gran tdamp 10.00, "
                      "floe defaults simd no 8.00", text)
        self.assertIn("round 3: load average 3.50", text)
        self.assertIn("3 alternating rounds (load average 1.50 to 3.50)", text)
        line = [s for s in text.splitlines() if s.strip().startswith("floe defaults simd no")][0]
        self.assertIn("gran tdamp over it (CPU, median of the rounds' ratios) 1.20 "
                      "(min 0.90, max 1.25)", line)

    def test_pair_time_from_the_timer_table(self):
        # LAMMPS's `timer full` table: the Pair row's avg time and %CPU
        out = ("Total # of neighbors = 115330\n"
               "Section |  min time  |  avg time  |  max time  |%varavg| %CPU | %total\n"
               "Pair    | 1.9        | 2.0        | 2.1        |   0.0 | 50.0 | 60.00\n")
        with mock.patch.object(self.contacts.subprocess, "run",
                               lambda *a, **k: mock.Mock(stdout=out)):
            pair, cpu, neighs, ncontacts = self.contacts.run("lmp", "in.chute", {}, [])
        self.assertEqual((pair, cpu, neighs, ncontacts), (2.0, 1.0, 115330.0, None))


if __name__ == "__main__":
    unittest.main()
