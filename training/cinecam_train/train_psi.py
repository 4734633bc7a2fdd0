"""Self-supervised training of ψ (paper §B and "Training details"): Adam, batch 1024, lr 0.002
divided by 10 every 10/35 of the run (the paper: every 10 of 35 epochs), loss L_aes.

ψ's inputs depend on (M0, C0) only, never on its output, so they are computed once for the whole
set; each step then projects the adjusted cameras for the losses.
"""
from __future__ import annotations

import dataclasses
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Dict, Optional, Tuple

import torch
from torch import Tensor
from tqdm import tqdm

from . import data, export, features as ft, losses, projection as pj
from .models import Psi
from .runs import Run, seed_everything

VARIANTS: Dict[str, Dict[str, bool]] = {
    "psi": {"cmp": True, "adj": True, "vis": True},
    "psi_no_vis": {"cmp": True, "adj": True, "vis": False},
    "psi_no_adj_vis": {"cmp": True, "adj": False, "vis": False},
    "psi_distill": {"cmp": True, "adj": True, "vis": True},
}
# Weight of the distillation term (a departure from the paper, docs/TRAINING.md): squared error
# between ψ's raw output and the exact adjuster's Δ in the same units. 1.0 in the first round;
# 0.1 measured better (500 steps: 58.5 px vs 72.6 px; 0.03: 57.7 px with AdjDis 0.021 m, 0.01: 60.7 px).
DISTILL_WEIGHT = 0.1


@dataclass
class PsiConfig:
    variant: str = "psi"
    steps: int = 3000
    batch: int = 1024
    lr: float = 0.002
    # ÷10 at these fractions of the run. The paper's schedule is every 10 of 35 epochs (10/35,
    # 20/35, 30/35); at a CPU budget of a few epochs that leaves most steps at lr ≤ 2e-4, so the
    # `cpu` preset decays at 0.6 and 0.85 (measured: 500 steps reach 72.6 px instead of 87.4 px).
    milestones: Tuple[float, ...] = (10 / 35, 20 / 35, 30 / 35)
    distill_weight: float = DISTILL_WEIGHT
    train_limit: int = 0   # 0: every training sample
    test_limit: int = 20000
    seed: int = 0
    distill: bool = False
    # Round 3 (docs/TRAINING.md): weight of L_cmp on the pairs whose stored teacher C0* is unsolved
    # (the exact adjuster cannot reach the line with every joint's visibility kept, so it stops
    # short); 1.0 keeps round 2's loss. Needs a set with `solved` (`cinecam dataset psi --teacher-band`).
    unsolved_cmp_weight: float = 1.0
    # Multiplier of the distillation term on those unsolved pairs (1.0: round 2), so ψ learns to
    # stop short where the teacher does instead of breaking the shot's visibility.
    unsolved_distill_weight: float = 1.0
    # Extra weight on L_vis on top of L_aes's 0.01 (0: round 2).
    vis_weight: float = 0.0
    uses: Dict[str, bool] = field(default_factory=dict)


def prepare(samples: Dict[str, Tensor]) -> Dict[str, Tensor]:
    """Features and loss inputs for every sample, computed in chunks."""
    out: Dict[str, list] = {}
    n = samples["pose"].shape[0]
    for lo in tqdm(range(0, n, 8192), desc="ψ features", unit="chunk", leave=False):
        pose, cam, focal = samples["pose"][lo:lo + 8192], samples["camera"][lo:lo + 8192], samples["focal_mm"][lo:lo + 8192]
        intr = pj.Intrinsics(focal)
        x = ft.psi_inputs(pose, cam, intr)
        pos = ft.positions(pose)
        _, _, visible = pj.project(pos, cam, intr)
        for k, v in {"actor": x.actor, "camera_tokens": x.camera, "globals": x.globals, "heading": x.heading,
                     "pos": pos, "c0": cam, "focal": focal, "visible0": visible}.items():
            out.setdefault(k, []).append(v)
    return {k: torch.cat(v) for k, v in out.items()}


def adjust(model: Psi, s: Dict[str, Tensor], idx: Tensor) -> Tensor:
    y = model(s["actor"][idx], s["camera_tokens"][idx], s["globals"][idx])
    return ft.psi_apply(y, s["c0"][idx], s["heading"][idx])


