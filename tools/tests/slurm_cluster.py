"""A real single-node Slurm for the tests: munged, slurmctld and slurmd (Debian's munge and
slurm-wlm) started in a private folder, with their own key, socket, ports, state and logs, so
that nothing of the machine's own configuration is read or changed.  The commands (sbatch,
squeue, scancel, srun) reach it through SLURM_CONF.

    with SlurmCluster() as cluster:      # raises Unavailable (with the reason) if it cannot
        env = cluster.env                  # start; stops its daemons on the way out
"""

import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time

DAEMONS = ("munged", "mungekey", "slurmctld", "slurmd", "sbatch", "squeue", "scancel", "srun",
           "sinfo")


class Unavailable(RuntimeError):
    """Slurm cannot start here; the message says why."""


def _which(name):
    return shutil.which(name) or shutil.which(name, path="/usr/sbin:/sbin:/usr/bin")


def _free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class SlurmCluster:
    def __init__(self, cpus=2):
        self.cpus = cpus
        self.dir = None
        self.procs = []
        self.env = None

    def __enter__(self):
        missing = [d for d in DAEMONS if not _which(d)]
        if missing:
            raise Unavailable(f"not installed: {', '.join(missing)} (tools/setup.sh --debs "
                              "installs munge, slurmctld and slurmd)")
        if os.geteuid() != 0:
            raise Unavailable("slurmd must run as root to start jobs (the tests run as "
                              f"uid {os.geteuid()})")
        self.dir = tempfile.mkdtemp(prefix="seaice-slurm-")
        try:
            self._start()
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def _spawn(self, name, cmd):
        log = open(os.path.join(self.dir, name + ".out"), "w")
        p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                             env=self.env, start_new_session=True)
        log.close()
        self.procs.append((name, p))
        return p

    def _log_tail(self, name):
        for f in (name + ".log", name + ".out"):
            try:
                with open(os.path.join(self.dir, f), errors="replace") as fh:
                    return f"{f}: " + " | ".join(fh.read().splitlines()[-8:])
            except OSError:
                pass
        return ""

    def _start(self):
        d = self.dir
        for sub in ("state", "spool", "munge"):
            os.makedirs(os.path.join(d, sub))
        os.chmod(os.path.join(d, "munge"), 0o700)
        key, sock = os.path.join(d, "munge", "munge.key"), os.path.join(d, "munge", "socket")
        subprocess.run([_which("mungekey"), "--create", "--keyfile", key], check=True,
                       capture_output=True)
        host = socket.gethostname().split(".")[0]
        conf = os.path.join(d, "slurm.conf")
        with open(conf, "w") as f:
            f.write(f"""ClusterName=seaicetest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={_free_port()}
SlurmdPort={_free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={sock}
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/slurmctld.pid
SlurmdPidFile={d}/slurmd.pid
SlurmctldLogFile={d}/slurmctld.log
SlurmdLogFile={d}/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=pmix
ReturnToService=2
KillWait=5
SlurmdTimeout=60
InactiveLimit=0
MinJobAge=600
NodeName=seaicenode NodeHostname={host} NodeAddr=127.0.0.1 CPUs={self.cpus} State=UNKNOWN
PartitionName=test Nodes=seaicenode Default=YES MaxTime=INFINITE State=UP
""")
        self.env = dict(os.environ, SLURM_CONF=conf)
        self._spawn("munged", [_which("munged"), "--foreground", "--force", "--key-file", key,
                               "--socket", sock, "--pid-file", os.path.join(d, "munged.pid"),
                               "--log-file", os.path.join(d, "munged.log"),
                               "--seed-file", os.path.join(d, "munge", "seed")])
        self._wait(lambda: os.path.exists(sock), "munged", 10)
        self._spawn("slurmctld", [_which("slurmctld"), "-D", "-i", "-f", conf])
        self._spawn("slurmd", [_which("slurmd"), "-D", "-N", "seaicenode", "-f", conf])
        self._wait(self._node_idle, "slurmd", 30)

    def _node_idle(self):
        r = subprocess.run([_which("sinfo"), "-h", "-N", "-o", "%T"], env=self.env,
                           capture_output=True, text=True)
        return r.returncode == 0 and r.stdout.strip().rstrip("*") in ("idle", "mixed",
                                                                      "allocated")

    def _wait(self, ready, name, timeout):
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if ready():
                return
            dead = [n for n, p in self.procs if p.poll() is not None]
            if dead:
                raise Unavailable(f"{dead[0]} stopped: {self._log_tail(dead[0])}")
            time.sleep(0.2)
        raise Unavailable(f"{name} not ready within {timeout} s: {self._log_tail(name)}")

    def __exit__(self, *exc):
        for name, p in reversed(self.procs):  # slurmd, slurmctld, munged: each its own group
            if p.poll() is None:
                try:
                    os.killpg(p.pid, signal.SIGTERM)
                    p.wait(timeout=15)
                except (OSError, subprocess.TimeoutExpired):
                    os.killpg(p.pid, signal.SIGKILL)
                    p.wait()
        self.procs = []
        if self.dir and not os.environ.get("SEAICE_KEEP_SLURM"):
            shutil.rmtree(self.dir, ignore_errors=True)
        return False
