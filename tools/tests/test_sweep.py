"""Sweep runner, against a fake LAMMPS that records its invocations."""

import csv
import io
import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import textwrap
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from seaice import sweep

# a stand-in for lmp: writes log.lammps and stress.txt (peak 1e5 hmin^1.5) from its -var
# arguments, burns `sleep` CPU seconds (and `child` more in a child process), fails when
# hmin equals $FAKE_FAIL, and appends 'start NAME TIME' and 'end NAME TIME' to $FAKE_RECORD
FAKE = textwrap.dedent("""\
    #!/usr/bin/python3
    import os, subprocess, sys, time
    args = sys.argv[1:]
    v = {args[i + 1]: args[i + 2] for i in range(len(args) - 2) if args[i] == "-var"}
    name = os.path.basename(os.getcwd())
    def record(what):
        with open(os.environ["FAKE_RECORD"], "a") as f:
            f.write(f"{what} {name} {time.time()!r} {' '.join(args)}\\n")
    record("start")
    burn = "import time\\nt0 = time.process_time()\\nwhile time.process_time() - t0 < {}: pass"
    if "child" in v:  # a child process burning CPU, as mpirun's ranks do
        subprocess.run([sys.executable, "-c", burn.format(v["child"])])
    exec(burn.format(v.get("sleep", "0.3")))
    log = open(args[args.index("-log") + 1], "w")
    log.write("LAMMPS (fake)\\n")
    if v.get("hmin") == os.environ.get("FAKE_FAIL"):
        log.write("ERROR: fake failure for hmin " + v["hmin"] + "\\n")
        sys.exit(1)
    h = float(v["hmin"])
    with open("stress.txt", "w") as f:
        f.write("# fake\\n# TimeStep v_strain v_stress\\n")
        for i in range(100):
            s = i / 100
            f.write(f"{i} {s} {1e5 * h**1.5 * (s / 0.3 if s <= 0.3 else 0.2)}\\n")
    log.write("Total wall time: 0:00:01\\n")
    record("end")
    """)


def processes_in(folder):
    """PIDs of the processes whose working directory lies in `folder` (orphaned runs)."""
    out = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            cwd = os.readlink(f"/proc/{pid}/cwd")
        except OSError:
            continue
        if cwd == folder or cwd.startswith(folder + os.sep):
            out.append(int(pid))
    return out