@torch.no_grad()
def evaluate(model: Psi, s: Dict[str, Tensor]) -> Dict[str, float]:
    model.eval()
    idx = torch.arange(s["c0"].shape[0])
    c0_star = torch.cat([adjust(model, s, i) for i in idx.split(8192)])
    model.train()
    return losses.psi_metrics(s["pos"], s["c0"], c0_star, pj.Intrinsics(s["focal"]))


def train(cfg: PsiConfig, dataset: Path, out: Path, train_set: Dict[str, Tensor], test_set: Dict[str, Tensor]) -> Tuple[Psi, Dict]:
    """Trains one variant; writes config, log, metrics and `<variant>.safetensors` into `out`."""
    cfg.uses = VARIANTS[cfg.variant]
    run = Run(out, dict(asdict(cfg), dataset=str(dataset)))
    seed_everything(cfg.seed)
    model = Psi()
    # Start from "no adjustment" (Δ = 0), which is where a good adjustor stays for good shots.
    torch.nn.init.zeros_(model.fuse2.weight)
    torch.nn.init.zeros_(model.fuse2.bias)
    opt = torch.optim.Adam(model.parameters(), lr=cfg.lr)
    sched = torch.optim.lr_scheduler.MultiStepLR(opt, [max(1, round(f * cfg.steps)) for f in cfg.milestones], 0.1)
    n = train_set["c0"].shape[0]
    gen = torch.Generator().manual_seed(cfg.seed)
    perm, at = torch.randperm(n, generator=gen), 0
    bar = tqdm(range(cfg.steps), desc=f"train {cfg.variant}", unit="step")
    for step in bar:
        if at + cfg.batch > n:
            perm, at = torch.randperm(n, generator=gen), 0
        idx, at = perm[at:at + cfg.batch], at + cfg.batch
        y = model(train_set["actor"][idx], train_set["camera_tokens"][idx], train_set["globals"][idx])
        c0_star = ft.psi_apply(y, train_set["c0"][idx], train_set["heading"][idx])
        terms = losses.psi_terms(train_set["pos"][idx], train_set["c0"][idx], c0_star,
                                 pj.Intrinsics(train_set["focal"][idx]), train_set["visible0"][idx])
        # L_cmp down-weighted where the teacher could not keep the visibility (an option).
        cmp_weight = torch.where(train_set["solved"][idx], 1.0, cfg.unsolved_cmp_weight) \
            if cfg.unsolved_cmp_weight != 1.0 and "solved" in train_set else None
        loss = losses.psi_loss(terms, cfg.uses, cmp_weight)
        if cfg.vis_weight:
            loss = loss + cfg.vis_weight * terms["vis"].mean()
        if cfg.distill:
            sq = ((y - train_set["y_exact"][idx]) ** 2).sum(-1)
            if cfg.unsolved_distill_weight != 1.0 and "solved" in train_set:
                sq = sq * torch.where(train_set["solved"][idx], 1.0, cfg.unsolved_distill_weight)
            loss = loss + cfg.distill_weight * sq.mean()
        opt.zero_grad()
        loss.backward()
        opt.step()
        sched.step()
        if step % 50 == 0 or step == cfg.steps - 1:
            means = {k: float(v.mean()) for k, v in terms.items()}
            bar.set_postfix(loss=f"{loss.item():.4f}", cmp_px=f"{means['cmp'] * 1920:.0f}")
            run.info(f"step {step} loss {loss.item():.5f} " + " ".join(f"{k} {v:.5f}" for k, v in means.items())
                     + f" lr {sched.get_last_lr()[0]:.2e}")
    metrics = evaluate(model, test_set)
    metrics.update(steps=cfg.steps, train_samples=n, test_samples=int(test_set["c0"].shape[0]))
    metrics = run.finish(metrics)
    provenance = {"data": f"psi set sha256:{data.manifest_hash(dataset)}", "commit": export.git_commit(),
                  "seed": cfg.seed, "steps": cfg.steps, "variant": cfg.variant, "metrics": metrics}
    export.save(model, out / f"{cfg.variant}.safetensors", trained=True, noise_std=0.0, provenance=provenance)
    return model, metrics


