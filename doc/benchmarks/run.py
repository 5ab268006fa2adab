#!/usr/bin/env python3
"""Run the load and boundary benchmarks of prm/benchmarks/ and print the
table of doc/benchmarks.md: case, reference (the closed form the case is
made for, with its value), dcmpm's value, and the error.

    doc/benchmarks/run.py DCMPM [WORK_DIR]

DCMPM is the dcmpm executable (a Release build: the largest case, CB-Geo's
plate with a hole at its own resolution, is 40 000 particles for 4300
steps); the runs write into WORK_DIR (default: a temporary directory).
Everything is read from the runs' history.csv and particle tables with
python/dcmpm (the results reader); the tests in tests/loads/ check the
same quantities at smaller resolutions.
"""
import math
import os
import subprocess
import sys
import tempfile
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import dcmpm as mpm_results  # noqa: E402  (python/dcmpm: the results reader)

HERE = os.path.dirname(os.path.abspath(__file__))
BENCHMARKS = os.path.join(HERE, "..", "..", "prm", "benchmarks")


def run(dcmpm, work, name, prm, settings=(), interval=None):
    """Run prm/benchmarks/PRM with SETTINGS into WORK/NAME; return the
    output directory."""
    directory = os.path.join(work, name)
    command = [dcmpm, os.path.join(BENCHMARKS, prm),
               "--set", "Output/Directory=" + directory,
               "--set", "Output/Write particles=false",
               "--set", "Output/Write grid=false",
               "--set", "Output/Write particle table=true",
               "--set", "Output/Progress=false"]
    if interval is not None:
        command += ["--set", "Output/Output interval=%g" % interval]
    for s in settings:
        command += ["--set", s]
    result = subprocess.run(command, capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit("%s failed:\n%s" % (name, result.stderr))
    return directory


def tables(directory):
    """The particle tables of a run, in time order, each a list of rows."""
    results = mpm_results.Results(directory)
    return [mpm_results.read_table(paths).rows() for _, paths in results.table_files()]


def history(directory):
    return mpm_results.Results(directory).history.rows()


def start_positions(table, keys=("x", "y")):
    return {r["id"]: tuple(r.get(k, 0.0) for k in keys) for r in table}


lines = []


def row(case, reference, value, error):
    lines.append("| %s | %s | %s | %s |" % (case, reference, value, error))


def pct(x):
    return "%+.2f %%" % (100 * x)


def uniaxial(dcmpm, work):
    t = tables(run(dcmpm, work, "stress", "uniaxial_stress_2d.prm"))[-1]
    s = sum(r["stress_yy"] for r in t) / len(t)
    row("`2d/uniaxial_stress`: the top of one cell driven at v = 0.01 m/s",
        "sigma_yy = -E v t / H = -1 Pa at 0.1 s", "%.12f Pa" % s,
        "%.1e" % abs(s + 1))
    for prm, label, column in (
            ("uniaxial_traction_2d.prm",
             "`2d/uniaxial_traction`, particle traction", "bar"),
            ("uniaxial_traction_boundary_2d.prm",
             "`2d/uniaxial_traction`, nodal forces (face load)", "all")):
        ts = [t for t in tables(run(dcmpm, work, prm, prm, interval=0.01))
              if t[0]["time"] >= 0.5]
        # The time average over the full load, per particle.
        mean = {}
        for t in ts:
            for r in t:
                mean.setdefault(r["id"], [r["x"], 0.0])[1] += \
                    r["stress_xx"] / len(ts)
        inner = [s for x, s in mean.values()
                 if column == "all" or x < 0.2]
        value = sum(inner) / len(inner)
        row(label + ": T = 1 Pa, mean over 0.5 s of full load",
            "sigma_xx = T = 1 Pa" + (" (x < 0.2)" if column == "bar" else ""),
            "%.5f Pa" % value, pct(value - 1))
        if column == "bar":
            last = [s for x, s in mean.values() if x > 0.2]
            value = sum(last) / len(last)
            row(label + ", the loaded cell",
                "3/4 T (its outer node takes S_i = 3/4 of the load)",
                "%.5f Pa" % value, pct(value / 0.75 - 1))


def absorbing(dcmpm, work):
    for prm, dim, T, M, w, fixed in (
            ("absorbing_bar_1d.prm", 1, 1.0, 1e6, 1.0,
             "Boundary conditions/Velocity conditions=0: fixed"),
            ("absorbing_column_2d.prm", 2, -1.0, 1.2e6, 0.04,
             "Boundary conditions/Velocity conditions=0: slip, 1: slip, "
             "2: fixed")):
        c = math.sqrt(M / 1000)
        axis = "x" if dim == 1 else "y"
        for end, settings in (("absorbing", ()),
                              ("fixed", ("Absorbing boundary/Enabled=false",
                                         fixed))):
            d = run(dcmpm, work, prm + end, prm, settings)
            t = tables(d)[-1]
            h = history(d)[-1]
            near = [r for r in t if r[axis] < 0.5]
            sigma = sum(r["stress_" + 2 * axis] for r in near) / len(near)
            v = sum(r["velocity_" + axis] for r in near) / len(near)
            e = T * T * w / M
            arrived = T * T * (c * h["time"] - 1) * w / M
            reflected = (h["kinetic_energy"] + h["strain_energy"] - e) / arrived
            case = "%s (%dD), %s end, at 1.5 L / c" % (prm, dim, end)
            if end == "absorbing":
                row(case, "sigma = T = %g Pa behind the front" % T,
                    "%.4f Pa" % sigma, pct(sigma / T - 1))
                row(case, "v = T / (rho c) = %.4e m/s" % (T / (1000 * c)),
                    "%.4e m/s" % v, pct(v * 1000 * c / T - 1))
                row(case, "energy reflected: 0 of what arrived",
                    "%.2e of %.3e J" % (reflected, arrived),
                    "%.2e" % reflected)
            else:
                row(case, "sigma = 2 T behind the reflection",
                    "%.4f Pa" % sigma, pct(sigma / (2 * T) - 1))
                row(case, "energy reflected: all of what arrived",
                    "%.4f of it" % reflected, pct(reflected - 1))


def friction(dcmpm, work):
    g, theta = 9.81, math.pi / 6
    for mu in (0.3, 0.7):
        h = history(run(dcmpm, work, "friction%g" % mu,
                        "block_on_frictional_wall_2d.prm",
                        ["Frictional boundary/Friction coefficient=%g" % mu]))
        pts = [(r["time"], r["momentum_x"] / r["mass"]) for r in h]
        if mu < math.tan(theta):
            fit = [(t, v) for t, v in pts if t >= 0.15]
            n = len(fit)
            st = sum(t for t, _ in fit)
            sv = sum(v for _, v in fit)
            a = (n * sum(t * v for t, v in fit) - st * sv) / \
                (n * sum(t * t for t, _ in fit) - st * st)
            exact = g * (math.sin(theta) - mu * math.cos(theta))
            row("`2d/sliding_block`: a block on a frictional wall, 30 degrees,"
                " mu = 0.3", "a = g (sin theta - mu cos theta) = %.4f m/s^2"
                % exact, "%.4f m/s^2" % a, pct(a / exact - 1))
        else:
            largest = max(abs(v) for _, v in pts)
            free = g * math.sin(theta) * pts[-1][0]
            row("`2d/sliding_block`, mu = 0.7 > tan theta",
                "at rest", "largest speed %.2e m/s" % largest,
                "%.2e of free sliding's" % (largest / free))


def column(dcmpm, work):
    rho, g, H, E, cell = 1800, 9.81, 0.1, 1e6, 0.01
    top = rho * g * H * H / (2 * E)
    period = 4 * H / math.sqrt(E / rho)
    for label, settings, interval in (
            ("with local damping, at rest", (), None),
            ("undamped, averaged over 20 periods",
             ("Local damping/Enabled=false",
              "Simulation/End time=%.6f" % (20 * period)), period / 40)):
        ts = tables(run(dcmpm, work, "column" + str(len(settings)),
                        "hydrostatic_column_2d.prm", settings, interval))
        y0 = {r["id"]: r["y"] for r in ts[0]}
        if settings:
            ts = ts[1:]  # the averages over the snapshots after the start
        else:
            ts = ts[-1:]
        settle, stress = {}, {}
        for t in ts:
            for r in t:
                i = r["id"]
                settle[i] = settle.get(i, 0) + (y0[i] - r["y"]) / len(ts)
                stress[i] = stress.get(i, 0) + r["stress_yy"] / len(ts)
        u_error = max(abs(settle[i] - rho * g * (H * y - y * y / 2) / E)
                      for i, y in y0.items()) / top
        s_error = max(abs(stress[i] + rho * g *
                          (H - (math.floor(y / cell) + 0.5) * cell))
                      for i, y in y0.items()) / (rho * g * H)
        case = "`2d/hydrostatic_column`, " + label
        row(case, "settlement rho g (H y - y^2/2) / E, top %.3e m" % top,
            "top %.4e m" % max(settle.values()),
            "%.2e of the top's (largest)" % u_error)
        row(case, "sigma_yy = -rho g (H - y) at the cell centres",
            "", "%.2e of rho g H (largest)" % s_error)


def lame(r, p, E, nu, a=0.1, b=0.2):
    A = p * a * a / (b * b - a * a)
    B = A * b * b
    return (1 + nu) / E * ((1 - 2 * nu) * A * r + B / r), A + B / (r * r)


def cylinder(dcmpm, work):
    ts = tables(run(dcmpm, work, "ring", "thick_walled_cylinder_2d.prm"))
    x0 = start_positions(ts[0])
    u_error = h_error = 0
    for r in ts[-1]:
        X, Y = x0[r["id"]]
        R, th = math.hypot(X, Y), math.atan2(Y, X)
        c, s = math.cos(th), math.sin(th)
        u = (r["x"] - X) * c + (r["y"] - Y) * s
        hoop = (r["stress_xx"] * s * s + r["stress_yy"] * c * c
                - 2 * r["stress_xy"] * s * c)
        ue, he = lame(R, 1e4, 1e8, 0)
        u_error = max(u_error, abs(u / ue - 1))
        h_error = max(h_error, abs(hoop / he - 1))
    case = "thick-walled cylinder, plane strain ring, p = 10 kPa"
    row(case, "Lame: u_r(r)", "", "%.2e (largest)" % u_error)
    row(case, "Lame: sigma_tt(r), %.0f Pa at r = a" % lame(0.1, 1e4, 1e8, 0)[1],
        "", "%.2e (largest)" % h_error)

    ts = tables(run(dcmpm, work, "axisymmetric",
                    "thick_walled_cylinder_hill.prm",
                    ("Body 0/Material=linear elastic",
                     "Boundary traction/Pressure=72076 * min(t / 0.005, 1)",
                     "Simulation/End time=0.02",
                     "Local damping/Damping coefficient=0.5")))
    x0 = start_positions(ts[0], ("x",))
    u_error = max(abs((r["x"] - x0[r["id"]][0]) /
                      lame(x0[r["id"]][0], 72076, 1e8, 0.3)[0] - 1)
                  for r in ts[-1])
    h_error = max(abs(r["hoop_stress"] /
                      lame(x0[r["id"]][0], 72076, 1e8, 0.3)[1] - 1)
                  for r in ts[-1])
    case = "thick-walled cylinder, axisymmetric, nu = 0.3, p = 72 kPa"
    row(case, "Lame: u_r(r)", "", "%.2e (largest)" % u_error)
    row(case, "Lame: sigma_tt(r)", "", "%.2e (largest)" % h_error)

    ts = tables(run(dcmpm, work, "hill", "thick_walled_cylinder_hill.prm"))
    x0 = start_positions(ts[0], ("x",))
    plastic = max([x0[r["id"]][0] for r in ts[-1] if r["plastic_strain"] > 0])
    elastic = min([x0[r["id"]][0] for r in ts[-1]
                   if r["plastic_strain"] == 0])
    c = (plastic + elastic) / 2
    k, p, a, b = 1e5 / math.sqrt(3), 72076, 0.1, 0.2
    lo, hi = a, b
    for _ in range(60):
        m = (lo + hi) / 2
        if k * (2 * math.log(m / a) + 1 - m * m / (b * b)) > p:
            hi = m
        else:
            lo = m
    row("Hill's cylinder, J2, nu = 0.3, p = 72.076 kPa",
        "plastic radius c = %.4f m" % lo, "%.4f m" % c, pct(c / lo - 1))


def plate(dcmpm, work):
    for nx, ny, ppc, surface in ((32, 20, 2, 3.95), (64, 40, 2, 3.97),
                                 (64, 40, 4, 3.99)):
        t = tables(run(dcmpm, work, "plate%d_%d" % (nx, ppc),
                       "plate_with_hole_2d.prm",
                       ("Mesh/Subdivisions=%d, %d" % (nx, ny),
                        "Body 0/Particles per cell per direction=%d" % ppc,
                        "Particle traction/Surface=x > %g" % surface)))[-1]
        h = 4.0 / nx
        peak = max(r["stress_xx"] for r in t if r["x"] < h)
        side = min(r["stress_yy"] for r in t if r["y"] < h)
        far = [r["stress_xx"] for r in t if 3 < r["x"] < 3.9]
        case = ("`2d/plate_with_hole`, cells of %g m, %d x %d particles per "
                "cell" % (h, ppc, ppc))
        row(case, "far field sigma_xx = T = 1 Pa",
            "%.5f Pa" % (sum(far) / len(far)), pct(sum(far) / len(far) - 1))
        row(case, "sigma_xx at the top of the hole: 3 T (Kirsch), 3.14 T "
            "(Howland, d / W = 0.2)", "%.3f Pa" % peak,
            "%s of Kirsch, %s of Howland" % (pct(peak / 3 - 1),
                                             pct(peak / 3.14 - 1)))
        row(case, "sigma_yy at the side of the hole: -T (Kirsch)",
            "%.3f Pa" % side, pct(-side - 1))
    for around, out in ((24, 16), (48, 32)):
        mesh = os.path.join(work, "plate_%d.msh" % around)
        subprocess.run([sys.executable,
                        os.path.join(BENCHMARKS, "plate_with_hole_mesh.py"),
                        mesh, str(around), str(out)], check=True)
        t = tables(run(dcmpm, work, "plate_gmsh%d" % around,
                       "plate_with_hole_gmsh_2d.prm",
                       ("Mesh/Gmsh file=" + mesh,)))[-1]
        band = 0.75 * 0.5 * (math.pi / 2) / around
        peak = max(r["stress_xx"] for r in t if r["x"] < band)
        side = min(r["stress_yy"] for r in t if r["y"] < band)
        far = [r["stress_xx"] for r in t if 3 < r["x"] < 3.9]
        case = ("`2d/plate_with_hole`, body-fitted Gmsh mesh, %d cells "
                "around the quarter hole, 2 x 2 particles per cell" % around)
        row(case, "far field sigma_xx = T = 1 Pa",
            "%.5f Pa" % (sum(far) / len(far)), pct(sum(far) / len(far) - 1))
        row(case, "sigma_xx at the top of the hole: 3 T (Kirsch), 3.14 T "
            "(Howland, d / W = 0.2)", "%.3f Pa" % peak,
            "%s of Kirsch, %s of Howland" % (pct(peak / 3 - 1),
                                             pct(peak / 3.14 - 1)))
        row(case, "sigma_yy at the side of the hole: -T (Kirsch)",
            "%.3f Pa" % side, pct(-side - 1))


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    dcmpm = os.path.abspath(sys.argv[1])
    work = sys.argv[2] if len(sys.argv) > 2 else tempfile.mkdtemp()
    os.makedirs(work, exist_ok=True)
    for case in (uniaxial, absorbing, friction, column, cylinder, plate):
        case(dcmpm, work)
        print("ran %s" % case.__name__, file=sys.stderr)
    print("| case | reference | dcmpm | error |")
    print("|---|---|---|---|")
    print("\n".join(lines))


main()
