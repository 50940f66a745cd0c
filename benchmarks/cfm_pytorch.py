"""PyTorch reference of the drape CFM encoder + forward model, for speed comparison only.

Same architecture as `agents/src/model` (six convolutions 64-64-64-128-256-256 with
LeakyReLU(0.2), Linear to k; 3-layer MLP forward model; InfoNCE with mu = exp(-||z - z'||^2)),
same batch, same Adam step. Prints one JSON line: train step seconds, samples/s, single-image
encode latency. Run through `benchmarks/cfm_vs_pytorch.sh`, which also runs the Rust side.
"""

import argparse
import json
import resource
import statistics
import time

import torch
from torch import nn


def encoder(c, k, width, size):
    layers, c_in = [], c
    for c_out, kernel, stride in [(64, 3, 1), (64, 4, 2), (64, 3, 1), (128, 4, 2), (256, 4, 2), (256, 4, 2)]:
        c_out = max(1, round(c_out * width))
        layers += [nn.Conv2d(c_in, c_out, kernel, stride, 1), nn.LeakyReLU(0.2)]
        c_in = c_out
    side = size // 16
    return nn.Sequential(*layers, nn.Flatten(), nn.Linear(c_in * side * side, k))


def transition(k, hidden=64):
    return nn.Sequential(nn.Linear(k + 6, hidden), nn.ReLU(), nn.Linear(hidden, hidden), nn.ReLU(), nn.Linear(hidden, k))


def info_nce(pred, z, z_next):
    b = pred.shape[0]
    neg = -torch.cdist(pred, z).pow(2)
    neg = neg.masked_fill(torch.eye(b, dtype=torch.bool), -1e9)
    pos = -(pred - z_next).pow(2).sum(1, keepdim=True)
    logits = torch.cat([neg, pos], 1)
    return -torch.log_softmax(logits, 1)[:, -1].mean()


def median_s(runs, f):
    """Median seconds of f over runs runs after one warm-up run."""
    f()
    t = []
    for _ in range(max(runs, 1)):
        t0 = time.perf_counter()
        f()
        t.append(time.perf_counter() - t0)
    return statistics.median(t)


def layer_profile(g, rows, channels, size, runs):
    """Each convolution of the encoder at the step's shapes (as `drape perf model --profile`)."""
    out, shape = [], (rows, channels, size, size)
    convs = [m for m in g if isinstance(m, nn.Conv2d)]
    for i, conv in enumerate(convs):
        x = torch.rand(*shape) * 2 - 1
        with torch.no_grad():
            y = conv(x)
        c_out, h, w = y.shape[1:]
        macs = rows * c_out * h * w * conv.in_channels * conv.kernel_size[0] * conv.kernel_size[1]

        def forward():
            with torch.no_grad():
                conv(x)

        def forward_backward():
            xi = x.clone().requires_grad_(i > 0)
            conv(xi).sum().backward()

        fwd, fb = median_s(runs, forward), median_s(runs, forward_backward)
        out.append({"layer": f"conv{i + 1}", "input": list(shape), "output": [rows, c_out, h, w],
                    "gflop": 2 * macs / 1e9, "forward_s": fwd, "forward_backward_s": fb,
                    "forward_gflops": 2 * macs / 1e9 / fwd, "forward_backward_gflops": 6 * macs / 1e9 / fb})
        shape = (rows, c_out, h, w)
    return out


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--channels", type=int, default=4)
    p.add_argument("--batch", type=int, default=64)
    p.add_argument("--k", type=int, default=8)
    p.add_argument("--width", type=float, default=1.0)
    p.add_argument("--steps", type=int, default=5)
    p.add_argument("--encodes", type=int, default=50)
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--profile", action="store_true",
                   help="also time each convolution forward and forward + backward at the step's shapes")
    a = p.parse_args()
    if a.threads:
        torch.set_num_threads(a.threads)
    torch.manual_seed(0)
    size = 64
    g, f = encoder(a.channels, a.k, a.width, size), transition(a.k)
    params = list(g.parameters()) + list(f.parameters())
    opt = torch.optim.Adam(params, lr=1e-3, weight_decay=1e-6)
    times = []
    for i in range(a.steps + 1):
        obs = torch.rand(a.batch, a.channels, size, size) * 2 - 1
        nxt = torch.rand(a.batch, a.channels, size, size) * 2 - 1
        u = torch.rand(a.batch, 6) * 2 - 1
        t0 = time.perf_counter()
        z_all = g(torch.cat([obs, nxt]))
        z, z_next = z_all[: a.batch], z_all[a.batch:]
        loss = info_nce(f(torch.cat([z, u], 1)), z, z_next)
        opt.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(params, 20.0)
        opt.step()
        if i > 0:
            times.append(time.perf_counter() - t0)
    step = statistics.median(times)
    x = torch.rand(1, a.channels, size, size) * 2 - 1
    lat = []
    with torch.no_grad():
        for i in range(a.encodes + 5):
            t0 = time.perf_counter()
            g(x).numpy()
            if i >= 5:
                lat.append(time.perf_counter() - t0)
    print(json.dumps({
        "framework": f"pytorch-{torch.__version__}", "batch": a.batch, "channels": a.channels,
        "width": a.width, "step_s": step, "samples_per_s": a.batch / step,
        "encode_ms": statistics.median(lat) * 1e3, "threads": torch.get_num_threads(),
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        "profile": {"layers": layer_profile(g, 2 * a.batch, a.channels, size, a.steps)} if a.profile else None,
    }))


if __name__ == "__main__":
    main()
