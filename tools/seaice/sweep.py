"""Parameter sweeps: a TOML grid file in, one folder per case, one CSV out.

A case is done when its folder holds done.json (parameters, status, figures, times); a
rerun skips done cases, so an interrupted sweep resumes where it stopped.  The cases run as
local processes (Sweep.run: mpirun for their ranks) or as the tasks of a Slurm job array
(Sweep.run_slurm: one task per case, srun for its ranks).  SIGTERM (a kill, Slurm's time limit
or scancel) and Ctrl-C stop the running cases; a case stopped mid-run has no done.json and
runs again next time.
"""

import csv
import itertools
import json
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import time
import tomllib

KEYS = {"deck", "copy", "np", "jobs", "analyze", "vars", "grid", "case", "slurm"}
SLURM_KEYS = {"sbatch", "srun"}
TOOLS_BIN = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "bin")


def load_grid(path):
    """Read and check a grid file; returns its dict with defaults filled in."""
    with open(path, "rb") as f:
        try:
            g = tomllib.load(f)
        except tomllib.TOMLDecodeError as e:
            raise ValueError(f"{path}: {e}") from None
    unknown = set(g) - KEYS
    if unknown:
        raise ValueError(f"{path}: unknown key(s) {', '.join(sorted(unknown))}; "
                         f"known: {', '.join(sorted(KEYS))}")
    if "deck" not in g:
        raise ValueError(f"{path}: no 'deck' (the LAMMPS input file, relative to the grid file)")
    g.setdefault("copy", [])
    g.setdefault("np", 1)
    g.setdefault("jobs", 1)
    g.setdefault("vars", {})
    g.setdefault("grid", {})
    g.setdefault("case", [])
    for k, v in g["grid"].items():
        if not isinstance(v, list) or not v:
            raise ValueError(f"{path}: grid '{k}' must be a non-empty list of values")
    g.setdefault("slurm", {})
    unknown = set(g["slurm"]) - SLURM_KEYS
    if unknown:
        raise ValueError(f"{path}: unknown key(s) in [slurm]: {', '.join(sorted(unknown))}; "
                         f"known: {', '.join(sorted(SLURM_KEYS))}")
    for k in SLURM_KEYS:
        v = g["slurm"].setdefault(k, [])
        if not isinstance(v, list) or not all(isinstance(a, str) for a in v):
            raise ValueError(f"{path}: [slurm] {k} must be a list of strings (options)")
    return g


def _text(v):
    return repr(v) if isinstance(v, float) else str(v)


def expand(g):
    """The cases of a grid: dicts (name, vars, varied) for the cross product of [grid], then
    every [[case]]; vars are the [vars] overridden by the case's own values, and the name
    (the case's folder) is made from the varied ones: 'hmin=0.5_dt=1e-05'."""
    keys = list(g["grid"])
    points = [dict(zip(keys, p)) for p in itertools.product(*g["grid"].values())] if keys else []
    if not keys and not g["case"]:
        points = [{}]
    cases, names = [], set()
    for varied in points + [dict(c) for c in g["case"]]:
        name = "_".join(f"{k}={_text(v)}" for k, v in varied.items()) or "case"
        name = re.sub(r"[^A-Za-z0-9._=+-]", "_", name)
        if name in names:
            raise ValueError(f"two cases with the same parameters: {name}")
        names.add(name)
        cases.append(dict(name=name, vars={**g["vars"], **varied}, varied=varied))
    return cases


def lammps_command(lmp=None):
    """The LAMMPS executable (--lmp, else $SEAICE_LMP, else lmp_seaice on PATH) and the
    -var arguments that load $SEAICE_PLUGIN (as the example decks expect)."""
    exe = lmp or os.environ.get("SEAICE_LMP") or shutil.which("lmp_seaice")
    if not exe:
        raise ValueError("no LAMMPS: give --lmp PATH, set SEAICE_LMP, or put lmp_seaice on PATH")
    if not shutil.which(exe):
        raise ValueError(f"LAMMPS executable '{exe}' not found or not executable")
    plugin = os.environ.get("SEAICE_PLUGIN")
    return [exe] + (["-var", "plugin", "yes", "-var", "so", plugin] if plugin else [])


