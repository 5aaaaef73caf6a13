"""Sweeps on a Slurm cluster: the cases still to do as one job array, a task per case.

Each task runs `seaice sweep GRID --slurm-task LIST` on its node: the case of line
SLURM_ARRAY_TASK_ID of LIST, in its folder, under `srun --ntasks=NP`, with the same done.json,
analyze and failure rules as the local runner.  The submitting process waits for the array,
then writes the same results.csv; a rerun submits only what is not done, so a sweep resumes
after a time limit, an scancel or a failed node.  SIGTERM (or Ctrl-C) on the submitting
process cancels the array (Slurm then sends SIGTERM to the tasks, which stop their cases).
"""

import json
import os
import shlex
import subprocess
import sys
import time

from . import sweep as _sweep

PACKAGE_PARENT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _slurm(cmd, **kw):
    try:
        return subprocess.run(cmd, capture_output=True, text=True, **kw)
    except FileNotFoundError:
        raise ValueError(f"'{cmd[0]}' not found: --scheduler slurm needs the Slurm commands "
                         "(sbatch, squeue, scancel, srun) on PATH") from None


def _state_dir(s):
    return os.path.join(s.out, "slurm")


def _job_file(s):
    return os.path.join(_state_dir(s), "job.json")


def active(job):
    """True while Slurm still knows job (an array) as pending or running."""
    r = _slurm(["squeue", "-h", "-j", str(job), "-o", "%T"])
    return r.returncode == 0 and bool(r.stdout.strip())


def batch_script(s, names, list_path):
    """The sbatch script of the cases `names` (their list in list_path)."""
    d = _state_dir(s)
    throttle = f"%{s.jobs_given}" if s.jobs_given else ""
    lines = ["#!/bin/sh",
             f"#SBATCH --job-name=seaice-{os.path.basename(s.out)}",
             f"#SBATCH --array=0-{len(names) - 1}{throttle}",
             f"#SBATCH --ntasks={s.np}",
             f"#SBATCH --output={d}/%A_%a.out"]
    lines += [f"#SBATCH {o}" for o in s.g["slurm"]["sbatch"]]
    cmd = [sys.executable, "-m", "seaice", "sweep", s.grid_path, "--out", s.out,
           "--np", str(s.np), "--slurm-task", list_path]
    if s.lmp:
        cmd += ["--lmp", s.lmp]
    lines += ["# one case per task: line SLURM_ARRAY_TASK_ID of the list, under srun",
              f"export PYTHONPATH={shlex.quote(PACKAGE_PARENT)}${{PYTHONPATH:+:$PYTHONPATH}}",
              "exec " + shlex.join(cmd)]
    return "\n".join(lines) + "\n"


def submit(s, names):
    """Submit the cases `names` as one array; returns the job id."""
    d = _state_dir(s)
    os.makedirs(d, exist_ok=True)
    stamp = time.strftime("%Y%m%d-%H%M%S")
    list_path = os.path.join(d, f"cases-{stamp}.txt")
    with open(list_path, "w") as f:
        f.write("\n".join(names) + "\n")
    script = os.path.join(d, f"sweep-{stamp}.sbatch")
    with open(script, "w") as f:
        f.write(batch_script(s, names, list_path))
    r = _slurm(["sbatch", "--parsable", script], cwd=s.dir)
    if r.returncode != 0:
        raise ValueError(f"sbatch {script} failed: {r.stderr.strip() or r.stdout.strip()}")
    job = r.stdout.strip().split(";")[0]
    with open(_job_file(s), "w") as f:
        json.dump({"job": job, "cases": names, "script": script}, f, indent=1)
    s.stream.write(f"sweep: submitted {len(names)} case(s) as Slurm job array {job} "
                   f"({script})\n")
    return job


def _cancel(job, stream):
    _slurm(["scancel", str(job)])
    end = time.monotonic() + 120
    while active(job) and time.monotonic() < end:
        time.sleep(1)
    stream.write(f"sweep: cancelled Slurm job {job}; its unfinished cases rerun next time\n")


