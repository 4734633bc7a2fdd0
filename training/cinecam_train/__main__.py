"""Command line: `python -m cinecam_train {all,psi,g,golden,smoke} ...` (docs/TRAINING.md)."""
from __future__ import annotations

import argparse
import dataclasses
import json
import os
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path
from typing import Dict, List

import torch

from . import train_g, train_psi

REPO = Path(__file__).resolve().parents[2]
PSI_NAMES = ("psi_distill", "psi", "psi_no_vis", "psi_no_adj_vis")
G_NAMES = ("pretrain", "g_no_feat_shp", "g_no_shp", "g", "emocam", "plaincam")

# Budgets: `cpu` fits 100 minutes on a shared 2-core machine (ψ and G run side by side, one core
# each); `paper` is the paper's schedule (ψ 35 epochs of batch 1024; G 100 + 45 epochs of batch 10).
PRESETS: Dict[str, Dict[str, Dict]] = {
    "cpu": {
        # Round 3 (docs/TRAINING.md): the users' camera mixture (`cinecam dataset psi --users`), 12,000 steps.
        "psi": {"steps": 12000, "variant_steps": 600, "train_limit": 0, "test_limit": 20000,
                "milestones": (0.6, 0.85), "distill_weight": 0.1, "distill_lr": 0.01},
        # Round 3 (docs/TRAINING.md): follow output frame, spectral loss on camera paths,
        # travel-weighted batches, pose noise, a stronger noise input, 2.5× the pretraining.
        "g": {"pretrain_steps": 3000, "ae_steps": 1000, "adv_steps": 400, "batch": 32, "train_limit": 0,
              "test_limit": 1024, "pretrain_lr": 0.002, "pretrain_milestones": (0.6, 0.85),
              "plain_pretrain_steps": 600, "plain_adv_steps": 150, "noise_std": 0.3, "spec_weight": 0.3,
              "travel_weight": 1.0, "pose_noise_m": 0.002, "follow_damping_s": 1.0, "follow_velocity_omega": 3.0},
    },
    # A minute's check of the whole `all` pipeline (not for shipping).
    "tiny": {
        "psi": {"steps": 20, "variant_steps": 10, "train_limit": 2048, "test_limit": 512,
                "milestones": (0.6, 0.85), "distill_weight": 0.1, "distill_lr": 0.01},
        "g": {"pretrain_steps": 10, "ae_steps": 10, "adv_steps": 5, "batch": 8, "train_limit": 64,
              "test_limit": 32, "pretrain_lr": 0.002, "pretrain_milestones": (0.6, 0.85),
              "plain_pretrain_steps": 5, "plain_adv_steps": 5},
    },
    "paper": {
        "psi": {"steps": 35 * 156, "variant_steps": 35 * 156, "train_limit": 0, "test_limit": 0,
                "milestones": (10 / 35, 20 / 35, 30 / 35), "distill_weight": 0.1, "distill_lr": 0.002},
        "g": {"pretrain_steps": 100 * 1741, "ae_steps": 20000, "adv_steps": 45 * 1741, "batch": 10,
              "train_limit": 0, "test_limit": 0, "pretrain_lr": 0.005, "pretrain_milestones": (0.25, 0.5, 0.75)},
    },
}

EXAMPLES = """examples:
  python -m cinecam_train all --preset cpu                  # ψ, G and every variant into models/ (≤ 100 min)
  python -m cinecam_train psi --preset cpu --out /work/runs/psi
  python -m cinecam_train psi --data /work/data/psi-r3 --out /work/runs/psi-r3 --variants psi_distill --set unsolved_cmp_weight=0
  python -m cinecam_train g --preset cpu --out /work/runs/g --variants pretrain g
  python -m cinecam_train golden --out tests/fixtures       # random-weight parity files for the Rust tests
  python -m cinecam_train smoke --out /tmp/smoke            # a few hundred steps on a tiny set, then export
"""