class TestSweep(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.mkdtemp()
        self.lmp = os.path.join(self.tmp, "fake_lmp")
        with open(self.lmp, "w") as f:
            f.write(FAKE)
        os.chmod(self.lmp, 0o755)
        with open(os.path.join(self.tmp, "in.fake"), "w") as f:
            f.write("# deck\n")
        with open(os.path.join(self.tmp, "extra.txt"), "w") as f:
            f.write("extra\n")
        self.record = os.path.join(self.tmp, "record.txt")
        self.environ = dict(os.environ)  # given back in tearDown: later tests need the plugin
        os.environ["FAKE_RECORD"] = self.record
        os.environ.pop("FAKE_FAIL", None)
        os.environ.pop("SEAICE_PLUGIN", None)

    def tearDown(self):
        os.environ.clear()
        os.environ.update(self.environ)
        shutil.rmtree(self.tmp)

    def grid(self, text):
        path = os.path.join(self.tmp, "g.toml")
        with open(path, "w") as f:
            f.write(textwrap.dedent(text))
        return path

    def standard(self, jobs=2):
        return self.grid(f"""\
            deck = "in.fake"
            copy = ["extra.txt"]
            jobs = {jobs}
            analyze = "seaice analyze ridging stress.txt --x v_strain --y v_stress --json"
            [vars]
            short = 1
            [grid]
            hmin = [0.25, 0.5, 1.0]
            dt = [1e-5, 2e-5]
            [[case]]
            hmin = 2.0
            dt = 1e-5
            sleep = 0.1
            child = 0.5
            """)

    def run_sweep(self, path, **kw):
        err = io.StringIO()
        s = sweep.Sweep(path, lmp=self.lmp, stream=err, **kw)
        failed = s.run()
        return s, failed, err.getvalue()

    def records(self, what):
        if not os.path.exists(self.record):
            return []
        with open(self.record) as f:
            return [l.split() for l in f if l.startswith(what + " ")]

    def test_expand(self):
        g = sweep.load_grid(self.standard())
        cases = sweep.expand(g)
        self.assertEqual(len(cases), 3 * 2 + 1)
        self.assertEqual(cases[0]["name"], "hmin=0.25_dt=1e-05")
        self.assertEqual(cases[0]["vars"], {"short": 1, "hmin": 0.25, "dt": 1e-5})
        self.assertEqual({(c["vars"]["hmin"], c["vars"]["dt"]) for c in cases[:6]},
                         {(h, d) for h in (0.25, 0.5, 1.0) for d in (1e-5, 2e-5)})
        self.assertEqual(cases[6]["name"], "hmin=2.0_dt=1e-05_sleep=0.1_child=0.5")
        cmd = sweep.case_command(cases[0], "in.fake", ["lmp", "-var", "plugin", "yes"], 2)
        self.assertEqual(cmd[:4], ["mpirun", "-np", "2", "--oversubscribe"])
        i = cmd.index("lmp")
        self.assertEqual(cmd[i:i + 5], ["lmp", "-in", "in.fake", "-log", "log.lammps"])
        self.assertIn("-var hmin 0.25", " ".join(cmd))
        self.assertIn("-var plugin yes", " ".join(cmd))
        with self.assertRaisesRegex(ValueError, "unknown key.*gird"):
            sweep.load_grid(self.grid('deck = "in.fake"\n[gird]\nh = [1]\n'))

    def test_sweep_concurrency_csv_and_rerun(self):
        path = self.standard(jobs=2)
        s, failed, err = self.run_sweep(path)
        self.assertEqual(failed, [])
        starts, ends = self.records("start"), self.records("end")
        self.assertEqual(len(starts), 7)
        self.assertEqual(len({r[1] for r in starts}), 7)
        # at most 2 at once, and 2 at once at some time
        events = sorted([(float(r[2]), 1) for r in starts] + [(float(r[2]), -1) for r in ends])
        level, most = 0, 0
        for _, step in events:
            level += step
            most = max(most, level)
        self.assertEqual(most, 2)
        # the case folder has the deck and the extra file, done.json with figures
        folder = os.path.join(self.tmp, "g.runs", "hmin=0.5_dt=2e-05")
        self.assertTrue(os.path.exists(os.path.join(folder, "extra.txt")))
        with open(os.path.join(folder, "done.json")) as f:
            done = json.load(f)
        self.assertEqual(done["status"], "ok")
        self.assertAlmostEqual(done["figures"]["peak"], 1e5 * 0.5**1.5)
        self.assertAlmostEqual(done["figures"]["level"], 0.2e5 * 0.5**1.5)
        self.assertGreater(done["cpu_s"], 0.2)   # the fake burns 0.3 s of CPU
        self.assertEqual(done["lammps_wall_s"], 1)
        # the CPU time of a case includes its child processes: 0.1 s + 0.5 s in a child
        with open(os.path.join(self.tmp, "g.runs", "hmin=2.0_dt=1e-05_sleep=0.1_child=0.5",
                               "done.json")) as f:
            self.assertGreater(json.load(f)["cpu_s"], 0.55)
        with open(os.path.join(self.tmp, "results.csv")) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 7)
        for r in rows:
            self.assertAlmostEqual(float(r["peak"]), 1e5 * float(r["hmin"])**1.5)
            self.assertAlmostEqual(float(r["drop_ratio"]), 5.0)
        self.assertIn("7 done, 0 running, 0 failed, 0 left", err)
        # a second sweep runs nothing
        self.run_sweep(path)
        self.assertEqual(len(self.records("start")), 7)
        # a case without done.json (interrupted) runs again, alone
        os.remove(os.path.join(folder, "done.json"))
        self.run_sweep(path)
        starts = self.records("start")
        self.assertEqual(len(starts), 8)
        self.assertEqual(starts[-1][1], "hmin=0.5_dt=2e-05")
        # a changed common value makes every case stale: the CSV lists none until they rerun
        with open(path) as f:
            text = f.read()
        with open(path, "w") as f:
            f.write(text.replace("short = 1", "short = 0"))
        s = sweep.Sweep(path, lmp=self.lmp, stream=io.StringIO())
        self.assertEqual(len(s.todo()), 7)
        s.write_csv()
        with open(os.path.join(self.tmp, "results.csv")) as f:
            self.assertEqual(list(csv.DictReader(f)), [])

    def test_failing_case(self):
        os.environ["FAKE_FAIL"] = "0.5"
        path = self.standard(jobs=3)
        s, failed, err = self.run_sweep(path)
        self.assertEqual(sorted(d["name"] for d in failed),
                         ["hmin=0.5_dt=1e-05", "hmin=0.5_dt=2e-05"])
        self.assertIn("ERROR: fake failure for hmin 0.5", err)   # the log's tail
        self.assertEqual(len(self.records("end")), 5)            # the others completed
        with open(os.path.join(self.tmp, "results.csv")) as f:
            status = {r["case"]: r["status"] for r in csv.DictReader(f)}
        self.assertEqual(status["hmin=0.5_dt=1e-05"], "exit 1")
        self.assertEqual(status["hmin=1.0_dt=1e-05"], "ok")
        # failed cases stay failed on a plain rerun, and run again with retry_failed
        del os.environ["FAKE_FAIL"]
        self.run_sweep(path)
        self.assertEqual(len(self.records("start")), 7)
        s, failed, err = self.run_sweep(path, retry_failed=True)
        self.assertEqual(failed, [])
        self.assertEqual(len(self.records("start")), 9)

    def test_sigterm_stops_the_cases_and_they_rerun(self):
        # as Slurm's time limit or `kill PID` does: the running cases (and their children)
        # stop, none of them is counted done, and the next sweep runs them again
        path = self.grid("""\
            deck = "in.fake"
            jobs = 2
            [grid]
            hmin = [0.5, 1.0, 2.0]
            [vars]
            sleep = 60
            child = 60
            """)
        seaice = os.path.join(sweep.TOOLS_BIN, "seaice")
        proc = subprocess.Popen([sys.executable, seaice, "sweep", path, "--lmp", self.lmp],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        end = time.monotonic() + 30
        while len(self.records("start")) < 2 and time.monotonic() < end:
            time.sleep(0.1)
        self.assertEqual(len(self.records("start")), 2)
        time.sleep(0.5)  # the fakes start their children
        proc.send_signal(signal.SIGTERM)
        out = proc.communicate(timeout=30)[0]
        self.assertEqual(proc.returncode, 128 + signal.SIGTERM, out)
        self.assertIn("stopped by SIGTERM; 2 running case(s) stopped", out)
        runs = os.path.join(self.tmp, "g.runs")
        self.assertEqual(processes_in(runs), [], "a case's process outlived the sweep")
        self.assertEqual(self.records("end"), [])
        s = sweep.Sweep(path, lmp=self.lmp, stream=io.StringIO())
        self.assertEqual(len(s.todo()), 3)  # none done: all rerun

    def test_analyze_failure_and_dry_run(self):
        path = self.grid("""\
            deck = "in.fake"
            analyze = "seaice analyze ridging stress.txt --y v_nothere"
            [grid]
            hmin = [1.0]
            """)
        out = io.StringIO()
        sweep.dry_run(sweep.Sweep(path, lmp=self.lmp), stream=out)
        self.assertIn("-in in.fake -log log.lammps -var hmin 1.0", out.getvalue())
        self.assertEqual(self.records("start"), [])
        s, failed, err = self.run_sweep(path)
        self.assertEqual(len(failed), 1)
        self.assertIn("analyze failed", failed[0]["status"])
        self.assertIn("v_nothere", failed[0]["status"])

    def test_parse_figures(self):
        self.assertEqual(sweep.parse_figures('{"peak": 2.0, "n": 3}'), {"peak": 2.0, "n": 3})
        self.assertEqual(sweep.parse_figures("peak = 2\nnote = big\n"),
                         {"peak": 2.0, "note": "big"})
        with self.assertRaises(ValueError):
            sweep.parse_figures("nothing here")


if __name__ == "__main__":
    unittest.main()
