"""The peers of the cinecam runtime, timed on the same weights and inputs:
PyTorch eager and ONNX Runtime, one thread each. Writes the weight files the
Rust side loads and a JSON of median seconds per case. Run by bench/run.sh.

Usage: python bench/peers.py --weights models/g.safetensors --psi models/psi.safetensors --out DIR
"""
from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "training"))
from cinecam_train import export  # noqa: E402
from cinecam_train.models import G, Psi  # noqa: E402

T, BATCH, GRU_SIZE = 150, 64, 256


def median_seconds(f, min_reps: int = 5, min_time: float = 1.0) -> float:
    f()
    samples, start = [], time.perf_counter()
    while len(samples) < min_reps or time.perf_counter() - start < min_time:
        t = time.perf_counter()
        f()
        samples.append(time.perf_counter() - t)
    return statistics.median(samples)


class GNet(torch.nn.Module):
    """G's network from normalised inputs (what ONNX can export: tensors in, Δ out)."""

    def __init__(self, g: G) -> None:
        super().__init__()
        self.g = g

    def forward(self, v, m, c, d, e):
        return self.g.delta({"v": v, "m": m, "c": c, "d": d, "e": e})


class GStep(torch.nn.Module):
    """One streaming step of G: one frame and the GRU state in, Δ and the new state out."""

    def __init__(self, g: G) -> None:
        super().__init__()
        self.g = g

    def forward(self, v, m, c, d, e, h):
        zl, zs = self.g.enc(d)
        mixed = self.g.dec.input(torch.cat([v, m, c], -1)) * zs + zl
        hs, h1 = self.g.dec.gru(torch.cat([mixed, e], -1), h)
        y = self.g.dec.head2(torch.nn.functional.leaky_relu(self.g.dec.head1(hs), 0.2))
        return y * self.g.norm.out_std, h1


class PsiNet(torch.nn.Module):
    def __init__(self, psi: Psi) -> None:
        super().__init__()
        self.psi = psi

    def forward(self, actor, camera, globals_):
        return self.psi(actor, camera, globals_)


def g_inputs(b: int, t: int):
    gen = torch.Generator().manual_seed(1)
    r = lambda *s: torch.randn(*s, generator=gen)
    v = r(b, t, 189)
    return (v, r(b, t, 189), r(b, t, 9), v.abs(), r(b, t, 1) * 0.3)


def ort_session(model: torch.nn.Module, args, names, path: Path):
    import onnxruntime as ort
    torch.onnx.export(model, args, str(path), input_names=names, opset_version=17, dynamo=False)
    opts = ort.SessionOptions()
    opts.intra_op_num_threads = 1
    opts.inter_op_num_threads = 1
    sess = ort.InferenceSession(str(path), opts, providers=["CPUExecutionProvider"])
    feed = {n: a.numpy() for n, a in zip(names, args)}
    return lambda: sess.run(None, feed)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--weights", type=Path, required=True, help="a G weight file (shipped or golden)")
    ap.add_argument("--psi", type=Path, required=True, help="a ψ weight file")
    ap.add_argument("--out", type=Path, required=True)
    a = ap.parse_args()
    torch.set_num_threads(1)
    a.out.mkdir(parents=True, exist_ok=True)
    g = export.load(a.weights).eval()
    psi = export.load(a.psi).eval()
    # Clean copies (no golden inputs/outputs) for the Rust side: same weights, same sizes.
    export.save(g, a.out / "g.safetensors", trained=False, noise_std=0.0, provenance={"data": str(a.weights)})
    export.save(psi, a.out / "psi.safetensors", trained=False, noise_std=0.0, provenance={"data": str(a.psi)})
    res: dict[str, float] = {}
    with torch.no_grad():
        for b in (1, BATCH):
            x = g_inputs(b, T)
            net = GNet(g)
            res[f"torch.g.b{b}"] = median_seconds(lambda: net(*x))
            res[f"ort.g.b{b}"] = median_seconds(ort_session(net, x, ["v", "m", "c", "d", "e"], a.out / f"g_b{b}.onnx"))
            gru = torch.nn.GRU(GRU_SIZE, GRU_SIZE, batch_first=True)
            xr = torch.randn(b, T, GRU_SIZE)
            res[f"torch.gru.b{b}"] = median_seconds(lambda: gru(xr))
            res[f"ort.gru.b{b}"] = median_seconds(ort_session(gru, (xr,), ["x"], a.out / f"gru_b{b}.onnx"))
        step = GStep(g)
        xs = g_inputs(1, 1) + (torch.zeros(1, 1, g.sizes["H"]),)
        res["torch.g.step"] = median_seconds(lambda: step(*xs), min_reps=200)
        res["ort.g.step"] = median_seconds(ort_session(step, xs, ["v", "m", "c", "d", "e", "h"], a.out / "g_step.onnx"), min_reps=200)
        pnet = PsiNet(psi)
        for b in (1, 1024):
            gen = torch.Generator().manual_seed(2)
            px = (torch.randn(b, 21, 8, generator=gen), torch.randn(b, 6, 8, generator=gen), torch.randn(b, 10, generator=gen))
            res[f"torch.psi.b{b}"] = median_seconds(lambda: pnet(*px), min_reps=50)
            res[f"ort.psi.b{b}"] = median_seconds(ort_session(pnet, px, ["actor", "camera", "globals"], a.out / f"psi_b{b}.onnx"), min_reps=50)
    (a.out / "peers.json").write_text(json.dumps(res, indent=1))
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