def _tail_file(path, n=10):
    try:
        with open(path, errors="replace") as f:
            lines = f.read().splitlines()[-n:]
    except OSError:
        return "(no output)"
    return "\n".join("    " + l for l in lines) or "    (empty)"


def run_slurm(s, wait=True, poll=5.0):
    """Submit the cases still to do (unless the last array is still queued or running), wait
    for the array (unless not wait), write the CSV, list failed and unfinished cases with the
    tails of their logs.  Returns the number of failed or unfinished cases."""
    last = None
    try:
        with open(_job_file(s)) as f:
            last = json.load(f)
    except (OSError, ValueError):
        pass
    if last and active(last["job"]):
        s.stream.write(f"sweep: Slurm job {last['job']} is still queued or running its "
                       f"{len(last['cases'])} case(s)\n")
        job, names = last["job"], last["cases"]
    else:
        todo = [c["name"] for c in s.todo()]
        skipped = len(s.cases) - len(todo)
        if skipped:
            s.stream.write(f"sweep: {skipped} of {len(s.cases)} cases already done\n")
        job, names = (submit(s, todo), todo) if todo else (None, [])
    if job is None:
        s.write_csv()
        return len(s.report_failed(s.cases))
    if not wait:
        s.stream.write(f"sweep: not waiting; run the same command again to gather the "
                       f"results (squeue -j {job} shows the tasks)\n")
        return 0
    try:
        with _sweep._on_signals():
            t0 = time.monotonic()
            while active(job):
                time.sleep(poll)
    except (KeyboardInterrupt, _sweep.Stopped):
        _cancel(job, s.stream)
        s.write_csv()
        raise
    s.stream.write(f"sweep: Slurm job {job} finished after {_sweep._clock(time.monotonic() - t0)}"
                   "\n")
    s.write_csv()
    bad = len(s.report_failed(s.cases))
    byname = {c["name"]: c for c in s.cases}
    for i, name in enumerate(names):
        if name in byname and s.done(byname[name]) is None:
            bad += 1
            out = os.path.join(_state_dir(s), f"{job}_{i}.out")
            s.stream.write(f"NOT FINISHED {name} (Slurm task {job}_{i}: stopped, timed out, "
                           f"or its node failed; it reruns next time)\n  {out}:\n"
                           f"{_tail_file(out)}\n  {_sweep._tail(s.folder(byname[name]))}\n")
    return bad


def run_task(s, list_path):
    """Inside a task of the array: run its case (line SLURM_ARRAY_TASK_ID of list_path).
    Returns the exit code: 0 done and ok, 1 failed, 128 + signal when stopped."""
    try:
        index = int(os.environ["SLURM_ARRAY_TASK_ID"])
    except (KeyError, ValueError):
        raise ValueError("--slurm-task runs inside a Slurm array task "
                         "(SLURM_ARRAY_TASK_ID is not set)") from None
    with open(list_path) as f:
        names = f.read().split()
    if not 0 <= index < len(names):
        raise ValueError(f"{list_path}: no case for task {index} ({len(names)} cases)")
    case = [c for c in s.cases if c["name"] == names[index]]
    if not case:
        raise ValueError(f"{s.grid_path}: no case '{names[index]}' (the grid has changed "
                         "since the array was submitted)")
    s.srun = s.g["slurm"]["srun"]
    lmp_cmd = _sweep.lammps_command(s.lmp)
    cmd = _sweep.case_command(case[0], os.path.basename(s.g["deck"]), lmp_cmd, s.np, s.srun)
    try:
        with _sweep._on_signals():
            s._run_cases([(case[0], cmd)])
    except _sweep.Stopped as e:
        return 128 + e.signum
    d = s.done(case[0])
    return 0 if d and d["status"] == "ok" else 1
