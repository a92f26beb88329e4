#!/usr/bin/env python3
"""Writes the NBDL -15 Gx T1 input histories for hsm <forcing shape="user" file=...> tables.

Usage: python3 make_inputs.py [NBDL_FOLDER] [OUTPUT_FOLDER]
  NBDL_FOLDER   default /work/shared/validation/nbdl_frontal_15g (or $HSM_NBDL_DIR)
  OUTPUT_FOLDER default: the folder of this script

Reads NBDL15gFrontal_T1_XAccel.csv, _T1_ZAccel.csv and _T1_YrotDisp.csv and writes, for the
mean of the 7 runs ('mean') and for each run ('run1635' ...), two-column CSV files (t in s,
value in SI, model frame x forward, y right, z down; docs/nbdl-inputs.md gives every choice):

  t1_ax_<run>.csv    T1 x acceleration, m/s^2     = +9.80665 * NBDL x (g)   (x forward in both)
  t1_az_<run>.csv    T1 z acceleration, m/s^2     = -9.80665 * NBDL z (g)   (NBDL z is up)
  t1_ry_<run>.csv    T1 rotation about model +y, rad = -NBDL y rotation (deg, flexion +) * pi/180
                     (a positive rotation about the model's +y axis is extension)

and, for the run report's <corridor> elements, the volunteers' pointwise mean +- 1 SD of the head
responses in the model's channel conventions (columns t_s, mean, sd):

  corridor_head_ax.csv     Head.acceleration.x, m/s^2          = +9.80665 * NBDL head CG x (g)
  corridor_head_az.csv     Head.acceleration.z, m/s^2          = -9.80665 * NBDL head CG z (g)
  corridor_head_alpha.csv  Head.angular_acceleration.y, rad/s^2 = -NBDL y angular acceleration
  corridor_head_pitch.csv  Head.orientation.pitch change, deg   = -NBDL y rotation (flexion +)
                           (a change from the start: the scenarios say baseline="start")

Values are as stored (unfiltered); the scenarios filter them with the forcing's cfc attribute.
Time zero is the stored one (the pulse starts near 52 ms). Prints the integral of each x
acceleration (the README states about -17 m/s per run). Python 3 standard library only.
"""
import csv
import math
import os
import sys

G = 9.80665  # m/s^2 per g (the standard gravity the NBDL g units refer to)

HEADER = """# NBDL -15 Gx frontal sled, 7 human volunteers (runs 1635 1636 1637 1638 1639 1641 1644): {what}.
# Source: Ewing CL, Thomas DJ (1972) Human Head and Neck Response to Impact Acceleration, NAMRL Monograph 21,
#   Naval Aerospace Medical Research Laboratory; NHTSA Biomechanics Test Database. US-Government test data.
# Digitised copy: Hartlen DC, Cronin DS (2022) ARCGen, Front. Bioeng. Biotechnol. 10:843148,
#   doi:10.3389/fbioe.2022.843148 (repository IMMC-UWaterloo/ARCGen, 'TestCases/NBDL 15g Frontal'; code GPL-3.0,
#   the data are US-Government test data), as stored in shared/validation/nbdl_frontal_15g/{src}.
# Converted by examples/scenarios/nbdl/make_inputs.py: {conv}
# Time as stored (not re-aligned; the pulse starts near 0.052 s). Unfiltered: filter with <forcing cfc="...">.
# Model frame: x forward, y right, z down. Columns: t (s), value ({unit}).
"""

CHANNELS = [
    # (output prefix, source file, factor to SI model frame, unit, what, conversion text)
    ("t1_ax", "NBDL15gFrontal_T1_XAccel.csv", G, "m/s^2", "T1 x linear acceleration (lab axes, absolute)",
     "value = 9.80665 * NBDL x acceleration (g); x forward in both frames"),
    ("t1_az", "NBDL15gFrontal_T1_ZAccel.csv", -G, "m/s^2", "T1 z linear acceleration (lab axes, absolute)",
     "value = -9.80665 * NBDL z acceleration (g); NBDL z is up, the model's z is down"),
    ("t1_ry", "NBDL15gFrontal_T1_YrotDisp.csv", -math.pi / 180, "rad", "T1 rotation about y",
     "value = -pi/180 * NBDL y rotation (deg, flexion +); about the model's +y (right) a positive angle is extension"),
]


