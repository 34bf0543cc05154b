"""granudrag_tools.sweeps: reads the sweep files of runs/sweeps/ and expands them into
the packings, runs, analyses, drag tables and figures that runs/Snakefile builds, and
estimates their cost. Plain Python (PyYAML, tomllib): the Snakefile imports it, and
`python/run sweeps SWEEP.yaml [--scale small]` prints the
expansion and the estimate without snakemake.

A sweep file (YAML; every key but the lists of forces optional):

    description: "Fig. 2: ..."          # shown in the estimate
    cases: [[0.600, 1], [0.600, 3]]     # (phi, D) pairs; or `phi: [...]` and `D: [...]`
                                        # for their product
    F_ex: [0.001, 0.01, 0.1]            # pulling forces, or
    F_norm: [0.001, 0.01]               # normalised drags F / (m_r (D + 1)^2 phi), turned
                                        # into F_ex per case (3 significant digits)
    seeds: 10                           # 1..10, or a list [1, 2, 5]
    vary: {contact.zeta: [0.1, 1.0]}    # further sweep dimensions (product)
    overrides: {run.duration: 1000}     # --set for every packing and run
    force_overrides:                    # more --set for some runs (the slow ones): the
      - {max_F_norm: 0.005, set: {run.duration: 10000}}   # first entry whose conditions
      - {where: {contact.zeta: 10.0}, set: {...}}         # all hold applies: F <=
                                        # max_F_ex, F / (m_r (D + 1)^2 phi) <= max_F_norm,
                                        # `where` values of `vary` keys
    base: runs/table/phi{phi}_D{D}.toml # the config per case (the default); {phi} is
                                        # written %.3f, {D} %g; relative to the repository
    threads: 4                          # OpenMP threads per run (a Slurm job's cpus)
    analysis: {lag: 0.1, segment_length: 100}   # granudrag analyze --lag, --segment-length;
                                        # segments: true/false (--segments; default: where
                                        # a time_series figure needs them), segment_scale:
                                        # V or median (--scale); pdf, spectrum: false to
                                        # leave --pdf or --spectrum out (default true)
    allow_mixed: false                  # drag-table --allow-mixed (default: true when
                                        # `vary` changes the model)
    figures:                            # what granudrag_tools.plots draws from this sweep
      - {name: fig2_drag_law, plot: drag_law, options: {log-law: true}}
      - {name: fig4_time_series, plot: time_series, select: {F_ex: 0.036, seed: 1}}
    quick: {...}                        # keys replacing the above at --config scale=quick
                                        # (the validation's subset; sweeps without `quick:`
                                        # are left out at that scale)
    small: {...}                        # keys replacing the above at --config scale=small;
                                        # SMALL_DEFAULTS below apply first, and `overrides`
                                        # merge: the sweep's, SMALL_DEFAULTS', small's

Every run gets --set system.phi, system.intruder_diameter, drive.force, run.seed,
packing.from; packings get the same overrides, but only of the keys the packing is made
from and the tuning keys (roles `packing` and `tuning` of `granudrag config --keys`), so
the runs of one (case, seed) that differ only in force, zeta or length share one packing.
The roles of the keys (which ones a packing, a model or a resumed run depends on) come
from the granudrag binary (src/config/keys.cpp), read once.
"""
from __future__ import annotations

import glob
import hashlib
import itertools
import json
import os
import subprocess
import sys
import tomllib

import yaml

from . import physics
from .measured import FRICTION_COST, NS_PER_PARTICLE_STEP


def frictional(cfg: dict) -> bool:
    """Whether a resolved config (as granudrag writes it) has contact.friction > 0."""
    return float(cfg.get("contact", {}).get("friction", 0.0)) > 0


def _frictional_file(f) -> bool:
    """frictional() of the config a run file stores (False where it has none)."""
    try:
        cfg = f["parameters"].attrs["config"]
        return frictional(tomllib.loads(cfg.decode() if isinstance(cfg, bytes) else str(cfg)))
    except (KeyError, ValueError, TypeError, AttributeError, tomllib.TOMLDecodeError):
        return False


