#!/usr/bin/python3
"""A real Slurm in the tests: `tooluse sweep --slurm --submit` on a
single-node cluster started here, against a local sweep with the same seeds.

Needs root (it installs Debian's slurm-wlm and munge through
`scripts/install-deps --slurm` and runs their daemons); without root it exits
77, which CTest reports as skipped, with the reason. Every daemon it starts
is a child started in the foreground, so it knows their PIDs and stops each
of them, whatever happened; the cluster lives in a temporary folder (its own
slurm.conf, munge key and socket, state, spool and logs, free ports), so it
touches nothing of the machine's own configuration.

Usage: slurm_sweep_test.py TOOLUSE_BINARY SOURCE_DIR
"""
import json
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SKIP = 77
CONDITIONS = "H0-MB,H1"
TRIALS = 2
ITERATIONS = 1000
SEED_BASE = 7
WAIT_SECONDS = 300  # the whole Slurm sweep takes a few seconds here


def log(message: str) -> None:
    print(f"[{time.strftime('%H:%M:%S')}] {message}", flush=True)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(what: str, condition, timeout: float, daemons: "Daemons") -> None:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        daemons.check_alive()
        if condition():
            return
        time.sleep(0.2)
    raise RuntimeError(f"timed out after {timeout:.0f} s waiting for {what}")


class Daemons:
    """The daemons this test started, stopped by PID in reverse order."""

    def __init__(self, logs: Path):
        self.logs = logs
        self.started: list[tuple[str, subprocess.Popen]] = []

    def start(self, name: str, args: list[str], env: dict) -> None:
        out = open(self.logs / f"{name}.out", "w")
        p = subprocess.Popen(args, stdout=out, stderr=subprocess.STDOUT, env=env,
                             start_new_session=True)
        self.started.append((name, p))
        log(f"started {name} (pid {p.pid}): {' '.join(args)}")

    def check_alive(self) -> None:
        for name, p in self.started:
            if p.poll() is not None:
                tail = (self.logs / f"{name}.out").read_text()[-2000:]
                raise RuntimeError(f"{name} (pid {p.pid}) exited with {p.returncode}:\n{tail}")

    def stop(self) -> None:
        for name, p in reversed(self.started):
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
                try:
                    p.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait(timeout=15)
            log(f"stopped {name} (pid {p.pid}, exit {p.returncode})")
        self.started.clear()


def slurm_conf(root: Path, node: str, munge_socket: Path) -> str:
    cpus = os.cpu_count() or 1
    mem_mb = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") // (1024 * 1024)
    return "\n".join([
        "# A throw-away single-node cluster for tooluse's Slurm test.",
        "ClusterName=tooluse-test",
        f"SlurmctldHost={node}(127.0.0.1)",
        "SlurmUser=root",
        "SlurmdUser=root",
        "AuthType=auth/munge",
        "CredType=cred/munge",
        f"AuthInfo=socket={munge_socket}",
        f"SlurmctldPort={free_port()}",
        f"SlurmdPort={free_port()}",
        f"StateSaveLocation={root}/state",
        f"SlurmdSpoolDir={root}/spool",
        f"SlurmctldPidFile={root}/run/slurmctld.pid",
        f"SlurmdPidFile={root}/run/slurmd.pid",
        f"SlurmctldLogFile={root}/logs/slurmctld.log",
        f"SlurmdLogFile={root}/logs/slurmd.log",
        "ProctrackType=proctrack/linuxproc",
        "TaskPlugin=task/none",
        "SelectType=select/cons_tres",
        "SelectTypeParameters=CR_Core_Memory",
        "JobAcctGatherType=jobacct_gather/none",
        "AccountingStorageType=accounting_storage/none",
        "JobCompType=jobcomp/none",
        "MpiDefault=none",
        "MailProg=/bin/true",
        "ReturnToService=2",
        "SchedulerType=sched/backfill",
        # Schedule at once on submission and on each task's end (the default
        # batches submissions for 3 s, which is for clusters with thousands
        # of jobs a minute, not for this one).
        "SchedulerParameters=batch_sched_delay=0,sched_min_interval=0",
        f"NodeName={node} NodeAddr=127.0.0.1 CPUs={cpus} RealMemory={mem_mb // 2} State=UNKNOWN",
        f"PartitionName=test Nodes={node} Default=YES MaxTime=INFINITE State=UP",
        "",
    ])


