"""What burn's generic convolution backward costs on libtorch, per encoder layer.

burn-tch 0.22 implements `conv2d` with libtorch's convolution but not the backward ops
`conv2d_x_backward` / `conv2d_weight_backward`, so burn's autodiff falls back to the generic
formulas of burn-backend (`ops/modules/conv.rs`):
  input gradient  = conv_transpose2d(grad_out, weight, stride, padding, output_padding)
  weight gradient = conv2d(x.swap(0, 1), grad_out.swap(0, 1), stride=dilation,
                           padding=padding, dilation=stride).swap(0, 1)
The second is a convolution whose "kernel" is the whole output gradient map (H_out x W_out,
dilated by the stride) over batch-as-channels tensors, a shape oneDNN has no fast path for.
This script times both against libtorch's own backward (autograd) on the same tensors and
checks they agree, at the shapes of the CFM encoder's training step: a minimal reproduction
for burn's maintainers, in PyTorch alone.

    .venv/bin/python benchmarks/conv_backward_fallback.py [--batch 32] [--channels 3] [--width 0.5]
"""

import argparse
import json
import statistics
import time

import torch
import torch.nn.functional as F

LAYERS = [(64, 3, 1), (64, 4, 2), (64, 3, 1), (128, 4, 2), (256, 4, 2), (256, 4, 2)]


def median_s(runs, f):
    f()
    t = []
    for _ in range(runs):
        t0 = time.perf_counter()
        f()
        t.append(time.perf_counter() - t0)
    return statistics.median(t)


def output_padding(size_in, size_out, kernel, stride, padding):
    # burn-backend's calculate_padding_out, dilation 1
    return max(0, size_in - ((size_out - 1) * stride - 2 * padding + kernel))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--batch", type=int, default=32)
    p.add_argument("--channels", type=int, default=3)
    p.add_argument("--width", type=float, default=0.5)
    p.add_argument("--runs", type=int, default=5)
    p.add_argument("--threads", type=int, default=0)
    a = p.parse_args()
    if a.threads:
        torch.set_num_threads(a.threads)
    torch.manual_seed(0)
    rows, c_in, size = 2 * a.batch, a.channels, 64
    out = []
    for i, (c_out, k, s) in enumerate(LAYERS):
        c_out = max(1, round(c_out * a.width))
        x = torch.rand(rows, c_in, size, size) * 2 - 1
        w = (torch.rand(c_out, c_in, k, k) * 2 - 1) * 0.1
        y = F.conv2d(x, w, None, s, 1)
        g = torch.rand_like(y)
        h_out = y.shape[2]

        xi = x.clone().requires_grad_(True)
        wi = w.clone().requires_grad_(True)
        yi = F.conv2d(xi, wi, None, s, 1)

        def native():
            # libtorch's own backward of the recorded convolution (its graph is kept)
            return torch.autograd.grad(yi, [xi, wi], g, retain_graph=True)

        def fallback():
            op = output_padding(size, h_out, k, s, 1)
            gx = F.conv_transpose2d(g, w, None, s, 1, op)
            gw = F.conv2d(x.transpose(0, 1), g.transpose(0, 1), None, 1, 1, s).transpose(0, 1)
            return gx, gw[:, :, :k, :k]

        (nx, nw), (fx, fw) = native(), fallback()
        agree = bool(torch.allclose(nx, fx, rtol=1e-3, atol=1e-3) and torch.allclose(nw, fw, rtol=1e-3, atol=1e-2))

        def weight_native():
            torch.autograd.grad(yi, [wi], g, retain_graph=True)

        def weight_fallback():
            F.conv2d(x.transpose(0, 1), g.transpose(0, 1), None, 1, 1, s)

        def input_fallback():
            F.conv_transpose2d(g, w, None, s, 1, output_padding(size, h_out, k, s, 1))

        forward = median_s(a.runs, lambda: F.conv2d(x, w, None, s, 1))
        row = {
            "layer": f"conv{i + 1}", "input": [rows, c_in, size, size], "kernel": k, "stride": s,
            "agree": agree, "forward_s": forward,
            "native_backward_s": median_s(a.runs, native),
            "fallback_backward_s": median_s(a.runs, fallback),
            "native_weight_grad_s": median_s(a.runs, weight_native),
            "fallback_weight_grad_s": median_s(a.runs, weight_fallback),
            "fallback_input_grad_s": median_s(a.runs, input_fallback),
        }
        out.append(row)
        c_in, size = c_out, h_out
    print(f"{'layer':7}{'input':>18}{'fwd ms':>9}{'bwd native':>12}{'bwd burn':>10}{'ratio':>7}"
          f"{'dW native':>11}{'dW burn':>9}{'dX burn':>9}  agree")
    for r in out:
        print(f"{r['layer']:7}{'x'.join(map(str, r['input'])):>18}{1e3 * r['forward_s']:9.1f}"
              f"{1e3 * r['native_backward_s']:12.1f}{1e3 * r['fallback_backward_s']:10.1f}"
              f"{r['fallback_backward_s'] / max(r['native_backward_s'], 1e-9):7.2f}"
              f"{1e3 * r['native_weight_grad_s']:11.1f}{1e3 * r['fallback_weight_grad_s']:9.1f}"
              f"{1e3 * r['fallback_input_grad_s']:9.1f}  {r['agree']}")
    tn = sum(r["native_backward_s"] for r in out)
    tf = sum(r["fallback_backward_s"] for r in out)
    print(f"all layers: backward {1e3 * tn:.0f} ms native, {1e3 * tf:.0f} ms through burn's generic formulas ({tf / tn:.2f}x)")
    print(json.dumps({"torch": torch.__version__, "threads": torch.get_num_threads(), "batch": a.batch,
                      "channels": a.channels, "width": a.width, "layers": out}))


if __name__ == "__main__":
    main()