def measured_costs(outdir: str, limit: int = 200) -> list[tuple[int, float]]:
    """(threads, cost per particle-step per core in ns) of the finished runs under OUTDIR
    (SCALE/SWEEP/runs/*.h5: their /run steps_per_second, N and threads)."""
    try:
        import h5py
    except ImportError:
        return []
    costs = []
    for path in sorted(glob.glob(os.path.join(outdir, "*", "*", "runs", "*.h5")))[-limit:]:
        try:
            with h5py.File(path, "r") as f:
                a = f["run"].attrs
                sps, n, th = float(a["steps_per_second"]), float(a["N"]), float(a["threads"])
                scale = FRICTION_COST if _frictional_file(f) else 1.0
        except (OSError, KeyError, ValueError):
            continue
        if sps > 0 and n > 0 and th > 0:
            costs.append((int(th), 1e9 * th / (sps * n) / scale))
    return costs


def _median(v: list[float]) -> float:
    v = sorted(v)
    return v[len(v) // 2]


def measured_ns(costs: list[tuple[int, float]]):
    """The median cost per particle-step per core of measured_costs(), or None: this
    machine's own figure, so estimates and Slurm time limits follow the hardware."""
    return _median([c for _, c in costs]) if costs else None


def measured_ns_by_threads(costs: list[tuple[int, float]]) -> dict[int, float]:
    """The same median per thread count: the cost per core grows with the threads (the
    parallel efficiency), so a run's time limit uses the figure of its own count."""
    by: dict[int, list[float]] = {}
    for th, c in costs:
        by.setdefault(th, []).append(c)
    return {th: _median(v) for th, v in by.items()}

# What every sweep becomes at --config scale=small, before its own `small:` keys: the
# test system's cylinder (R 4, Lx 12: ~700 grains), one seed, one thread, short runs.
SMALL_DEFAULTS = {
    "seeds": [1],
    "threads": 1,
    "overrides": {
        "system.radius": 4.0,
        "system.length": 12.0,
        "run.duration": 20.0,
        "output.checkpoint_every": 0,
        "packing.max_iterations": 200000,
    },
    "force_overrides": [],
}

PLOTS = {  # plot kind -> what it reads
    "drag_law": "table",
    "zeta": "table",
    "yield_force": "table",
    "time_series": "analysis",
    "spectrum": "analysis",
    "displacement_pdf": "analysis",
    "moments": "analysis",
    "force_chains": "run",
}


class SweepError(Exception):
    pass


def fmt_phi(phi: float) -> str:
    return f"{phi:.3f}"


def fmt_num(x: float) -> str:
    return f"{x:.4g}"


def tag_value(v) -> str:
    """A value of a `vary` key as it appears in run and packing names: numbers short,
    vectors (drive.gravity) as their components joined by 'x', strings as they are."""
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, (int, float)):
        return fmt_num(v)
    if isinstance(v, (list, tuple)):
        return "x".join(fmt_num(float(c)) for c in v)
    return str(v)