def result_files(root: Path) -> dict[str, bytes]:
    """The files a run's results are (its CSV tables and config.json), by path."""
    files = {}
    for path in sorted(root.rglob("*")):
        if path.is_file() and (path.suffix == ".csv" or path.name == "config.json"):
            rel = path.relative_to(root)
            if rel.parts[0] in ("report", "slurm"):
                continue
            files[str(rel)] = path.read_bytes()
    return files


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__)
        return 2
    tooluse, source = str(Path(sys.argv[1]).resolve()), Path(sys.argv[2]).resolve()
    if os.geteuid() != 0:
        print("SKIPPED: the Slurm test needs root, to install slurm-wlm and munge "
              "(scripts/install-deps --slurm) and to run slurmctld, slurmd and munged")
        return SKIP

    log("installing slurm-wlm and munge if missing")
    subprocess.run([str(source / "scripts/install-deps"), "--slurm"], check=True)

    root = Path(tempfile.mkdtemp(prefix="tooluse-slurm-"))
    root.chmod(0o755)
    for d in ("state", "spool", "run", "logs", "key"):
        (root / d).mkdir()
    (root / "key").chmod(0o700)
    (root / "run").chmod(0o755)  # munged wants its socket's folder reachable by all
    key = root / "key" / "munge.key"
    key.write_bytes(os.urandom(1024))
    key.chmod(0o400)
    munge_socket = root / "run" / "munge.sock"
    node = socket.gethostname().split(".")[0]
    conf = root / "slurm.conf"
    conf.write_text(slurm_conf(root, node, munge_socket))
    env = dict(os.environ, SLURM_CONF=str(conf))

    daemons = Daemons(root / "logs")
    submitted: list[str] = []
    try:
        daemons.start("munged", ["/usr/sbin/munged", "--foreground", f"--key-file={key}",
                                 f"--socket={munge_socket}", f"--pid-file={root}/run/munged.pid",
                                 f"--seed-file={root}/key/munge.seed",
                                 f"--log-file={root}/logs/munged.log"], env)
        wait_for("munged's socket", munge_socket.exists, 20, daemons)
        daemons.start("slurmctld", ["/usr/sbin/slurmctld", "-D", "-f", str(conf)], env)
        daemons.start("slurmd", ["/usr/sbin/slurmd", "-D", "-f", str(conf)], env)

        def node_idle() -> bool:
            r = subprocess.run(["sinfo", "-h", "-o", "%T"], env=env, capture_output=True,
                               text=True)
            return r.returncode == 0 and r.stdout.strip() == "idle"
        wait_for("the node to be idle", node_idle, 60, daemons)
        log(f"cluster up: node {node}, {os.cpu_count()} CPUs, config {conf}")

        def squeue_empty(jobs: list[str]):
            def gone() -> bool:
                q = subprocess.run(["squeue", "-h", "-j", ",".join(jobs)], env=env,
                                   capture_output=True, text=True)
                return q.returncode == 0 and q.stdout.strip() == ""
            return gone

        def submit(args: list[str]) -> dict[str, str]:
            r = subprocess.run([tooluse, *args, "--slurm", "--submit"], env=env,
                               capture_output=True, text=True, cwd=root)
            print(r.stderr, end="")
            if r.returncode != 0:
                raise RuntimeError(f"tooluse sweep --slurm --submit failed ({r.returncode})")
            ids = dict(line.split() for line in r.stdout.splitlines())
            if set(ids) != {"trials", "report"} or not all(v.isdigit() for v in ids.values()):
                raise RuntimeError(f"unexpected output of --submit: {r.stdout!r}")
            submitted.extend(ids.values())
            log(f"submitted: trials job {ids['trials']}, report job {ids['report']}")
            return ids

        def compare(slurm_dir: Path, local_dir: Path, runs: int) -> list[str]:
            failures = []
            a, b = result_files(slurm_dir), result_files(local_dir)
            found = [p for p in a if p.endswith("config.json")]
            if len(found) != runs:
                failures.append(f"{slurm_dir.name} has {len(found)} runs, expected {runs}")
            if sorted(a) != sorted(b):
                failures.append(f"different files: only Slurm {sorted(set(a) - set(b))}, "
                                f"only local {sorted(set(b) - set(a))}")
            differing = [p for p in sorted(set(a) & set(b)) if a[p] != b[p]]
            if differing:
                failures.append(f"files differ byte for byte: {differing}")
            if not (slurm_dir / "report" / "report.md").exists():
                report_logs = sorted((slurm_dir / "slurm" / "logs").glob("report-*.log"))
                text = report_logs[-1].read_text() if report_logs else "(no log)"
                failures.append(f"the report job wrote no report.md; its log:\n{text}")
            if not failures:
                log(f"{slurm_dir.name}: {len(a)} result files equal byte for byte to the "
                    f"local sweep's, report written")
            return failures

        # 1. A sweep submitted whole: the results of a local sweep, byte for byte.
        sweep = ["sweep", "--conditions", CONDITIONS, "--trials", str(TRIALS), "--iterations",
                 str(ITERATIONS), "--seed-base", str(SEED_BASE), "--measure-every", "250"]
        slurm_out = root / "slurm-sweep"
        t0 = time.monotonic()
        ids = submit([*sweep, "--out", str(slurm_out)])
        wait_for("the trials job to end", squeue_empty([ids["trials"]]), WAIT_SECONDS, daemons)
        trials_wall = time.monotonic() - t0
        wait_for("the report job to end", squeue_empty([ids["report"]]), WAIT_SECONDS, daemons)
        total_wall = time.monotonic() - t0
        log(f"trials done {trials_wall:.2f} s after submission, report {total_wall:.2f} s")
        local_out = root / "local-sweep"
        subprocess.run([tooluse, *sweep, "--out", str(local_out), "--jobs", "2"], env=env,
                       check=True, capture_output=True, cwd=root)
        expected = TRIALS * len(CONDITIONS.split(","))
        failures = compare(slurm_out, local_out, expected)
        task_logs = sorted((slurm_out / "slurm" / "logs").glob("trial-*.log"))
        if len(task_logs) != expected:
            failures.append(f"{len(task_logs)} task logs, expected {expected}")
        # Overhead per task: the wall time the cluster took beyond the trials'
        # own compute, spread over the tasks (they run cpus at a time).
        compute = sum(json.loads((p.parent / "provenance.json").read_text())["seconds"]
                      for p in slurm_out.rglob("config.json"))
        slots = min(os.cpu_count() or 1, expected)
        overhead = (trials_wall * slots - compute) / expected
        log(f"{expected} tasks on {slots} CPUs: trials' compute {compute:.2f} s, wall "
            f"{trials_wall:.2f} s from sbatch to the last task's end: overhead "
            f"{overhead:.2f} s per task")

        # 2. Cancelled mid-run, then the same command again: only the
        # unfinished trials are resubmitted, they resume from their snapshots,
        # and the results are still those of an uninterrupted local sweep.
        long_sweep = ["sweep", "--conditions", "H1", "--trials", "2", "--iterations", "60000",
                      "--seed-base", str(SEED_BASE), "--checkpoint-every", "2000"]
        cancelled = root / "cancelled-sweep"
        ids = submit([*long_sweep, "--out", str(cancelled)])
        wait_for("a snapshot of a running task",
                 lambda: any(cancelled.glob("H1/trial-*/.checkpoint/state.bin")), WAIT_SECONDS,
                 daemons)
        subprocess.run(["scancel", ids["trials"], ids["report"]], env=env, check=True)
        wait_for("the cancelled jobs to leave the queue", squeue_empty(list(ids.values())),
                 WAIT_SECONDS, daemons)
        unfinished = [p.parent for p in cancelled.glob("H1/trial-*/config.json")
                      if not (p.parent / "provenance.json").exists()]
        log(f"cancelled: {len(unfinished)} of 2 trials unfinished")
        if not unfinished:
            failures.append("the cancelled sweep had no unfinished trial (cancelled too late?)")
        ids = submit([*long_sweep, "--out", str(cancelled)])
        wait_for("the resubmitted jobs to end", squeue_empty(list(ids.values())),
                 WAIT_SECONDS, daemons)
        resumed = [p for p in cancelled.glob("H1/trial-*/provenance.json")
                   if json.loads(p.read_text()).get("resumed_from_iteration", 0) > 0]
        log(f"resubmitted: {len(resumed)} trial(s) resumed from a snapshot")
        if not resumed and unfinished:
            failures.append("no resubmitted trial resumed from its snapshot")
        local_long = root / "local-long-sweep"
        subprocess.run([tooluse, *long_sweep, "--out", str(local_long), "--jobs", "2"], env=env,
                       check=True, capture_output=True, cwd=root)
        failures += compare(cancelled, local_long, 2)

        if failures:
            for f in failures:
                print("FAILED:", f)
            return 1
        log("PASSED")
        return 0
    finally:
        if submitted and shutil.which("scancel"):
            subprocess.run(["scancel", *submitted], env=env, capture_output=True)
        daemons.stop()
        if os.environ.get("TOOLUSE_KEEP_SLURM_TEST"):
            log(f"kept {root}")
        else:
            shutil.rmtree(root, ignore_errors=True)


if __name__ == "__main__":
    try:
        sys.exit(main())
    except (RuntimeError, subprocess.CalledProcessError) as e:
        print(f"FAILED: {e}")
        sys.exit(1)
