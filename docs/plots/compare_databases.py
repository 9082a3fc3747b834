#!/usr/bin/env python3
"""Compares two deckwake databases' configurations (mean tables and PSD tables) in the ship frame S,
as docs/cfd_cases.md reports them: profiles above the deck centre (seed 000 point A), the flow along
the centre line at the lowest plane (reverse flow and reattachment behind the hangar), the flow
across the deck at point A (the lateral inflow; an oblique wind's side flow), turbulence
intensities above point A and near the deck, and the PSD peak with its Strouhal numbers. Writes an SVG of the profiles
(u, v and w above the deck centre).

    docs/plots/compare_databases.py DB_A CONFIG_A DB_B CONFIG_B [--svg OUT.svg]

Standard library only (the development machines have no numpy)."""
import csv, json, math, os, sys


def load(db, config):
    ship = json.load(open(os.path.join(db, "ship.json")))
    ax = ship["data_axes"]
    spec = [ax["x"], ax["y"], ax["z"]]
    origin = ax["origin_in_S_m"]
    c = next(c for c in ship["configurations"] if c["name"] == config)

    def to_s(v, point):  # data-axes vector (or point) to S
        out = [0.0, 0.0, 0.0]
        for i, s in enumerate(spec):
            j = "xyz".index(s[1])
            sign = -1.0 if s[0] == "-" else 1.0
            out[j] = sign * v[i] + (origin[j] if point else 0.0)
        return tuple(round(x, 6) + 0.0 for x in out)

    mean = {}
    for r in csv.DictReader(l for l in open(os.path.join(db, c["mean_csv"])) if not l.startswith("#")):
        p = to_s([float(r["x_m"]), float(r["y_m"]), float(r["z_m"])], True)
        mean[p] = to_s([float(r["Um"]), float(r["Vm"]), float(r["Wm"])], False)
    psd = {}
    for r in csv.DictReader(l for l in open(os.path.join(db, c["psd_csv"])) if not l.startswith("#")):
        p = to_s([float(r["x_m"]), float(r["y_m"]), float(r["z_m"])], True)
        # component densities are per axis: map their axes to S (signs do not matter for a density)
        comps = [float(r["pu_per_hz"]), float(r["pv_per_hz"]), float(r["pw_per_hz"])]
        s_comps = [0.0, 0.0, 0.0]
        for i, s in enumerate(spec):
            s_comps["xyz".index(s[1])] = comps[i]
        psd.setdefault(p, []).append((float(r["f_hz"]), s_comps))
    return ship, c, mean, psd


def sigma(rows):  # sqrt of the trapezoid integral of each component
    out = []
    for k in range(3):
        total = 0.0
        for (f0, a), (f1, b) in zip(rows, rows[1:]):
            total += 0.5 * (a[k] + b[k]) * (f1 - f0)
        out.append(math.sqrt(total))
    return out


def report(name, ship, c, mean, psd):
    g = ship["geometry"]
    H, face = g["hangar_height_m"], g["hangar_face_x_m"]
    xs = sorted({p[0] for p in mean})
    ys = sorted({p[1] for p in mean})
    zs = sorted({p[2] for p in mean}, reverse=True)  # z_S down: from the lowest plane up
    print(f"== {name}: {ship['name']}, configuration {c['name']} ({c['wind_kt']} kt, beta {c['beta_deg']} deg)")
    a = min(xs, key=abs)
    print(f"  point A (x_S = {a:g}, y = 0): height above deck, u/V aft, v/V, w/V up")
    for z in zs:
        u = mean[(a, 0.0, z)]
        print(f"    {-z:5.1f} m  {-u[0]:+.3f}  {u[1]:+.3f}  {-u[2]:+.3f}")
    low = zs[0]
    print(f"  centre line at {-low:g} m above the deck: x_S, distance aft of the hangar face in H, u/V aft, w/V up")
    reattach = None
    previous = None
    for x in sorted(xs, reverse=True):
        u = mean[(x, 0.0, low)]
        d = (face - x) / H
        print(f"    {x:6.1f}  {d:4.2f} H  {-u[0]:+.3f}  {-u[2]:+.3f}")
        if previous is not None and previous[1] < 0 <= -u[0]:
            x0, u0 = previous
            reattach = (face - (x0 + (x - x0) * (0 - u0) / (-u[0] - u0))) / H
        previous = (x, -u[0])
    print(f"  reattachment at the lowest plane: {'%.2f H aft of the hangar face' % reattach if reattach else 'none in the grid'}")
    across = min(zs, key=lambda z: abs(z + 4.4))  # the plane nearest 4.4 m above the deck
    print(f"  across the deck at point A, {-across:g} m above it: y_S (+ starboard), u/V aft, v/V starboard, w/V up")
    for y in ys:
        u = mean[(a, y, across)]
        print(f"    {y:6.1f}  {-u[0]:+.3f}  {u[1]:+.3f}  {-u[2]:+.3f}")
    minimum = min((-mean[p][0], p) for p in mean if p[1] == 0.0)
    print(f"  most reverse flow on the centre line: u/V = {minimum[0]:+.3f} at x_S {minimum[1][0]:g}, {-minimum[1][2]:g} m above the deck")
    print(f"  sigma/V at point A: height above deck, u, v, w")
    for z in zs:
        su, sv, sw = sigma(psd[(a, 0.0, z)])
        print(f"    {-z:5.1f} m  {su:.3f}  {sv:.3f}  {sw:.3f}")
    near = [p for p in psd if -p[2] <= 5.0 and abs(p[1]) <= 4.5 and face - 3 * H <= p[0] <= face]
    s = [sigma(psd[p]) for p in near]
    for k, comp in enumerate("uvw"):
        vals = sorted(v[k] for v in s)
        print(f"  sigma_{comp}/V within 5 m of the deck, 3 H aft of the face: {vals[0]:.3f}..{vals[-1]:.3f} (median {vals[len(vals)//2]:.3f})")
    rows = psd[(a, 0.0, low)]
    peak = max(rows, key=lambda r: r[0] * r[1][2])  # f S(f): where the energy per log-frequency peaks
    v = c["wind_kt"] * 1852 / 3600
    print(f"  w PSD at point A, {-low:g} m: f S(f) peaks at {peak[0]:.3g} Hz: Strouhal {peak[0] * H / v:.3f} on the hangar height, "
          f"{peak[0] * g['beam_m'] / v:.3f} on the beam")
    return [(-z, -mean[(a, 0.0, z)][0], mean[(a, 0.0, z)][1], -mean[(a, 0.0, z)][2]) for z in zs]