def _toml_value(v) -> str:
    """A --set value: parsed as TOML by granudrag (strings may be bare words)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float):
        return repr(v)
    return str(v)


def set_args(pairs) -> list[str]:
    out = []
    for k, v in pairs:
        out += ["--set", f"{k}={_toml_value(v)}"]
    return out


def _as_list(x, what, path):
    if x is None:
        return []
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        return [x]
    if not isinstance(x, list):
        raise SweepError(f"{path}: '{what}' must be a list")
    return x


def load(path: str, scale: str = "full") -> dict:
    """The sweep file, with its `small:` keys applied at scale 'small'."""
    try:
        with open(path) as f:
            raw = yaml.safe_load(f) or {}
    except (OSError, yaml.YAMLError) as e:
        raise SweepError(f"{path}: {e}") from None
    if not isinstance(raw, dict):
        raise SweepError(f"{path}: a sweep file is a mapping of keys")
    known = {"description", "cases", "phi", "D", "F_ex", "F_norm", "seeds", "vary", "overrides",
             "force_overrides", "base", "threads", "analysis", "allow_mixed", "figures", "small",
             "quick"}
    for k in raw:
        if k not in known:
            raise SweepError(f"{path}: unknown key '{k}' (known: {', '.join(sorted(known))})")
    sw = dict(raw)
    small = sw.pop("small", None) or {}
    quick = sw.pop("quick", None)
    sw["skip"] = False
    if scale == "quick":
        # The validation's subset for a new user (docs/validation): a sweep's `quick:` keys
        # replace its own, `overrides` merge; sweeps without them are left out.
        if quick is None:
            sw["skip"] = True
        for k, v in (quick or {}).items():
            if k not in known - {"small", "quick"}:
                raise SweepError(f"{path}: quick: unknown key '{k}'")
            if k == "overrides":
                sw["overrides"] = {**(sw.get("overrides") or {}), **(v or {})}
            else:
                sw[k] = v
        if "F_ex" in (quick or {}):
            sw.pop("F_norm", None)
        if "F_norm" in (quick or {}):
            sw.pop("F_ex", None)
    elif scale == "small":
        for k, v in SMALL_DEFAULTS.items():
            if k == "overrides":
                sw["overrides"] = {**(sw.get("overrides") or {}), **v}
            else:
                sw[k] = v
        for k, v in small.items():
            if k not in known - {"small"}:
                raise SweepError(f"{path}: small: unknown key '{k}'")
            if k == "overrides":
                sw["overrides"] = {**sw["overrides"], **(v or {})}
            else:
                sw[k] = v
        if "F_ex" in small:
            sw.pop("F_norm", None)
        if "F_norm" in small:
            sw.pop("F_ex", None)
        if "cases" in small:
            sw.pop("phi", None), sw.pop("D", None)
        if "phi" in small or "D" in small:
            sw.pop("cases", None)
    elif scale != "full":
        raise SweepError(f"scale must be 'full', 'small' or 'quick', not '{scale}'")
    sw["name"] = os.path.splitext(os.path.basename(path))[0]
    sw["path"] = path
    return sw


class Resolver:
    """Resolved configs from `granudrag config` (it validates every key), cached; and the
    keys' roles from `granudrag config --keys --json` (src/config/keys.cpp), read once."""

    def __init__(self, granudrag: str):
        self.granudrag = granudrag
        self.cache: dict[tuple, dict] = {}
        self._roles: dict[str, set[str]] | None = None

    def _granudrag(self, *args: str) -> str:
        if not (os.path.isfile(self.granudrag) and os.access(self.granudrag, os.X_OK)):
            raise SweepError(f"granudrag binary '{self.granudrag}' not found: build it "
                             "(cmake --preset release && cmake --build --preset release) "
                             "or pass --config granudrag=PATH")
        try:
            p = subprocess.run([self.granudrag, *args], capture_output=True, text=True)
        except OSError as e:
            raise SweepError(f"cannot run the granudrag binary '{self.granudrag}': {e}") from None
        if p.returncode != 0:
            raise SweepError(f"granudrag {' '.join(args)} (binary {self.granudrag}) exited "
                             f"{p.returncode}:\n{p.stderr.strip() or '(no message)'}")
        return p.stdout

    def __call__(self, base: str, sets: list[str]) -> dict:
        key = (base, tuple(sets))
        if key not in self.cache:
            self.cache[key] = tomllib.loads(self._granudrag("config", base, *sets))
        return self.cache[key]

    def roles(self) -> dict[str, set[str]]:
        """Each key ("section.name") and its roles: model, packing, tuning, resume, ..."""
        if self._roles is None:
            out = self._granudrag("config", "--keys", "--json")
            try:
                self._roles = {k["key"]: set(k["roles"]) for k in json.loads(out)}
            except (ValueError, TypeError, KeyError) as e:
                raise SweepError(f"granudrag config --keys --json (binary {self.granudrag}): "
                                 f"not a list of keys with roles ({e}); is the binary older than "
                                 "this workflow?") from None
        return self._roles

    def with_role(self, *roles: str) -> frozenset[str]:
        """The keys that have any of `roles`."""
        return frozenset(k for k, r in self.roles().items() if r & set(roles))


