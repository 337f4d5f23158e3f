#!/usr/bin/python3
"""Writes tests/fcn/data/tiny_scripted_grasp.pt, the TorchScript model of torchscript_model_test.

Run with Debian's python3-torch (1.13, the libtorch release tracepick links):
    /usr/bin/python3 tests/fcn/make_scripted_model.py
CI does not install python3-torch, so the generated file is committed.

The model is a GG-CNN-shaped grasp net reduced to one fixed 1x1 convolution (1 -> 4 channels)
whose forward returns a tuple (quality, sin 2θ, cos 2θ, width) like GG-CNN's (pos, cos, sin,
width) — the C++ side concatenates a tuple along the channel axis. With input x:
    quality = x, sin 2θ = 0, cos 2θ = 1, width = 0.5 x + 0.25
"""
import os

import torch


class TinyGrasp(torch.nn.Module):
    def __init__(self):
        super().__init__()
        self.head = torch.nn.Conv2d(1, 4, kernel_size=1)
        with torch.no_grad():
            self.head.weight.copy_(torch.tensor([1.0, 0.0, 0.0, 0.5]).view(4, 1, 1, 1))
            self.head.bias.copy_(torch.tensor([0.0, 0.0, 1.0, 0.25]))

    def forward(self, x):
        y = self.head(x)
        return y[:, 0:1], y[:, 1:2], y[:, 2:3], y[:, 3:4]


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data", "tiny_scripted_grasp.pt")
    module = torch.jit.script(TinyGrasp().eval())
    torch.jit.save(module, out)
    x = torch.rand(1, 1, 8, 8)
    q, s, c, w = module(x)
    assert torch.allclose(q, x) and torch.allclose(w, 0.5 * x + 0.25) and torch.all(c == 1) and torch.all(s == 0)
    print("wrote", out, os.path.getsize(out), "bytes")


if __name__ == "__main__":
    main()
