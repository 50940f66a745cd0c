"""What burn 0.22.1's leaky ReLU costs under autodiff, reproduced in PyTorch alone.

burn-autodiff 0.22.1 has no leaky ReLU op, so `leaky_relu(x, s)` is recorded as burn-backend's
default: a comparison with 0, a scaling and a select (`mask_where`), each with its own backward.
This script times those three ops, forward and backward, against PyTorch's own `F.leaky_relu`
at the activations' shapes of the CFM encoder's training step (the `cpu` size: 64 images,
width 0.5). The project patches burn so that leaky ReLU is one op (vendor/README.md).

    .venv/bin/python benchmarks/leaky_relu_composite.py [--threads 2] [--width 0.5] [--images 64]
"""

import argparse

import torch
import torch.nn.functional as F

from conv_backward_fallback import median_s  # the same timing, from the script beside this one


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--width", type=float, default=0.5)
    p.add_argument("--images", type=int, default=64)
    p.add_argument("--runs", type=int, default=7)
    a = p.parse_args()
    torch.set_num_threads(a.threads)
    torch.manual_seed(0)
    # the encoder's six activations: channels (at width 1) and side
    layers = [(64, 64), (64, 32), (64, 32), (128, 16), (256, 8), (256, 4)]
    shapes = [(a.images, max(1, round(c * a.width)), s, s) for c, s in layers]
    xs = [torch.randn(*s, requires_grad=True) for s in shapes]
    gs = [torch.randn(*s) for s in shapes]

    def composite():
        for x, g in zip(xs, gs):
            torch.where(x < 0, x * 0.2, x).backward(g)

    def native():
        for x, g in zip(xs, gs):
            F.leaky_relu(x, 0.2).backward(g)

    for x, g in zip(xs, gs):
        assert torch.equal(torch.where(x < 0, x * 0.2, x), F.leaky_relu(x, 0.2))
    c, n = median_s(a.runs, composite), median_s(a.runs, native)
    print(f"leaky ReLU forward + backward over the encoder's activations ({a.threads} threads): "
          f"three ops {1e3 * c:.1f} ms, F.leaky_relu {1e3 * n:.1f} ms ({c / n:.1f}x)")


if __name__ == "__main__":
    main()