def expand(sw: dict, repo: str, resolve: Resolver, threads_override: int | None = None) -> dict:
    """Packings, runs and figures of one sweep (all paths relative to the sweep folder)."""
    path = sw["path"]
    if "cases" in sw:
        cases = [tuple(c) for c in _as_list(sw["cases"], "cases", path)]
        if any(len(c) != 2 for c in cases):
            raise SweepError(f"{path}: 'cases' is a list of [phi, D] pairs")
    else:
        phis, Ds = _as_list(sw.get("phi"), "phi", path), _as_list(sw.get("D"), "D", path)
        cases = list(itertools.product(phis, Ds))
    if not cases:
        raise SweepError(f"{path}: no (phi, D): give 'cases' or 'phi' and 'D'")
    if ("F_ex" in sw) == ("F_norm" in sw):
        raise SweepError(f"{path}: give exactly one of 'F_ex' and 'F_norm'")
    seeds = sw.get("seeds", [1])
    seeds = list(range(1, seeds + 1)) if isinstance(seeds, int) else _as_list(seeds, "seeds", path)
    vary = sw.get("vary") or {}
    vary_keys = list(vary)
    vary_values = list(itertools.product(*[_as_list(vary[k], k, path) for k in vary_keys]))
    overrides = dict(sw.get("overrides") or {})
    for k in overrides:
        if k in ("system.phi", "system.intruder_diameter", "drive.force", "run.seed", "packing.from"):
            raise SweepError(f"{path}: overrides: '{k}' is set by the sweep itself")
    force_overrides = sw.get("force_overrides") or []
    threads = int(threads_override or sw.get("threads", 4))
    base_pattern = sw.get("base", "runs/table/phi{phi}_D{D}.toml")
    analysis = sw.get("analysis") or {}
    known_analysis = {"lag", "segment_length", "segments", "segment_scale", "pdf", "spectrum"}
    unknown = set(analysis) - known_analysis
    if unknown:
        raise SweepError(f"{path}: analysis: unknown key(s) {', '.join(sorted(unknown))} "
                         f"({', '.join(sorted(known_analysis))})")
    lag = float(analysis.get("lag", 0.1))
    seglen = analysis.get("segment_length")
    analyze_args = []
    if analysis.get("pdf", True):
        analyze_args += ["--pdf"]
    # The lag also sets the displacement moments analyze always computes: given whenever
    # the sweep names one (its default 0.1 must be a multiple of the sampling interval).
    if analysis.get("pdf", True) or "lag" in analysis:
        analyze_args += ["--lag", _toml_value(lag)]
    if analysis.get("spectrum", True):
        analyze_args += ["--spectrum"]
    if seglen is not None and analysis.get("spectrum", True):
        analyze_args += ["--segment-length", _toml_value(float(seglen))]
    # The stick-slip segmentation only where a figure shows it (by default): its default
    # threshold unit is V, which a stuck intruder (V <= 0) does not have.
    wants_segments = any(f.get("plot") == "time_series" for f in sw.get("figures") or [])
    if analysis.get("segments", wants_segments):
        analyze_args += ["--segments"]
        if "segment_scale" in analysis:
            analyze_args += ["--scale", str(analysis["segment_scale"])]

    # A packing is made with the keys it is made from and the tuning keys (the thread
    # count, engine.*): it is shared by the runs that agree on those.
    for_packing = resolve.with_role("packing", "tuning")
    resumable = resolve.with_role("resume")
    packs, runs = {}, {}
    for phi, D in cases:
        phi, D = float(phi), float(D)
        base = os.path.join(repo, base_pattern.format(phi=fmt_phi(phi), D=f"{D:g}"))
        if not os.path.isfile(base):
            raise SweepError(f"{path}: no base config {base} for phi {phi}, D {D:g} "
                             "(give a 'base' path)")
        forces = []
        if "F_ex" in sw:
            forces = [float(f) for f in _as_list(sw["F_ex"], "F_ex", path)]
        else:
            forces = [float(f"{float(f) * physics.normaliser(phi, D):.3g}") for f in _as_list(sw["F_norm"], "F_norm", path)]
        for F in forces:
            Fn = F / physics.normaliser(phi, D)
            for vals in vary_values:
                extra = _force_override(force_overrides, F, Fn, dict(zip(vary_keys, vals)), path)
                common = {**overrides, **extra, **dict(zip(vary_keys, vals)),
                          "system.phi": phi, "system.intruder_diameter": D}
                tag = "".join(f"_{k.split('.')[-1]}{tag_value(v)}" for k, v in zip(vary_keys, vals))
                cfg = resolve(base, set_args(sorted(common.items())))
                # analyze applies its default lag when none is passed: checked all the same.
                _check_lag(lag, cfg, path)
                R, Lx = cfg["system"]["radius"], cfg["system"]["length"]
                steps = cfg["run"]["steps"] or int(round(cfg["run"]["duration"] / cfg["run"]["dt"]))
                N = physics.grain_count(phi, D, R, Lx)
                for seed in seeds:
                    pack_sets = {k: v for k, v in common.items() if k in for_packing}
                    pack_tag = "".join(f"_{k.split('.')[-1]}{tag_value(v)}" for k, v in zip(vary_keys, vals)
                                       if k in for_packing)
                    pack_id = f"phi{fmt_phi(phi)}_D{D:g}{pack_tag}_s{seed}"
                    pack_args = set_args(sorted(pack_sets.items())) + set_args([("run.seed", int(seed))])
                    if pack_id in packs and packs[pack_id]["args"] != pack_args:
                        raise SweepError(f"{path}: packing {pack_id} would be made two ways")
                    packs[pack_id] = {"id": pack_id, "base": base, "args": pack_args, "N": N,
                                      "max_iterations": cfg["packing"]["max_iterations"]}
                    run_id = f"phi{fmt_phi(phi)}_D{D:g}_F{fmt_num(F)}{tag}_s{seed}"
                    if run_id in runs:
                        raise SweepError(f"{path}: run {run_id} appears twice")
                    run_sets = sorted(common.items()) + [("drive.force", F), ("run.seed", int(seed))]
                    runs[run_id] = {"id": run_id, "pack": pack_id, "base": base,
                                    "args": set_args(run_sets), "work_tag": work_tag(cfg, F, seed, resumable),
                                    "phi": phi, "D": D, "F_ex": F,
                                    "F_norm": Fn, "seed": int(seed), "N": N, "steps": steps,
                                    "frictional": frictional(cfg),
                                    "threads": threads, "vary": dict(zip(vary_keys, vals))}
    # drag-table refuses runs of different models: those that differ in a key of role model.
    model_keys = resolve.with_role("model")
    changes_model = any(k in model_keys for k in vary_keys)
    allow_mixed = bool(sw.get("allow_mixed", changes_model))
    figures = {}
    for fig in sw.get("figures") or []:
        name, plot = fig.get("name"), fig.get("plot")
        if not name or plot not in PLOTS:
            raise SweepError(f"{path}: figures: each needs a 'name' and a 'plot' "
                             f"(one of {', '.join(PLOTS)}), got {fig}")
        chosen = sorted(runs)
        for k, want in (fig.get("select") or {}).items():
            wants = want if isinstance(want, list) else [want]
            chosen = [r for r in chosen if any(_matches(runs[r], k, w) for w in wants)]
        if not chosen:
            raise SweepError(f"{path}: figure {name}: 'select' {fig.get('select')} matches no run")
        figures[name] = {"name": name, "plot": plot, "reads": PLOTS[plot], "runs": chosen,
                         "options": fig.get("options") or {}}
    return {"name": sw["name"], "description": sw.get("description", ""), "packs": packs, "runs": runs,
            "figures": figures, "analyze_args": analyze_args, "allow_mixed": allow_mixed}


