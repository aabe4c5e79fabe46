#!/usr/bin/env python3
"""Writes the bundled sample dive: a navigation stream (5 Hz) and a magnetometer stream (10 Hz)
in the docs/spec.md §1 layout, so that the two-file path of the reader is what the demo runs.

A small AUV off Toulon dives, flies four 300 m survey lines and one tie line at 30 m depth and
surfaces. The magnetometer sees a constant Earth field (close to IGRF-14 there in 2024: north
23,600 nT, east 1,150 nT, down 39,800 nT) rotated into the vehicle frame, distorted by a
hard-iron offset and a sensitivity/non-orthogonality error, plus white noise. It is an interim
demo until `auvmag simulate` writes full surveys with known truth. Deterministic: python3
make_sample.py reproduces the committed files byte for byte.
"""
import math
import random

LAT0, LON0 = 43.05, 5.95
T0 = 1714554000.0  # 2024-05-01T09:00:00Z
SPEED = 1.5  # m/s
FIELD_NED = (23600.0, 1150.0, 39800.0)
HARD_IRON = (-310.0, 145.0, 220.0)
SENS = (1.012, 0.991, 1.004)
NONORTH_DEG = (0.6, -0.4, 0.3)
M_PER_DEG_LAT = 111132.0
M_PER_DEG_LON = 111320.0 * math.cos(math.radians(LAT0))


def waypoints():
    pts = [(-120.0, 0.0)]
    for i in range(4):
        y = 40.0 * i
        pts += [(0.0, y), (300.0, y)] if i % 2 == 0 else [(300.0, y), (0.0, y)]
    pts += [(150.0, 140.0), (150.0, -20.0), (0.0, -20.0)]
    return pts


def track(rate_hz):
    """(t, east_m, north_m, heading_deg, line) along the waypoints at constant speed."""
    pts = waypoints()
    legs = []
    for (x0, y0), (x1, y1) in zip(pts, pts[1:]):
        length = math.hypot(x1 - x0, y1 - y0)
        if length > 0:
            legs.append((x0, y0, x1, y1, length))
    total = sum(leg[4] for leg in legs)
    n = int(total / SPEED * rate_hz)
    out = []
    for k in range(n):
        s = k / rate_hz * SPEED
        for idx, (x0, y0, x1, y1, length) in enumerate(legs):
            if s <= length:
                f = s / length
                hdg = math.degrees(math.atan2(x1 - x0, y1 - y0)) % 360.0
                # Leg 0 is the descent transit, legs 1, 3, 5, 7 the east-west survey lines,
                # leg 9 the north-south tie line; the rest are turns and transits.
                line = {1: "L1", 3: "L2", 5: "L3", 7: "L4", 9: "T1"}.get(idx, "")
                out.append((T0 + k / rate_hz, x0 + f * (x1 - x0), y0 + f * (y1 - y0), hdg, line))
                break
            s -= length
    return out


def depth_at(t, t_end):
    """Descends and ascends at 0.5 m/s to and from 30 m."""
    return max(0.5, min(30.0, (t - T0) * 0.5, (t_end - t) * 0.5))


def rot_ned_to_body(h, p, r):
    ch, sh = math.cos(h), math.sin(h)
    cp, sp = math.cos(p), math.sin(p)
    cr, sr = math.cos(r), math.sin(r)
    return [
        [cp * ch, cp * sh, -sp],
        [sr * sp * ch - cr * sh, sr * sp * sh + cr * ch, sr * cp],
        [cr * sp * ch + sr * sh, cr * sp * sh - sr * ch, cr * cp],
    ]


def main():
    rng = random.Random(20240501)
    u1, u2, u3 = (math.radians(a) for a in NONORTH_DEG)
    p_rows = [
        [1.0, 0.0, 0.0],
        [-math.sin(u1), math.cos(u1), 0.0],
        [math.sin(u2), math.sin(u3), math.sqrt(1 - math.sin(u2) ** 2 - math.sin(u3) ** 2)],
    ]
    with open("nav.csv", "w", newline="\n") as nav:
        nav.write("# auvmag sample dive, navigation stream (5 Hz); see make_sample.py\n")
        nav.write("time,lat,lon,depth,altitude,heading,pitch,roll,line\n")
        nav_track = track(5.0)
        t_end = nav_track[-1][0]
        for t, x, y, hdg, line in nav_track:
            depth = depth_at(t, t_end)
            pitch = 2.0 * math.sin((t - T0) / 7.0)
            roll = 1.5 * math.sin((t - T0) / 5.0)
            nav.write(f"{t:.3f},{LAT0 + y / M_PER_DEG_LAT:.8f},{LON0 + x / M_PER_DEG_LON:.8f},"
                      f"{depth:.2f},{40.0 - depth + 3.0 * math.sin(x / 50.0):.2f},"
                      f"{hdg:.2f},{pitch:.2f},{roll:.2f},{line}\n")
    with open("mag.csv", "w", newline="\n") as mag:
        mag.write("# auvmag sample dive, magnetometer stream (10 Hz); see make_sample.py\n")
        mag.write("time,mag_x,mag_y,mag_z,temp\n")
        for t, _, _, hdg, _ in track(10.0):
            pitch = 2.0 * math.sin((t - T0) / 7.0)
            roll = 1.5 * math.sin((t - T0) / 5.0)
            rot = rot_ned_to_body(math.radians(hdg), math.radians(pitch), math.radians(roll))
            body = [sum(rot[i][j] * FIELD_NED[j] for j in range(3)) for i in range(3)]
            meas = [SENS[i] * sum(p_rows[i][j] * body[j] for j in range(3)) + HARD_IRON[i]
                    + rng.gauss(0.0, 1.5) for i in range(3)]
            stamp = f"{t:.1f}"
            secs = int(round((float(stamp) - T0) * 10)) / 10.0
            iso = f"2024-05-01T{9 + int(secs // 3600):02d}:{int(secs % 3600 // 60):02d}:" \
                  f"{secs % 60:06.3f}Z"
            mag.write(f"{iso},{meas[0]:.2f},{meas[1]:.2f},{meas[2]:.2f},{12.0 + 0.001 * secs:.3f}\n")


if __name__ == "__main__":
    main()