def _threads(n: int) -> None:
    torch.set_num_threads(n)


def cmd_psi(a: argparse.Namespace) -> Dict:
    _threads(a.threads)
    p = PRESETS[a.preset]["psi"]
    overrides = set_overrides(a.set, train_psi.PsiConfig)
    steps = int(overrides.pop("steps", p["steps"]))
    return train_psi.train_variants(Path(a.data), Path(a.out), Path(a.cache), steps, p["variant_steps"],
                                    p["train_limit"], p["test_limit"], tuple(a.variants), p["milestones"],
                                    p["distill_weight"], p["distill_lr"], overrides)


def set_overrides(pairs: List[str], config: type = train_g.GConfig) -> Dict[str, object]:
    """`KEY=VALUE` pairs for the fields of `config` (GConfig, or PsiConfig for `psi`), each parsed
    as its field's type (experiments)."""
    fields = {f.name: f for f in dataclasses.fields(config)}
    out: Dict[str, object] = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or key not in fields:
            raise SystemExit(f"--set {pair!r}: expected KEY=VALUE with KEY one of {sorted(fields)}")
        kind = type(fields[key].default) if fields[key].default is not dataclasses.MISSING else str
        out[key] = tuple(float(v) for v in value.split(",")) if kind is tuple else kind(value)
    return out


def cmd_g(a: argparse.Namespace) -> Dict:
    _threads(a.threads)
    cfg = train_g.GConfig(**{**PRESETS[a.preset]["g"], **set_overrides(a.set)})
    return train_g.train_all(cfg, Path(a.data), Path(a.out), Path(a.cache), tuple(a.variants))


def cmd_golden(a: argparse.Namespace) -> None:
    from . import golden

    golden.write_all(Path(a.out))


def cmd_smoke(a: argparse.Namespace) -> None:
    from . import smoke

    smoke.run(Path(a.out), a.data_psi, a.data_g)


def _child_env() -> Dict[str, str]:
    """The environment of the training subprocesses: this package and the project's Python
    bindings (the ψ distillation calls the exact adjuster) ahead of the caller's PYTHONPATH."""
    paths = [str(Path(__file__).resolve().parents[1]), str(REPO / "bindings" / "python"), os.environ.get("PYTHONPATH", "")]
    return dict(os.environ, PYTHONPATH=os.pathsep.join(p for p in paths if p))