def work_tag(cfg: dict, F: float, seed: int, resumable) -> str:
    """8 hex digits naming a run's settings (its resolved config, force and seed) less the
    keys a resumed run may change (`resumable`: those of role resume, which
    src/cli/run_command.cpp's check_same_run lets through): a run whose physics or output
    settings changed gets a new working file, one that only got longer keeps its file and
    is extended."""
    flat = {f"{sec}.{k}": v for sec, tab in cfg.items() if isinstance(tab, dict) for k, v in tab.items()}
    keep = {k: v for k, v in flat.items() if k not in resumable}
    keep["drive.force"], keep["run.seed"] = F, int(seed)
    return hashlib.sha1(json.dumps(keep, sort_keys=True, default=str).encode()).hexdigest()[:8]


def _force_override(entries, F: float, Fn: float, vary: dict, path: str) -> dict:
    """The `set` of the first force_overrides entry whose conditions all hold."""
    for fo in entries:
        unknown = set(fo) - {"max_F_ex", "max_F_norm", "where", "set"}
        if unknown or "set" not in fo:
            raise SweepError(f"{path}: force_overrides: an entry has 'set' and any of max_F_ex, "
                             f"max_F_norm, where; got {fo}")
        ok = ("max_F_ex" not in fo or F <= float(fo["max_F_ex"]) * (1 + 1e-9)) and \
             ("max_F_norm" not in fo or Fn <= float(fo["max_F_norm"]) * (1 + 1e-9))
        for k, want in (fo.get("where") or {}).items():
            if k not in vary:
                raise SweepError(f"{path}: force_overrides: where: '{k}' is not a 'vary' key")
            ok = ok and _same(vary[k], want)
        if ok:
            return dict(fo["set"] or {})
    return {}


