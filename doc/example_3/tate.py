#!/usr/bin/python3
"""The Alekseevskii-Tate model of a long rod penetrating a thick target,
integrated as an ODE, for the paper's Example 3 (doc/example_3.md).

    rho_p L dv/dt = -Y_p                       (the rod's rear decelerates)
    dL/dt         = -(v - u)                   (the rod erodes at its nose)
    rho_p (v - u)^2 / 2 + Y_p = rho_t u^2 / 2 + R_t   (pressure balance)
    dP/dt         = u                          (the nose in the target)

Y_p: the rod's strength, the Johnson-Cook yield stress A of the tungsten
alloy (Johnson and Cook 1983). R_t: the target's resistance, from Hill's
spherical cavity expansion for an elastic-perfectly plastic solid with the
4340 steel's A, E and nu: R_t = 2/3 Y_t (1 + ln(E_t / (3 (1 - nu_t) Y_t)))
(Tate 1986 relates R_t to such a cavity pressure). The target is semi-
infinite: the model says nothing about the back face of a 49.5 mm plate.

Prints nose and tail positions (z, with the target's front face at
z = 49.5 mm as in prm/paper_example_3_rod.prm) every microsecond to 70 us,
or writes them as CSV with --csv FILE.
"""
import math
import sys

rho_p, rho_t = 17600.0, 7830.0
Y_p = 1506e6
Y_t, E_t, nu_t = 792e6, 200e9, 0.29
R_t = 2.0 / 3.0 * Y_t * (1 + math.log(E_t / (3 * (1 - nu_t) * Y_t)))
v0, L0, front = 1700.0, 0.05, 49.5e-3


def nose_speed(v):
    """u from the pressure balance (rho_p != rho_t: a quadratic)."""
    a = rho_p - rho_t
    b = -2 * rho_p * v
    c = rho_p * v * v + 2 * (Y_p - R_t)
    if v * v * rho_p / 2 + Y_p <= R_t:  # the rod cannot penetrate
        return 0.0
    disc = b * b - 4 * a * c
    return (-b - math.sqrt(disc)) / (2 * a)


def integrate(end=70e-6, dt=1e-9):
    t, v, L, P = 0.0, v0, L0, 0.0
    rows = [(t, front - P, front - P + L, v, nose_speed(v))]
    n_out = 1
    while t < end - 1e-15:
        u = nose_speed(v) if L > 0 else 0.0
        if L > 0:
            dv = -Y_p / (rho_p * L)
            if v <= u:  # rigid-body penetration phase is not modelled
                dv = 0.0
            v += dt * dv
            L = max(0.0, L - dt * (v - u))
            P += dt * u
        t += dt
        if t >= n_out * 1e-6 - 1e-12:
            rows.append((t, front - P, front - P + L, v, u))
            n_out += 1
    return rows


if __name__ == "__main__":
    rows = integrate()
    out = sys.stdout
    if len(sys.argv) == 3 and sys.argv[1] == "--csv":
        out = open(sys.argv[2], "w")
    print(f"# R_t = {R_t / 1e9:.3f} GPa, Y_p = {Y_p / 1e9:.3f} GPa",
          file=out)
    print("time_us,nose_mm,tail_mm,tail_speed,nose_speed", file=out)
    for t, nose, tail, v, u in rows:
        print(f"{t * 1e6:.1f},{nose * 1e3:.4f},{tail * 1e3:.4f},{v:.2f},"
              f"{u:.2f}", file=out)