def svg(profiles, labels, out):
    W, Hh, m = 800, 380, 50
    colours = ["#1f6fb4", "#d1495b"]
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{Hh}" font-family="sans-serif" font-size="12">',
             f'<rect width="{W}" height="{Hh}" fill="white"/>']
    panels = [("u/V (aft)", 1, -0.4, 1.2), ("v/V (starboard)", 2, -0.3, 0.6), ("w/V (up)", 3, -0.3, 0.3)]
    pw = (W - (len(panels) + 1) * m) / len(panels)
    zmax = max(r[0] for p in profiles for r in p) * 1.05
    for k, (title, col, lo, hi) in enumerate(panels):
        x0 = m + k * (pw + m)
        X = lambda v: x0 + (v - lo) / (hi - lo) * pw
        Y = lambda z: Hh - m - z / zmax * (Hh - 2 * m)
        parts.append(f'<rect x="{x0}" y="{m}" width="{pw}" height="{Hh - 2 * m}" fill="none" stroke="#888"/>')
        parts.append(f'<line x1="{X(0)}" y1="{m}" x2="{X(0)}" y2="{Hh - m}" stroke="#ccc"/>')
        parts.append(f'<text x="{x0 + pw / 2}" y="{m - 8}" text-anchor="middle">{title}</text>')
        for t in [lo, 0, hi]:
            parts.append(f'<text x="{X(t)}" y="{Hh - m + 16}" text-anchor="middle">{t:g}</text>')
        for z in range(0, int(zmax) + 1, 4):
            parts.append(f'<text x="{x0 - 6}" y="{Y(z) + 4}" text-anchor="end">{z}</text>')
        for p, colour in zip(profiles, colours):
            pts = " ".join(f"{X(r[col]):.1f},{Y(r[0]):.1f}" for r in p)
            parts.append(f'<polyline points="{pts}" fill="none" stroke="{colour}" stroke-width="2"/>')
    parts.append(f'<text x="{W / 2}" y="18" text-anchor="middle">mean wind over the deck centre (point A), in S, over the relative wind V</text>')
    parts.append(f'<text transform="translate(14 {Hh / 2}) rotate(-90)" text-anchor="middle">height above the deck [m]</text>')
    for i, (label, colour) in enumerate(zip(labels, colours)):
        parts.append(f'<text x="{m + i * (W / 2 - m / 2)}" y="{Hh - 10}" fill="{colour}">{label}</text>')
    parts.append("</svg>")
    open(out, "w").write("\n".join(parts) + "\n")


if __name__ == "__main__":
    args = sys.argv[1:]
    out = None
    if "--svg" in args:
        i = args.index("--svg")
        out = args[i + 1]
        del args[i:i + 2]
    if len(args) != 4:
        sys.exit(__doc__)
    profiles = []
    for db, config in ((args[0], args[1]), (args[2], args[3])):
        profiles.append(report(db, *load(db, config)))
    if out:
        svg(profiles, [f"{args[0].rstrip('/').split('/')[-1]} {args[1]}", f"{args[2].rstrip('/').split('/')[-1]} {args[3]}"], out)