def _same(v, want) -> bool:
    if isinstance(v, (int, float)) and isinstance(want, (int, float)):
        return abs(float(v) - float(want)) <= 1e-9 * max(abs(float(want)), 1e-300)
    return v == want


def _matches(run: dict, key: str, want) -> bool:
    if key in ("F_ex", "phi", "D", "F_norm"):
        return abs(run[key] - float(want)) <= 1e-6 * max(abs(float(want)), 1e-12)
    if key == "seed":
        return run["seed"] == int(want)
    if key in run["vary"]:
        return _same(run["vary"][key], want)
    raise SweepError(f"select: unknown key '{key}' (F_ex, F_norm, phi, D, seed or a 'vary' key)")


def _check_lag(lag: float, cfg: dict, path: str) -> None:
    """`granudrag analyze` refuses a lag that is not a whole number of sampling intervals
    (its displacement moments): say so when the sweep is read, not after its runs."""
    interval = float(cfg["output"]["sample_every"]) * float(cfg["run"]["dt"])
    ratio = lag / interval
    if ratio < 1 - 1e-9 or abs(ratio - round(ratio)) > 1e-6 * ratio:
        raise SweepError(f"{path}: analysis lag {lag:g} is not a whole multiple of the sampling "
                         f"interval {interval:g} (output.sample_every x run.dt): set analysis.lag "
                         "or output.sample_every so that it is")


def core_hours(runs, packs, ns=NS_PER_PARTICLE_STEP) -> tuple[float, float]:
    """Time loop core-hours (N x steps x ns), and an upper bound for the packings
    (every FIRE iteration ~ one step, at most packing.max_iterations)."""
    run_h = sum(particle_steps(r) for r in runs) * ns * 1e-9 / 3600.0
    pack_h = sum(p["N"] * p["max_iterations"] for p in packs) * ns * 1e-9 / 3600.0
    return run_h, pack_h


def particle_steps(run: dict) -> float:
    """N x steps, in frictionless particle-steps (FRICTION_COST for a frictional run)."""
    return run["N"] * run["steps"] * (FRICTION_COST if run.get("frictional") else 1.0)


