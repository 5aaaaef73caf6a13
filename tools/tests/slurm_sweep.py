"""`seaice sweep --scheduler slurm` against a real single-node Slurm (slurm_cluster), with this
target's LAMMPS (SEAICE_LMP, SEAICE_PLUGIN) under srun.  Run by ctest as sweep_slurm:

    python3 -m tests.slurm_sweep     (in tools/; exit 77 = skipped: Slurm cannot start here)
"""

import csv
import io
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import tempfile
import textwrap
import time
import unittest

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from seaice import slurm, sweep  # noqa: E402
from tests.slurm_cluster import SlurmCluster, Unavailable  # noqa: E402
from tests.test_sweep import processes_in  # noqa: E402

SEAICE = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "bin",
                      "seaice")

# a few free disks; bad = 1 stops with an ERROR, steps sets the run's length
DECK = textwrap.dedent("""\
    variable plugin index no
    variable so index none
    if "${plugin} == yes" then "plugin load ${so}"
    variable hmin index 1
    variable bad index 0
    variable steps index 200
    units si
    dimension 2
    atom_style sphere
    region box block 0 10 0 10 -0.5 0.5
    create_box 1 box
    create_atoms 1 single 2 2 0
    create_atoms 1 single 8 8 0
    set group all diameter ${hmin}
    velocity all set 0.1 0.05 0
    fix nve all nve/sphere disc
    fix 2d all enforce2d
    if "${bad} == 1" then "fix oops all no/such/style"
    timestep 0.001
    thermo 100
    run ${steps}
    """)


class TestSlurmSweep(unittest.TestCase):
    cluster = None

    @classmethod
    def setUpClass(cls):
        if cls.cluster is None:
            raise unittest.SkipTest("no Slurm: run this file as a script (main)")
        os.environ.update(cls.cluster.env)  # SLURM_CONF for sbatch, squeue, scancel

    def tearDown(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def grid(self, text):
        self.tmp = tempfile.mkdtemp(prefix="seaice-slurm-sweep-")
        with open(os.path.join(self.tmp, "in.disks"), "w") as f:
            f.write(DECK)
        path = os.path.join(self.tmp, "grid.toml")
        with open(path, "w") as f:
            f.write(textwrap.dedent(text))
        return path

    def test_array_failure_resume_and_csv(self):
        path = self.grid("""\
            deck = "in.disks"
            np = 2
            [grid]
            hmin = [0.5, 1.0]
            [[case]]
            hmin = 2.0
            bad = 1
            [slurm]
            sbatch = ["--time=00:05:00"]
            """)
        out = io.StringIO()
        s = sweep.Sweep(path, stream=out)
        self.assertEqual(slurm.run_slurm(s, poll=0.5), 1, out.getvalue())
        text = out.getvalue()
        self.assertIn("submitted 3 case(s) as Slurm job array", text)
        self.assertRegex(text, r"FAILED hmin=2.0_bad=1: (exit 1|ERROR in log)")
        self.assertIn("no/such/style", text)  # the tail of its log
        with open(os.path.join(self.tmp, "results.csv")) as f:
            rows = {r["case"]: r for r in csv.DictReader(f)}
        self.assertEqual(set(rows), {"hmin=0.5", "hmin=1.0", "hmin=2.0_bad=1"})
        self.assertEqual(rows["hmin=0.5"]["status"], "ok")
        self.assertNotEqual(rows["hmin=2.0_bad=1"]["status"], "ok")
        # srun started the case's 2 ranks
        with open(os.path.join(s.out, "hmin=1.0", "log.lammps")) as f:
            self.assertIn("2 by 1 by 1 MPI processor grid", f.read())

        # resume: only the case without done.json is submitted again; the same CSV
        os.remove(os.path.join(s.out, "hmin=0.5", "done.json"))
        out = io.StringIO()
        s = sweep.Sweep(path, stream=out)
        self.assertEqual(slurm.run_slurm(s, poll=0.5), 1)
        self.assertIn("2 of 3 cases already done", out.getvalue())
        self.assertIn("submitted 1 case(s)", out.getvalue())
        with open(os.path.join(self.tmp, "results.csv")) as f:
            self.assertEqual(len(list(csv.DictReader(f))), 3)
        # and nothing at all when all are done
        out = io.StringIO()
        self.assertEqual(slurm.run_slurm(sweep.Sweep(path, stream=out), poll=0.5), 1)
        self.assertNotIn("submitted", out.getvalue())

    def test_sigterm_cancels_the_array_and_the_case_reruns(self):
        path = self.grid("""\
            deck = "in.disks"
            [vars]
            steps = 100000000
            [grid]
            hmin = [1.0]
            """)
        proc = subprocess.Popen([sys.executable, SEAICE, "sweep", path, "--scheduler", "slurm"],
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        folder = os.path.join(self.tmp, "grid.runs", "hmin=1.0")
        log = os.path.join(folder, "log.lammps")
        end = time.monotonic() + 60
        while time.monotonic() < end:  # until LAMMPS is running the case
            if os.path.exists(log) and "Step" in pathlib.Path(log).read_text(errors="replace"):
                break
            time.sleep(0.3)
        else:
            proc.kill()
            self.fail("the case never started: " + proc.communicate()[0])
        proc.send_signal(signal.SIGTERM)
        text = proc.communicate(timeout=120)[0]
        self.assertEqual(proc.returncode, 128 + signal.SIGTERM, text)
        self.assertIn("cancelled Slurm job", text)
        job = json.loads(pathlib.Path(self.tmp, "grid.runs", "slurm", "job.json").read_text())
        self.assertFalse(slurm.active(job["job"]))
        time.sleep(1)
        self.assertEqual(processes_in(folder), [], "a run of the case is still alive")
        self.assertFalse(os.path.exists(os.path.join(folder, "done.json")))
        s = sweep.Sweep(path, stream=io.StringIO())
        self.assertEqual([c["name"] for c in s.todo()], ["hmin=1.0"])  # it reruns


def main():
    try:
        cluster = SlurmCluster(cpus=2).__enter__()
    except (Unavailable, OSError, subprocess.CalledProcessError) as e:
        print(f"!!! SKIPPED sweep_slurm: a single-node Slurm cannot start here: {e}",
              file=sys.stderr)
        return 77
    try:
        TestSlurmSweep.cluster = cluster
        r = unittest.main(module=__name__, exit=False, argv=[sys.argv[0], "-v"]).result
    finally:
        cluster.__exit__(None, None, None)  # its daemons stopped, its folder removed
    return 0 if r.wasSuccessful() and r.testsRun else 1


if __name__ == "__main__":
    sys.exit(main())
