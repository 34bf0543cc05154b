"""bench/benchlib.py: what bench/vs_lammps and bench/scan_engine share: the benchmark
packing (phi = 0.62, D = 5, R = 7.5, Lx = 60: 12,478 grains; FIRE to 1e-6 or 20,000
iterations, seed 1), its LAMMPS export with the axis turned to z, and one timed
`granudrag run` from it (steps/s of the time loop, as granudrag prints it)."""
import os
import re
import shutil
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CONFIG = ROOT / "runs/table/phi0.620_D5.toml"
# The systems a benchmark may run: config, and the force on the intruder (the same per unit
# of its cross-section: 0.5 at D = 5).
SYSTEMS = {"small": (CONFIG, 0.5),  # 12,478 grains
           "large": (ROOT / "bench/large.toml", 2.0)}  # 99,820 grains, D = 10
IN_SPEED = ROOT / "bench/lammps/in.speed"
IN_SPEED_LIGGGHTS = ROOT / "bench/liggghts/in.speed"
FORCE = 0.5


def sh(cmd, **kw):
    return subprocess.run(cmd, check=True, text=True, capture_output=True, **kw)


def ensure_debian(exe, packages):
    """Install Debian `packages` unless `exe` and mpirun are on PATH."""
    if shutil.which(exe) and shutil.which("mpirun"):
        return
    print(f"installing {', '.join(packages)} from Debian ...", flush=True)
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    subprocess.run(["apt-get", "update", "-qq"], check=True, env=env)
    subprocess.run(["apt-get", "install", "-y", "-qq", *packages], check=True, env=env)


def ensure_granudrag(path):
    if path.exists():
        return
    print(f"building granudrag ({path} is missing) ...", flush=True)
    subprocess.run(["cmake", "--preset", "release"], check=True, cwd=ROOT)
    subprocess.run(["cmake", "--build", "--preset", "release", "--target", "granudrag"],
                   check=True, cwd=ROOT)


def make_packing(gd, work, system="small"):
    tag = "" if system == "small" else "_" + system
    pack = work / f"pack{tag}.h5"
    if not pack.exists():
        print(f"making the {system} packing (FIRE; 10 s small, minutes large) ...", flush=True)
        sh([str(gd), "pack", str(SYSTEMS[system][0]), "-o", str(pack), "--set", "packing.tolerance=1e-6",
            "--set", "packing.max_iterations=20000"])
    data = work / f"pack{tag}.data"
    if not data.exists():
        sh([str(gd), "export-lammps", str(pack), "-o", str(data)])
    zcyl = work / f"zcyl{tag}.data"
    if not zcyl.exists():
        zcyl.write_text(turn_to_z(data.read_text()))
    return pack, zcyl


def turn_to_z(text):
    """granudrag's axis x becomes LAMMPS's z: (x, y, z) -> (y, z, x), velocities alike."""
    out, section, box = [], None, {}
    for line in text.split("\n"):
        t = line.split()
        if line.endswith(("xlo xhi", "ylo yhi", "zlo zhi")):
            box[t[2][0]] = t[:2]
            if len(box) == 3:
                out += [f"{box['y'][0]} {box['y'][1]} xlo xhi", f"{box['z'][0]} {box['z'][1]} ylo yhi",
                        f"{box['x'][0]} {box['x'][1]} zlo zhi"]
            continue
        if line.startswith("Atoms"):
            section = "atoms"
        elif line.startswith("Velocities"):
            section = "velocities"
        elif section == "atoms" and len(t) == 10:  # id type d rho x y z ix iy iz
            line = " ".join(t[:4] + [t[5], t[6], t[4], t[8], t[9], t[7]])
        elif section == "velocities" and len(t) == 7:  # id vx vy vz wx wy wz
            line = " ".join([t[0], t[2], t[3], t[1], t[5], t[6], t[4]])
        out.append(line)
    return "\n".join(out)


def run_granudrag(gd, pack, threads, steps, work, force=FORCE, sets=(), cpu=None, config=CONFIG):
    """steps/s of one run's time loop (on processor `cpu` alone if given)."""
    return timed_run(gd, pack, threads, steps, work, force, sets, cpu, config)[0]


def timed_run(gd, pack, threads, steps, work, force=FORCE, sets=(), cpu=None, config=CONFIG):
    """(steps/s of the time loop, list rebuilds) of one `granudrag run` from `pack`,
    pinned to processor `cpu` with taskset if given."""
    extra = [a for kv in sets for a in ("--set", kv)]
    pin = [] if cpu is None else ["taskset", "-c", str(cpu)]
    r = sh(pin + [str(gd), "run", str(config), "-o", str(work / "gd_run.h5"), "--force",
            "--set", f"packing.from={pack}", "--set", f"run.threads={threads}",
            "--set", f"run.steps={steps}", "--set", "run.duration=0",
            "--set", f"drive.force={force}", "--set", "output.checkpoint_every=0",
            "--set", "output.snapshot_every=0"] + extra)
    m = re.search(r"time loop: ([0-9.]+) s, ([0-9.]+) steps/s, (\d+) list rebuilds", r.stdout)
    if not m:
        raise RuntimeError("no 'time loop' line in granudrag's output:\n" + r.stdout + r.stderr)
    seconds = float(m.group(1))
    return (steps / seconds if seconds > 0 else float(m.group(2))), int(m.group(3))

def platform_line():
    try:
        return next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
    except (OSError, StopIteration):
        return "unknown CPU"