def run_minutes(run: dict, ns=NS_PER_PARTICLE_STEP, ns_by_threads: dict | None = None) -> float:
    """Wall minutes of one run on its threads, for Slurm's --time: the measured cost per
    core at the run's thread count where there is one (else `ns` with a 50% parallel
    efficiency margin), doubled for a noisy node, plus 10 minutes of set-up."""
    if ns_by_threads and run["threads"] in ns_by_threads:
        return particle_steps(run) * ns_by_threads[run["threads"]] * 1e-9 / 60.0 / run["threads"] * 2.0 + 10.0
    return particle_steps(run) * ns * 1e-9 / 60.0 / (0.5 * run["threads"]) + 10.0


def sweep_files(selection, sweeps_dir: str) -> list[str]:
    """'all' (every runs/sweeps/*.yaml), names (fig2) or paths, comma-separated or a list."""
    if selection in (None, "", "all"):
        files = sorted(glob.glob(os.path.join(sweeps_dir, "*.yaml")))
        if not files:
            raise SweepError(f"no sweep files in {sweeps_dir}")
        return files
    items = selection if isinstance(selection, list) else str(selection).split(",")
    files = []
    for it in (s.strip() for s in items):
        p = it if os.path.exists(it) else os.path.join(sweeps_dir, it if it.endswith(".yaml") else it + ".yaml")
        if not os.path.isfile(p):
            names = ", ".join(os.path.splitext(os.path.basename(f))[0]
                              for f in sorted(glob.glob(os.path.join(sweeps_dir, "*.yaml"))))
            raise SweepError(f"sweep '{it}': no such file (sweeps in {sweeps_dir}: {names})")
        files.append(os.path.abspath(p))
    return files


def estimate_text(expanded: list[dict], cores: int | None, ns=NS_PER_PARTICLE_STEP, scale: str = "full") -> str:
    lines = [f"granudrag sweep: ESTIMATED cost (an estimate: grains x steps x {ns:g} ns per "
             f"particle-step per core, x {FRICTION_COST:g} with friction, the time loop's measured cost in bench/LOG.md; "
             "packings bounded by packing.max_iterations FIRE iterations ~ steps)"]
    tot_r = tot_p = 0.0
    for e in expanded:
        rh, ph = core_hours(e["runs"].values(), e["packs"].values(), ns)
        tot_r, tot_p = tot_r + rh, tot_p + ph
        desc = f" ({e['description']}" + ("; reduced to scale small)" if scale == "small" else ")") \
            if e["description"] else ""
        lines.append(f"  {e['name']}{desc}: {len(e['runs'])} runs, {len(e['packs'])} packings: "
                     f"{rh:.3g} core-hours (+ packings <= {ph:.3g})")
    lines.append(f"  total: {tot_r:.3g} core-hours of runs (+ packings <= {tot_p:.3g})")
    if cores:
        lines.append(f"  on {cores} cores: about {tot_r / cores:.3g} hours of wall time for the runs "
                     f"(runs already done are not subtracted)")
    return "\n".join(lines)


def main(argv=None) -> int:
    import argparse
    here = os.path.dirname(os.path.abspath(__file__))
    repo = os.path.dirname(os.path.dirname(here))
    ap = argparse.ArgumentParser(description="expand sweep files and print the cost estimate")
    ap.add_argument("sweeps", nargs="*", default=["all"])
    ap.add_argument("--scale", default="full", choices=["full", "small", "quick"])
    ap.add_argument("--granudrag", default=os.path.join(repo, "build/release/granudrag"))
    ap.add_argument("--list", action="store_true", help="list every run")
    a = ap.parse_args(argv)
    try:
        files = sweep_files(",".join(a.sweeps), os.path.join(repo, "runs/sweeps"))
        res = Resolver(a.granudrag)
        loaded = [load(f, a.scale) for f in files]
        ex = [expand(sw, repo, res) for sw in loaded if not sw["skip"]]
    except SweepError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(estimate_text(ex, None, scale=a.scale))
    if a.list:
        for e in ex:
            for r in e["runs"].values():
                print(f"{e['name']}/{r['id']}: N {r['N']}, {r['steps']} steps, {run_minutes(r):.0f} min "
                      f"on {r['threads']} threads")
    return 0


if __name__ == "__main__":
    sys.exit(main())