CORRIDOR_HEADER = """# NBDL -15 Gx frontal sled, 7 human volunteers (runs 1635 1636 1637 1638 1639 1641 1644): {what},
#   pointwise mean and sample SD of the 7 runs (unfiltered, as stored).
# Source: Ewing CL, Thomas DJ (1972) Human Head and Neck Response to Impact Acceleration, NAMRL Monograph 21,
#   Naval Aerospace Medical Research Laboratory; NHTSA Biomechanics Test Database. US-Government test data.
# Digitised copy: Hartlen DC, Cronin DS (2022) ARCGen, Front. Bioeng. Biotechnol. 10:843148,
#   doi:10.3389/fbioe.2022.843148, as stored in shared/validation/nbdl_frontal_15g/{src} (mean_all7, sd_all7).
# Converted by examples/scenarios/nbdl/make_inputs.py: {conv}
# For <corridor element="Head" quantity="{quantity}" file="..."/>. Columns: t (s), mean and sd ({unit}).
"""

CORRIDORS = [
    # (output name, source file, factor, unit, channel quantity, what, conversion text)
    ("corridor_head_ax", "NBDL15gFrontal_Head_XAccel.csv", G, "m/s^2", "acceleration.x", "head CG x acceleration",
     "mean = 9.80665 * NBDL mean (g), sd = 9.80665 * NBDL sd; x forward in both frames"),
    ("corridor_head_az", "NBDL15gFrontal_Head_ZAccel.csv", -G, "m/s^2", "acceleration.z", "head CG z acceleration",
     "mean = -9.80665 * NBDL mean (g), sd = 9.80665 * NBDL sd; NBDL z is up, the model's z is down"),
    ("corridor_head_alpha", "NBDL15gFrontal_Head_YrotAccel.csv", -1.0, "rad/s^2", "angular_acceleration.y",
     "head angular acceleration about y",
     "mean = -NBDL mean (rad/s^2, flexion +), sd = NBDL sd; about the model's +y a positive angle is extension"),
    ("corridor_head_pitch", "NBDL15gFrontal_Head_YrotDisp.csv", -1.0, "deg", "orientation.pitch",
     "head rotation about y, as a change of the model's pitch from the start",
     "mean = -NBDL mean (deg, flexion +), sd = NBDL sd; the model's pitch is about +y (extension +)"),
]


def write_corridor(path, header_text, times_ms, mean, sd):
    with open(path, "w", newline="") as f:
        f.write(header_text)
        f.write("t_s,mean,sd\n")
        for t, m, s in zip(times_ms, mean, sd):
            f.write("%.4f,%.9g,%.9g\n" % (t * 1e-3, m + 0.0, s + 0.0))


RUN_OUT_MS = 10.0    # angular velocity ramped to zero over this time after the last sample
HOLD_END_MS = 400.0  # then the angle is held up to here

RUN_OUT_NOTE = """# Rows after t = {t_end:.4f} s are NOT data: a run-out added so that the angle comes to rest (no velocity
#   jump where the table ends, so <forcing extrapolation="hold"> has no delta function in the angular
#   acceleration and the CFC filter has no end transient inside the data): the last angular velocity (slope of
#   the last 5 samples) ramps linearly to 0 over 10 ms, then the angle is constant to 0.4 s.
"""


