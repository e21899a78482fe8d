#!/usr/bin/python3
"""A peer written apart from dualcontact: numpy's projected conjugate
gradients of Polonsky and Keer (Wear 231, 1999) on the same discretisation as
the half-space engine, to time dualcontact against.

  polonsky_keer.py M [--side 1] [--radius 1] [--depth 0.1627] [--shear 1] [--poisson 0.3] [--tolerance 1e-8]

A rigid paraboloid z = r^2 / (2 R) pressed a depth delta into an elastic
half-space; an M x M grid of square cells of side l / M, the pressure
constant on each, the normal displacement at the cell centres from Love's
closed form for a uniformly loaded rectangle, applied as a zero-padded
2M x 2M convolution (numpy.fft.rfft2). The approach delta is held; the
iteration starts from p = 1 everywhere and stops when the largest change of
a cell's pressure falls below tolerance x the largest pressure (dualcontact's
'local' rule with a relative tolerance). Prints the force, the iterations
and the seconds of the solve; the whole process is what the benchmark
times.
"""
import argparse
import time

import numpy as np


def love_kernel(m, h, e_star):
    """u_z at offset (i h, j h) from a unit pressure on a cell of side h centred at 0."""
    a = 0.5 * h
    offsets = np.arange(-m + 1, m) * h
    x, y = np.meshgrid(offsets, offsets, indexing="xy")

    def f(X, Y):
        """X asinh(Y/|X|) + Y asinh(X/|Y|), each term 0 where its prefactor is."""
        safe_x, safe_y = np.where(X == 0, 1, np.abs(X)), np.where(Y == 0, 1, np.abs(Y))
        return np.where(X == 0, 0.0, X * np.arcsinh(Y / safe_x)) + np.where(Y == 0, 0.0, Y * np.arcsinh(X / safe_y))

    k = f(x + a, y + a) - f(x + a, y - a) - f(x - a, y + a) + f(x - a, y - a)
    return k / (np.pi * e_star)


class Convolution:
    """u = K * p on the M x M grid, exactly (zero padding to 2M)."""

    def __init__(self, m, kernel):
        self.m, n = m, 2 * m
        padded = np.zeros((n, n))
        # offset (di, dj) at the circular position (di mod n, dj mod n)
        idx = np.arange(-m + 1, m) % n
        padded[np.ix_(idx, idx)] = kernel
        self.spectrum = np.fft.rfft2(padded)
        self.n = n

    def __call__(self, p):
        padded = np.zeros((self.n, self.n))
        padded[:self.m, :self.m] = p
        return np.fft.irfft2(np.fft.rfft2(padded) * self.spectrum, s=(self.n, self.n))[:self.m, :self.m]


def solve(m, side, radius, depth, shear, poisson, tolerance, max_iterations=100000):
    h = side / m
    e_star = 2 * shear / (1 - poisson)
    centres = -0.5 * side + (np.arange(m) + 0.5) * h
    x, y = np.meshgrid(centres, centres, indexing="xy")
    target = depth - (x * x + y * y) / (2 * radius)  # u_z wanted where in contact
    apply = Convolution(m, love_kernel(m, h, e_star))
    p = np.ones((m, m))
    t = np.zeros((m, m))
    g_old, restart = 1.0, True
    for iteration in range(1, max_iterations + 1):
        gap = apply(p) - target  # >= 0 outside contact, 0 in it
        active = p > 0
        g = np.where(active, gap, 0.0)
        G = np.sum(g * g)
        t = np.where(active, g + (0.0 if restart else G / g_old) * t, 0.0)
        g_old = G
        q = apply(t)
        tq = np.sum(np.where(active, q * t, 0.0))
        tau = np.sum(g * t) / tq if tq != 0 else 0.0
        previous = p.copy()
        p = p - tau * t
        # Cells that overlap and carry no pressure enter the contact.
        entering = (~active) & (gap < 0)
        p[entering] -= tau * gap[entering]
        restart = bool(entering.any())
        p = np.maximum(p, 0.0)
        if np.max(np.abs(p - previous)) < tolerance * max(np.max(p), 1e-300):
            return p, iteration, h
    return p, max_iterations, h


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("m", type=int)
    parser.add_argument("--side", type=float, default=1.0)
    parser.add_argument("--radius", type=float, default=1.0)
    parser.add_argument("--depth", type=float, default=0.1627)
    parser.add_argument("--shear", type=float, default=1.0)
    parser.add_argument("--poisson", type=float, default=0.3)
    parser.add_argument("--tolerance", type=float, default=1e-8)
    args = parser.parse_args()
    start = time.monotonic()
    p, iterations, h = solve(args.m, args.side, args.radius, args.depth, args.shear, args.poisson, args.tolerance)
    print(f"force {np.sum(p) * h * h:.9g} iterations {iterations} solve_seconds {time.monotonic() - start:.3f}")


if __name__ == "__main__":
    main()