def exact_targets(s: Dict[str, Tensor], samples: Dict[str, Tensor], cache: Optional[Path], key: str) -> Tensor:
    """The exact adjuster's C0* expressed as ψ's raw output: Δ_p rotated into the pose's canonical
    frame ÷ 0.5 m, Δ angles (wrapped) ÷ 10°. A set that stores its teacher's C0* (`c0_star`, round 3:
    the exact adjuster with LineRule::NearMiddle, written by `cinecam dataset psi --teacher-band`)
    gives it directly; otherwise the default exact adjuster runs here (Rust, through the Python
    bindings; $CINECAM_LIBRARY)."""
    path = Path(cache) / f"psi-exact-{key}.pt" if cache is not None else None
    if path is not None and path.exists():
        return torch.load(path, weights_only=True)
    if "c0_star" in samples:
        star = samples["c0_star"]
    else:
        import cinecam  # the project's bindings; only the distillation needs them

        adjustor = cinecam.ExactAdjustor()
        intr = {f: cinecam.Intrinsics(focal_length_mm=f) for f in sorted(set(samples["focal_mm"].tolist()))}
        pose, cam, focal = samples["pose"].numpy(), samples["camera"].numpy(), samples["focal_mm"].tolist()
        star = torch.stack([torch.from_numpy(adjustor.adjust(intr[focal[i]], cam[i], pose[i])[0])
                            for i in tqdm(range(len(focal)), desc="exact adjuster", unit="pair", mininterval=2.0)])
    delta_p = torch.einsum("nij,nj->ni", pj.ry(-s["heading"]), star[:, :3] - s["c0"][:, :3])
    delta_a = pj.wrap_degrees(star[:, 3:] - s["c0"][:, 3:])
    y = torch.cat([delta_p, delta_a], -1) / torch.tensor(ft.PSI_DELTA_SCALE)
    if path is not None:
        path.parent.mkdir(parents=True, exist_ok=True)
        torch.save(y, path)
    return y


def load_sets(dataset: Path, train_limit: int, test_limit: int, distill: bool,
              cache: Optional[Path]) -> Tuple[Dict[str, Tensor], Dict[str, Tensor]]:
    """The prepared train and held-out test sets (with the exact targets when distilling)."""
    raw = data.load_psi(dataset, "train", train_limit or None)
    tr = prepare(raw)
    if "solved" in raw:
        tr["solved"] = raw["solved"].bool()
    if distill:
        tr["y_exact"] = exact_targets(tr, raw, cache, f"{data.manifest_hash(dataset)[:16]}-{train_limit}")
    te = prepare(data.load_psi(dataset, "test", test_limit or None))
    return tr, te


def train_variants(dataset: Path, out: Path, cache: Optional[Path], steps: int, variant_steps: int,
                   train_limit: int, test_limit: int, variants: Tuple[str, ...],
                   milestones: Tuple[float, ...] = (10 / 35, 20 / 35, 30 / 35),
                   distill_weight: float = DISTILL_WEIGHT, distill_lr: float = 0.002,
                   overrides: Optional[Dict[str, object]] = None) -> Dict[str, Dict]:
    """The shipped ψ (`psi_distill`: L_aes plus distillation, `steps` steps) and the paper's
    ablation variants (`psi`, `psi_no_vis`, `psi_no_adj_vis`: self-supervised with the L_aes terms
    the paper keeps and the paper's lr 0.002, `variant_steps` steps each). Each writes
    `<out>/<name>/<name>.safetensors`. `overrides` (PsiConfig fields, `--set` on the command line)
    apply to `psi_distill` only."""
    train_set, test_set = load_sets(dataset, train_limit, test_limit, "psi_distill" in variants, cache)
    results: Dict[str, Dict] = {}
    for name in variants:
        cfg = PsiConfig(variant=name, steps=steps if name == "psi_distill" else variant_steps,
                        train_limit=train_limit, test_limit=test_limit, distill=name == "psi_distill",
                        milestones=tuple(milestones), distill_weight=distill_weight,
                        lr=distill_lr if name == "psi_distill" else 0.002)
        if name == "psi_distill" and overrides:
            cfg = dataclasses.replace(cfg, **overrides)
        _, results[name] = train(cfg, dataset, out / name, train_set, test_set)
    return results