def with_run_out(times_ms, values):
    """times and values continued past the data by RUN_OUT_NOTE's run-out."""
    dt = times_ms[-1] - times_ms[-2]
    omega = (values[-1] - values[-5]) / (4 * dt)  # per ms
    t_out, v_out = list(times_ms), list(values)
    k = 1
    while times_ms[-1] + k * dt <= HOLD_END_MS + 1e-9:
        tau = min(k * dt, RUN_OUT_MS)
        t_out.append(times_ms[-1] + k * dt)
        v_out.append(values[-1] + omega * (tau - tau * tau / (2 * RUN_OUT_MS)))
        k += 1
    return t_out, v_out


def read_channel(path):
    """(header, rows): the CSV's column names and float rows, '#' lines skipped."""
    with open(path, newline="") as f:
        lines = [l for l in f if l.strip() and not l.startswith("#")]
    rows = list(csv.reader(lines))
    header = rows[0]
    data = []
    for n, r in enumerate(rows[1:], start=2):
        try:
            data.append([float(x) for x in r])
        except ValueError as e:
            sys.exit("%s: data row %d: %s" % (path, n, e))
    return header, data


def write_table(path, header_text, times_ms, values):
    with open(path, "w", newline="") as f:
        f.write(header_text)
        f.write("t_s,value\n")
        for t, v in zip(times_ms, values):
            f.write("%.4f,%.9g\n" % (t * 1e-3, v + 0.0))  # + 0.0: no "-0"


def trapezoid(times_ms, values):
    return sum(0.5 * (values[i] + values[i + 1]) * (times_ms[i + 1] - times_ms[i]) * 1e-3
               for i in range(len(values) - 1))


def main():
    src = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("HSM_NBDL_DIR", "/work/shared/validation/nbdl_frontal_15g")
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.dirname(os.path.abspath(__file__))
    os.makedirs(out, exist_ok=True)
    for prefix, fname, factor, unit, what, conv in CHANNELS:
        header, data = read_channel(os.path.join(src, fname))
        if header[0] != "time_ms":
            sys.exit("%s: first column is '%s', expected time_ms" % (fname, header[0]))
        times = [r[0] for r in data]
        for c, name in enumerate(header):
            if name == "mean_all7":
                run = "mean"
                label = what + ", pointwise mean of the 7 runs"
            elif name.startswith("run_"):
                run = "run" + name[4:]
                label = what + ", run " + name[4:]
            else:
                continue
            values = [factor * r[c] for r in data]
            header_text = HEADER.format(what=label, src=fname, conv=conv, unit=unit)
            t_out, v_out = times, values
            if prefix == "t1_ry":
                t_out, v_out = with_run_out(times, values)
                header_text += RUN_OUT_NOTE.format(t_end=times[-1] * 1e-3)
            write_table(os.path.join(out, "%s_%s.csv" % (prefix, run)), header_text, t_out, v_out)
            if prefix in ("t1_ax", "t1_az"):
                print("%s_%s: integral %.3f m/s over %.1f .. %.1f ms" % (prefix, run, trapezoid(times, values),
                                                                         times[0], times[-1]))
            else:
                print("%s_%s: peak %.2f deg extension-positive (%.2f deg flexion)" % (
                    prefix, run, max(values, key=abs) * 180 / math.pi, -max(values, key=abs) * 180 / math.pi))
    for name, fname, factor, unit, quantity, what, conv in CORRIDORS:
        header, data = read_channel(os.path.join(src, fname))
        if header[0] != "time_ms" or "mean_all7" not in header or "sd_all7" not in header:
            sys.exit("%s: expected the columns time_ms, mean_all7 and sd_all7" % fname)
        im, isd = header.index("mean_all7"), header.index("sd_all7")
        write_corridor(os.path.join(out, name + ".csv"),
                       CORRIDOR_HEADER.format(what=what, src=fname, conv=conv, quantity=quantity, unit=unit),
                       [r[0] for r in data], [factor * r[im] for r in data], [abs(factor) * r[isd] for r in data])
        print("%s: %d rows" % (name, len(data)))


if __name__ == "__main__":
    main()