def case_command(case, deck, lmp_cmd, np, srun=None):
    """The command line of one case: under mpirun when np > 1, or, inside a Slurm job (srun:
    a list of srun options), always under srun with np tasks."""
    mpi = []
    if srun is not None:
        mpi = ["srun", f"--ntasks={np}"] + list(srun)
    elif np > 1:
        if not shutil.which("mpirun"):
            raise ValueError(f"np = {np} needs mpirun, which is not on PATH")
        mpi = ["mpirun", "-np", str(np), "--oversubscribe"]
        if os.geteuid() == 0:
            mpi.append("--allow-run-as-root")
    cmd = mpi + lmp_cmd[:1] + ["-in", deck, "-log", "log.lammps"] + lmp_cmd[1:]
    for k, v in case["vars"].items():
        cmd += ["-var", k, _text(v)]
    return cmd


def read_done(folder):
    """The done.json of a case folder, or None."""
    try:
        with open(os.path.join(folder, "done.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def parse_figures(text):
    """Figures printed by an analyze command: a JSON object, or 'key = value' lines."""
    try:
        data = json.loads(text)
        if isinstance(data, dict):
            return {k: v for k, v in data.items() if not isinstance(v, (dict, list))}
    except ValueError:
        pass
    out = {}
    for line in text.splitlines():
        if "=" in line:
            k, v = (s.strip() for s in line.split("=", 1))
            try:
                out[k] = float(v)
            except ValueError:
                out[k] = v
    if not out:
        raise ValueError("printed neither JSON nor 'key = value' lines")
    return out


def lammps_wall_time(log):
    """Seconds of LAMMPS's 'Total wall time: H:MM:SS' line, or None."""
    m = re.search(r"Total wall time: (\d+):(\d+):(\d+)", log)
    return int(m[1]) * 3600 + int(m[2]) * 60 + int(m[3]) if m else None


def _tail(folder, n=10):
    for name in ("log.lammps", "stderr.txt", "stdout.txt"):
        try:
            with open(os.path.join(folder, name), errors="replace") as f:
                lines = f.read().splitlines()
        except OSError:
            continue
        if lines:
            return f"{name}:\n" + "\n".join("    " + l for l in lines[-n:])
    return "(no output)"


class Stopped(Exception):
    """A sweep stopped by a signal (SIGTERM, SIGINT); `signum` says which."""

    def __init__(self, signum):
        super().__init__(f"stopped by {signal.Signals(signum).name}")
        self.signum = signum


class _on_signals:
    """Within it, SIGTERM raises Stopped (SIGINT: KeyboardInterrupt, as always)."""

    def __enter__(self):
        def stop(signum, frame):
            raise Stopped(signum)
        self.old = signal.signal(signal.SIGTERM, stop)
        return self

    def __exit__(self, *exc):
        signal.signal(signal.SIGTERM, self.old)
        return False


def _stop_group(pid, grace=10.0):
    """SIGTERM to a case's process group (its own session), SIGKILL after `grace` seconds;
    reaps the case's process."""
    for sig, wait in ((signal.SIGTERM, grace), (signal.SIGKILL, None)):
        try:
            os.killpg(pid, sig)
        except OSError:
            pass
        end = time.monotonic() + (wait or 5.0)
        while time.monotonic() < end:
            try:
                if os.waitpid(pid, os.WNOHANG)[0]:
                    return
            except ChildProcessError:
                return
            time.sleep(0.05)


def _clock(s):
    s = int(round(s))
    return f"{s // 3600}:{s // 60 % 60:02d}:{s % 60:02d}"


class Sweep:
    """Runs the cases of a grid file; see run()."""

    def __init__(self, grid_path, out=None, csv_path=None, jobs=None, np=None, lmp=None,
                 retry_failed=False, stream=sys.stderr, srun=None):
        self.grid_path = os.path.abspath(grid_path)
        self.dir = os.path.dirname(self.grid_path)
        self.g = load_grid(grid_path)
        stem = os.path.splitext(os.path.basename(grid_path))[0]
        self.out = os.path.abspath(out or os.path.join(self.dir, stem + ".runs"))
        self.csv = os.path.abspath(csv_path or os.path.join(self.dir, "results.csv"))
        self.jobs = max(1, jobs or self.g["jobs"])
        self.np = np or self.g["np"]
        self.lmp = lmp
        self.jobs_given = jobs
        self.srun = srun  # inside a Slurm task: the case runs under srun with these options
        self.retry_failed = retry_failed
        self.stream = stream
        self.cases = expand(self.g)
        self.files = [self.g["deck"]] + list(self.g["copy"])
        for f in self.files:
            if not os.path.isfile(os.path.join(self.dir, f)):
                raise ValueError(f"{grid_path}: no file '{f}' beside the grid file")

    def folder(self, case):
        return os.path.join(self.out, case["name"])

    def done(self, case):
        """The case's done.json, or None when it has none or one of other parameters."""
        d = read_done(self.folder(case))
        return d if d and d.get("vars") == case["vars"] else None

    def todo(self):
        """Cases to run: not done, or failed (with retry_failed)."""
        out = []
        for c in self.cases:
            d = self.done(c)
            if d is None or (self.retry_failed and d["status"] != "ok"):
                out.append(c)
        return out

    def commands(self):
        lmp_cmd = lammps_command(self.lmp)
        return [(c, case_command(c, os.path.basename(self.g["deck"]), lmp_cmd, self.np,
                                 self.srun))
                for c in self.todo()]

    def _start(self, case, cmd):
        folder = self.folder(case)
        os.makedirs(folder, exist_ok=True)
        for name in ("done.json", "log.lammps"):
            if os.path.exists(os.path.join(folder, name)):
                os.remove(os.path.join(folder, name))
        for f in self.files:
            shutil.copy2(os.path.join(self.dir, f), folder)
        with open(os.path.join(folder, "stdout.txt"), "w") as so, \
                open(os.path.join(folder, "stderr.txt"), "w") as se:
            return subprocess.Popen(cmd, cwd=folder, stdout=so, stderr=se,
                                    stdin=subprocess.DEVNULL, start_new_session=True,
                                    env=self._env())

    def _env(self):
        env = dict(os.environ)
        env["PATH"] = TOOLS_BIN + os.pathsep + env.get("PATH", "")
        return env

    def _finish(self, case, rc, usage, wall):
        """Status, figures and times of a finished run; writes done.json."""
        folder = self.folder(case)
        try:
            with open(os.path.join(folder, "log.lammps"), errors="replace") as f:
                log = f.read()
        except OSError:
            log = ""
        status, figures = "ok", {}
        if rc != 0:
            status = f"exit {rc}"
        elif re.search(r"^ERROR", log, re.M):
            status = "ERROR in log"
        elif self.g.get("analyze"):
            a = subprocess.run(self.g["analyze"], shell=True, cwd=folder, capture_output=True,
                               text=True, env=self._env())
            with open(os.path.join(folder, "analyze.txt"), "w") as f:
                f.write(a.stdout + a.stderr)
            try:
                if a.returncode != 0:
                    last = a.stderr.strip().splitlines() or [f"exit {a.returncode}"]
                    raise ValueError(last[-1])
                figures = parse_figures(a.stdout)
            except ValueError as e:
                status = f"analyze failed: {e}"
        done = dict(name=case["name"], vars=case["vars"], status=status,
                    cpu_s=usage.ru_utime + usage.ru_stime, wall_s=wall,
                    lammps_wall_s=lammps_wall_time(log), figures=figures)
        with open(os.path.join(folder, "done.json.tmp"), "w") as f:
            json.dump(done, f, indent=1)
        os.replace(os.path.join(folder, "done.json.tmp"), os.path.join(folder, "done.json"))
        return done

    def _progress(self, ndone, nfailed, nrunning, nleft, t0, final=False):
        elapsed = time.monotonic() - t0
        finished = ndone + nfailed
        eta = f"{_clock(elapsed / finished * (nrunning + nleft))}" if finished else "?"
        line = (f"sweep: {ndone} done, {nrunning} running, {nfailed} failed, {nleft} left; "
                f"elapsed {_clock(elapsed)}, left ~{eta}")
        tty = self.stream.isatty()
        self.stream.write(("\r" + line + ("\n" if final else "")) if tty else line + "\n")
        self.stream.flush()

    @staticmethod
    def _reap(running):
        """Wait for one of the running cases (only those: other children of this process
        stay alone); returns its pid, wait status and resource usage (of its process tree)."""
        while True:
            for pid in running:
                got, status_code, usage = os.wait4(pid, os.WNOHANG)
                if got:
                    return pid, status_code, usage
            time.sleep(0.05)

    def run(self):
        """Run every case still to do, `jobs` at a time; write the CSV; return the list of
        done.json dicts of the failed cases (all cases of the grid, not only this run's).
        SIGTERM or Ctrl-C stops the running cases (Stopped, KeyboardInterrupt): they rerun
        next time."""
        todo = self.commands()
        skipped = len(self.cases) - len(todo)
        if skipped:
            self.stream.write(f"sweep: {skipped} of {len(self.cases)} cases already done\n")
        try:
            with _on_signals():
                self._run_cases(todo)
        except (KeyboardInterrupt, Stopped):
            self.write_csv()
            raise
        self.write_csv()
        return self.report_failed(self.cases)

    def report_failed(self, cases):
        """List the failed ones of `cases` with the tail of their log; returns their done."""
        failed = [d for d in map(self.done, cases) if d and d["status"] != "ok"]
        for d in failed:
            self.stream.write(f"FAILED {d['name']}: {d['status']}\n"
                              f"  {_tail(self.folder(d))}\n")
        if failed:
            self.stream.write(f"sweep: {len(failed)} case(s) failed; --retry-failed reruns "
                              "them\n")
        return failed

    def _run_cases(self, todo):
        """Run the (case, command) pairs of todo, `jobs` at a time, writing their done.json."""
        running, ndone, nfailed, t0 = {}, 0, 0, time.monotonic()
        try:
            while todo or running:
                while todo and len(running) < self.jobs:
                    case, cmd = todo.pop(0)
                    proc = self._start(case, cmd)
                    running[proc.pid] = (case, time.monotonic(), proc)
                    self._progress(ndone, nfailed, len(running), len(todo), t0)
                pid, status_code, usage = self._reap(running)
                case, start, proc = running.pop(pid)
                proc.returncode = os.waitstatus_to_exitcode(status_code)  # reaped here
                done = self._finish(case, proc.returncode, usage, time.monotonic() - start)
                ndone, nfailed = (ndone + 1, nfailed) if done["status"] == "ok" else \
                    (ndone, nfailed + 1)
                self._progress(ndone, nfailed, len(running), len(todo), t0,
                               final=not (todo or running))
        except (KeyboardInterrupt, Stopped) as e:
            signal.signal(signal.SIGTERM, signal.SIG_IGN)  # one stop is enough
            for pid in running:  # the runs' own process groups (start_new_session)
                _stop_group(pid)
            why = "interrupted" if isinstance(e, KeyboardInterrupt) else str(e)
            self.stream.write(f"\nsweep: {why}; {len(running)} running case(s) stopped: "
                              "they and the unfinished ones rerun next time\n")
            raise

    def write_csv(self):
        """results.csv from the done.json of every case of the grid."""
        rows = [d for d in map(self.done, self.cases) if d]
        params = list(dict.fromkeys(k for d in rows for k in d["vars"]))
        figures = list(dict.fromkeys(k for d in rows for k in d["figures"]))
        cols = ["case"] + params + ["status", "cpu_s", "wall_s", "lammps_wall_s"] + figures
        with open(self.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(cols)
            for d in rows:
                w.writerow([d["name"]] + [d["vars"].get(k, "") for k in params] +
                           [d["status"], f"{d['cpu_s']:.3f}", f"{d['wall_s']:.3f}",
                            "" if d["lammps_wall_s"] is None else d["lammps_wall_s"]] +
                           [d["figures"].get(k, "") for k in figures])
        self.stream.write(f"sweep: wrote {self.csv} ({len(rows)} of {len(self.cases)} "
                          "cases)\n")


def dry_run(sweep, stream=sys.stdout):
    """Print the folder and command line of every case still to do."""
    for case, cmd in sweep.commands():
        stream.write(f"{sweep.folder(case)}: {shlex.join(cmd)}\n")


def find_runs(dirs, stem="stress_", param="kic"):
    """(value, folder, name) of every run in `dirs`, sorted: a run is a file STEM<name>.dat in
    a folder of dirs or, where a folder has none, in its sub-folders (a sweep's GRID.runs).
    The value of `param` comes from the name, written p<value> by the deck (its first letter
    then the number: k1.285e6, optionally followed by tags _<tag>: k1.285e6_plane), or from the
    folder's name PARAM=<value> (a sweep's case)."""
    import glob
    import re
    out = []
    for d in dirs:
        for path in (glob.glob(os.path.join(d, stem + "*.dat"))
                     or glob.glob(os.path.join(d, "*", stem + "*.dat"))):
            folder = os.path.dirname(path)
            name = os.path.basename(path)[len(stem):-len(".dat")]
            m = re.fullmatch(re.escape(param[0]) + r"([-+.e0-9]+)(?:_[A-Za-z_]+)?", name) or re.search(
                re.escape(param) + r"=([-+.e0-9]+)", os.path.basename(os.path.abspath(folder)))
            if not m:
                raise ValueError(f"{path}: no {param} in the name {param[0]}<value> or the "
                                 f"folder {param}=<value>")
            out.append((float(m.group(1)), folder, name))
    return sorted(out)


def example_main(argv, figures, check, plots, csv_default, deck):
    """The command line of an example's plot.py: [DIR ...] [--check | --json] [--csv CSV]
    [--prefix P].  The runs of the DIRs (find_runs; default .) go through figures(value,
    folder, name) -> (figures dict, ...); --json prints the first run's figures, --check returns
    check(runs), else plots(runs, P) writes the figures (returns their file names) and the
    figures of all runs go to CSV.  Returns the exit code."""
    import json
    from . import lammpsio
    args = [a for a in argv if not a.startswith("--")]
    opt = {"--csv": csv_default, "--prefix": ""}
    for key in opt:
        if key in argv:
            opt[key] = argv[argv.index(key) + 1]
            args.remove(opt[key])
    found = find_runs(args or ["."])
    if not found:
        print(f"no stress_*.dat: run {deck} first")
        return 1
    runs = [figures(*r) for r in found]
    if "--json" in argv:
        print(json.dumps(runs[0][0], indent=1))
        return 0
    if "--check" in argv:
        return check(runs)
    written = plots(runs, opt["--prefix"])
    lammpsio.write_rows(opt["--csv"], [r[0] for r in runs])
    print("wrote " + ", ".join(list(written) + [opt["--csv"]]))
    return 0


def say(cond, what):
    """Print one line of an example's --check ('ok' or 'FAIL', then what); returns cond."""
    print(f"  {'ok  ' if cond else 'FAIL'} {what}")
    return bool(cond)


def run_kind(fig):
    """The kind of a plan-view run (its figures: wall, redistribute): its walls and whether
    it redistributes, 'rows', 'plane redistribute', ..."""
    return fig["wall"] + (" redistribute" if fig["redistribute"] else "")


def run_label(fig):
    """Legend text of a plan-view run: its K_Ic (snapshot.kic_label), then its kind unless
    'rows'."""
    from .snapshot import kic_label
    kind = run_kind(fig)
    return kic_label(fig["kic"]) + ("" if kind == "rows" else f", {kind}")


def check_by_kind(runs, check_kind):
    """check_kind(the runs of one kind) for each run_kind of the runs ((figures, ...) each), in
    sorted order; True when every kind passed (every kind is checked)."""
    ok = True
    for kind in sorted({run_kind(r[0]) for r in runs}):
        ok &= check_kind([r for r in runs if run_kind(r[0]) == kind])
    return ok


def failure_checks(runs):
    """The runs' ((figures, ...) each, with kic and failures) checks of failure: none without
    ridging (K_Ic = 0), some with it; True when they hold."""
    ok = True
    for fig, *_ in runs:
        if fig["kic"] == 0:
            ok &= say(fig["failures"] == 0, "no failure without ridging")
    for fig, *_ in runs:
        if fig["kic"] > 0:
            ok &= say(fig["failures"] > 0, f"failures with K_Ic = {fig['kic']:.4g}")
    return ok