def cmd_all(a: argparse.Namespace) -> None:
    """ψ and G side by side (one thread each; the machine has two cores): one process trains ψ and
    its variants and then PlainCam, the other G's pretraining and adversarial variants. Then the
    weights go into `--models` (only once everything finished)."""
    runs = Path(a.runs) / time.strftime("all-%Y%m%d-%H%M%S")
    common = ["--preset", a.preset, "--cache", a.cache, "--threads", "1"]
    g_cmd = [sys.executable, "-m", "cinecam_train", "g", "--data", a.data_g, *common]
    lanes = {
        "psi": [[sys.executable, "-m", "cinecam_train", "psi", "--data", a.data_psi, "--out", str(runs / "psi"), *common],
                [*g_cmd, "--out", str(runs / "plaincam"), "--variants", "plaincam"]],
        "g": [[*g_cmd, "--out", str(runs / "g"), "--variants", *[n for n in G_NAMES if n != "plaincam"]]],
    }
    started = time.time()
    runs.mkdir(parents=True, exist_ok=True)
    # Each lane is one shell running its commands in turn, so at most two trainings run at once.
    procs = {k: subprocess.Popen(" && ".join(shlex.join(c) for c in cmds), shell=True, executable="/bin/bash",
                                 stdout=open(runs / f"{k}.out", "w"), stderr=subprocess.STDOUT, env=_child_env())
             for k, cmds in lanes.items()}
    print(f"training ψ (then PlainCam) and G side by side; progress in {runs}/psi.out and {runs}/g.out")
    failed = [k for k, p in procs.items() if p.wait() != 0]
    if failed:
        sys.exit(f"training failed: {failed} (see {runs})")
    models = Path(a.models)
    (models / "variants").mkdir(parents=True, exist_ok=True)
    shutil.copy(runs / "psi" / "psi_distill" / "psi_distill.safetensors", models / "psi.safetensors")
    shutil.copy(runs / "g" / "g.safetensors", models / "g.safetensors")
    for name in PSI_NAMES[1:]:
        shutil.copy(runs / "psi" / name / f"{name}.safetensors", models / "variants" / f"{name}.safetensors")
    for name in G_NAMES:
        if name != "g":
            src = runs / ("plaincam" if name == "plaincam" else "g") / f"{name}.safetensors"
            shutil.copy(src, models / "variants" / f"{name}.safetensors")
    g_metrics = json.loads((runs / "g" / "metrics.json").read_text())["variants"]
    g_metrics.update(json.loads((runs / "plaincam" / "metrics.json").read_text())["variants"])
    summary = {"wall_s": round(time.time() - started, 1), "runs": str(runs), "preset": a.preset,
               "models": str(models), "command": " ".join(sys.argv),
               "psi": {n: json.loads((runs / "psi" / n / "metrics.json").read_text()) for n in PSI_NAMES},
               "g": g_metrics}
    (runs / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    print(json.dumps(summary, indent=2))


def main(argv: List[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m cinecam_train", description=__doc__, epilog=EXAMPLES,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)

    def common(p: argparse.ArgumentParser) -> None:
        p.add_argument("--preset", choices=sorted(PRESETS), default="cpu")
        p.add_argument("--cache", default="/work/runs/cache", help="feature cache directory (outside git)")
        p.add_argument("--threads", type=int, default=2)

    p = sub.add_parser("all", help="ψ, G and all variants, exported into models/", epilog=EXAMPLES,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    common(p)
    p.add_argument("--data-psi", default="/work/data/psi-r3", help="ψ set (cinecam dataset psi --users --out DIR)")
    p.add_argument("--data-g", default="/work/data/g")
    p.add_argument("--runs", default="/work/runs")
    p.add_argument("--models", default=str(REPO / "models"))
    p.set_defaults(func=cmd_all)

    p = sub.add_parser("psi", help="train ψ (shipped, distilled) and its ablation variants")
    common(p)
    p.add_argument("--data", default="/work/data/psi-r3", help="ψ set (cinecam dataset psi --users --out DIR)")
    p.add_argument("--out", required=True)
    p.add_argument("--variants", nargs="+", choices=PSI_NAMES, default=list(PSI_NAMES))
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a PsiConfig field of psi_distill, e.g. --set steps=6000 --set unsolved_cmp_weight=0")
    p.set_defaults(func=cmd_psi)

    p = sub.add_parser("g", help="pretrain G, then the adversarial variants, EmoCam and PlainCam")
    common(p)
    p.add_argument("--data", default="/work/data/g")
    p.add_argument("--out", required=True)
    p.add_argument("--variants", nargs="+", choices=G_NAMES, default=list(G_NAMES))
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a GConfig field of the preset, e.g. --set spec_weight=0.1 --set pretrain_steps=2000")
    p.set_defaults(func=cmd_g)

    p = sub.add_parser("golden", help="random-weight golden files for the Rust parity tests")
    p.add_argument("--out", default=str(REPO / "tests" / "fixtures"))
    p.set_defaults(func=cmd_golden)

    p = sub.add_parser("smoke", help="a tiny end-to-end training and export (used by the test suite)")
    p.add_argument("--out", required=True)
    p.add_argument("--data-psi", default=None, help="a ψ set to sample from (default: a synthetic one)")
    p.add_argument("--data-g", default=None, help="a G set to sample from (default: a synthetic one)")
    p.set_defaults(func=cmd_smoke)

    args = parser.parse_args(argv)
    args.func(args)


if __name__ == "__main__":
    main()
