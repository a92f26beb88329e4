#!/usr/bin/env python3
"""Writes the Head-Cervical Spine Model (HCSM) files from their sources.

    python3 models/tools/build_hcsm.py            # from the repository root

reads  models/sources/hyoid/*.csv            (HYOID 1.2, MIT: bodies, joint centres, muscles)
       models/sources/ligament_fits.csv      (fits of Mattucci's tests, tools/fit_ligaments.py)
       models/sources/hcsm_calibration.csv   (per-level disc constants)
writes models/hcsm-base.xml   bodies, nodes, discs, ligaments, facets, muscle nodes
       models/hcsm.xml        the base + the neck muscles as Apter-Graessley elements (as HSM-PC)
       models/hcsm-hill.xml   the base + the same muscles as Hill-type elements (HYOID's constants)

Every number written carries its source; docs/models.md explains each choice and the frames.
Python 3 standard library only.
"""

import csv
import math
import os
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SRC = os.path.join(ROOT, "models", "sources")
HYOID = "HYOID 1.2 (Mortensen et al. 2018, PLOS ONE 13:e0199912; MIT)"
DOC = "docs/models.md"
BODY_MASS = 78.0         # kg, the subject every slice mass refers to (Pearsall et al. 1996's T1 share)
HEAD_NECK_SHARE = 0.0694  # de Leva 1996, J Biomech 29:1223: head and neck (vertex to cervicale), males

# --- vectors ---------------------------------------------------------------------------------------


def add(*vs):
    return tuple(sum(c) for c in zip(*vs))


def mul(s, v):
    return tuple(s * c for c in v)


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def norm(v):
    return math.sqrt(dot(v, v))


def unit(v):
    n = norm(v)
    return tuple(c / n for c in v)


def model_frame(x, y, z):
    """HYOID/OpenSim (x anterior, y superior, z right) -> model (x forward, y right, z down)."""
    return (x, z, -y)


def fmt(v):
    return " ".join("%.6g" % (c if abs(c) > 1e-12 else 0.0) for c in v)


# --- literature geometry (m), docs/models.md#geometry ------------------------------------------------

GEOM = {
    # Panjabi et al. 1991, Spine 16:861 (C3-C7 endplate depth 15-17 mm); 17.5 mm mean at C6/C7 in the
    # shear tests of shared/reference/c6c7_shear_fsu (39 FSUs).
    "endplate_depth": 0.016,
    # Gilad & Nissan 1986, Spine 11:154: cervical disc heights about 4-6 mm.
    "disc_height": 0.0045,
    # Panjabi et al. 1991: sagittal canal diameter about 14 mm at C3-C7.
    "canal_depth": 0.014,
    # ligament attachments beyond the endplates (ALL, PLL insert a few mm onto the bodies)
    "ll_overlap": 0.002,
    # laminae and spinous processes: LF spans the interlaminar gap, ISL the interspinous gap
    "lf_half_span": 0.005,
    "isl_offset": 0.010,   # ISL line behind the LF line
    "isl_half_span": 0.006,
    # Panjabi et al. 1993, Spine 18:1298: lower cervical facet centres lateral to the canal (about
    # 20-22 mm from the midline) and behind the posterior wall of the body (about 7 mm); area about
    # 0.5-0.6 cm^2. Their orientation is FACET_ORIENTATION's.
    "facet_lateral": 0.021,
    "facet_behind_wall": 0.007,
    "facet_radius": 0.0065,   # circumradius of the equilateral triangle: area 0.55 cm^2
    "facet_gap": 0.0015,      # cartilage + joint space
    # docs/models.md#facets: fast loads meet the spec's example modulus (HSM-PC Appendix D, 4e7 Pa); the
    # drained (calibrated) one is reached over the biphasic gel time h^2 / (H_A k) of a 0.5 mm cartilage
    # layer with H_A = 0.64 MPa, k = 3.62e-16 m^4/(N s) (bovine, confined compression; PMC2854000): ~1e3 s
    "facet_instantaneous_modulus": 4e7,
    "facet_relaxation_time": 1000.0,
    "cl_half_span": 0.004,
    # Upper cervical (Doherty & Heggeness 1994 Spine 19:2497, atlas; 1995 Spine 20:513, axis):
    "atlantoaxial_lateral": 0.017,  # lateral atlanto-axial joint centres from the midline
    "condyle_lateral": 0.020,       # occipital condyles / C0-C1 joints from the midline
    "upper_joint_gap": 0.003,       # cartilage thickness of the C0-C1 and C1-C2 joints
    # Lateral atlanto-axial facets (docs/models.md#upper-cervical): articular surfaces of about
    # 2.1-2.4 cm^2 (17-18 mm across; the 2008 in-vitro morphometry of the lateral atlanto-axial
    # articular surfaces, Spine 33(14):1503, abstract: 235 mm^2 on C2, 212 mm^2 on C1), nearly flat in
    # the sagittal plane (same source); C2's superior facets slope down laterally, about 20 deg to the
    # transverse plane (Neumann, Kinesiology of the Musculoskeletal System, 2nd ed. 2010).
    "atlantoaxial_facet_area": 2.2e-4,
    "atlantoaxial_facet_slope_deg": 20.0,
    "dens_tip_height": 0.012,       # dens tip above the C1-C2 joint plane
    "dens_radius": 0.005,
    "atlas_anterior": 0.011,        # anterior arch in front of the dens axis
    "atlas_posterior": 0.034,       # posterior arch tubercle behind the dens axis
    "foramen_length": 0.035,        # basion to opisthion
}

# Which HYOID joint joins which pair of our bodies, from the bottom up.
# Orientation of the lower vertebra's superior articular facets (docs/models.md#geometry): the facet plane's
# angle with the transverse plane (beta) and, seen from above, the angle of its transverse line with the
# sagittal plane (alpha: below 90 deg the facet faces back and towards the midline, above 90 back and
# outwards), the means of the right and left facets of PMC2219934 Table 2 (dry vertebrae; C3 to C7).
# T1 is not in the table: C7-T1 takes C7's values (Pal et al. 2001, J Anat 198:431: every T1 superior facet
# faces posterolaterally, as C7's mean does).
FACET_ORIENTATION = {  # lower vertebra: (beta, alpha) in deg
    "C3": ((49.5 + 51.7) / 2, (69.8 + 70.9) / 2),
    "C4": ((44.5 + 45.3) / 2, (77.2 + 79.8) / 2),
    "C5": ((40.5 + 39.8) / 2, (91.8 + 90.7) / 2),
    "C6": ((42.3 + 43.2) / 2, (92.3 + 93.5) / 2),
    "C7": ((44.2 + 45.8) / 2, (94.5 + 94.3) / 2),
}
FACET_ORIENTATION["T1"] = FACET_ORIENTATION["C7"]

LEVELS = [  # (joint, lower, upper)
    ("auxt1jnt", "T1", "C7"),
    ("aux7jnt", "C7", "C6"),
    ("aux6jnt", "C6", "C5"),
    ("aux5jnt", "C5", "C4"),
    ("aux4jnt", "C4", "C3"),
    ("aux3jnt", "C3", "C2"),
    ("aux2jnt", "C2", "C1"),
    ("aux1jnt", "C1", "Head"),
]
HYOID_BODY = {"skull": "Head", "jaw": "Head", "cerv1": "C1", "cerv2": "C2", "cerv3": "C3", "cerv4": "C4",
              "cerv5": "C5", "cerv6": "C6", "cerv7": "C7", "spine": "T1", "ribcage": "T1", "rscapula": "T1",
              "lscapula": "T1", "rclavicle": "T1", "lclavicle": "T1"}


def read_csv(path):
    with open(path, newline="") as f:
        return [r for r in csv.DictReader(line for line in f if not line.startswith("#") and not line.startswith('"#'))]


# --- the model --------------------------------------------------------------------------------------


class Model:
    def __init__(self):
        self.bodies = {}      # name -> dict(mass, inertia, com, source)
        self.order = []
        self.nodes = {}       # body -> list of (name, global position, source)
        self.node_source = None  # the source of the nodes made without one of their own
        self.pos = {}         # "Body/node" -> global position
        self.elements = []    # xml lines of the base model
        self.counts = {}

    def body(self, name, mass, inertia, com, source):
        self.bodies[name] = dict(mass=mass, inertia=inertia, com=com, source=source)
        self.order.append(name)
        self.nodes[name] = []

    def node(self, body, name, p_global, source=None):
        for n, p, _ in self.nodes[body]:
            if n == name:
                if norm(sub(p, p_global)) > 1e-9:
                    raise SystemExit("node %s/%s defined twice at different places" % (body, name))
                return "%s/%s" % (body, name)
        source = source or self.node_source
        if not source:
            raise SystemExit("node %s/%s has no source" % (body, name))
        self.nodes[body].append((name, p_global, source))
        self.pos["%s/%s" % (body, name)] = p_global
        return "%s/%s" % (body, name)

    def add(self, kind, line):
        self.elements.append(line)
        self.counts[kind] = self.counts.get(kind, 0) + 1


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def prism_volume(x):
    """Signed volume of the facet pentahedron I J K L M N (docs/theory.md §9, prismatoid formula): positive when
    (J - I) x (K - I) points away from the upper plate, as the facet element requires."""
    area = lambda a, b, c: mul(0.5, cross(sub(b, a), sub(c, a)))
    mid = [mul(0.5, add(x[k], x[k + 3])) for k in range(3)]
    c_l, c_u = mul(1 / 3, add(*x[:3])), mul(1 / 3, add(*x[3:]))
    s = add(area(*x[:3]), mul(4, area(*mid)), area(*x[3:]))
    return dot(sub(c_l, c_u), s) / 6


def slab_inertia(m, a, b, h):
    """Elliptic slab of semi-axes a (x), b (y), thickness h (z): principal moments."""
    return (m * (b * b / 4 + h * h / 12), m * (a * a / 4 + h * h / 12), m * (a * a + b * b) / 4)


def level_frames(joints):
    """Per joint: the spine's up direction t (central difference of the joint centres) and the
    anterior direction e (model x made normal to t)."""
    names = [j for j, _, _ in LEVELS]
    out = {}
    for i, j in enumerate(names):
        lo = joints[names[max(i - 1, 0)]]
        hi = joints[names[min(i + 1, len(names) - 1)]]
        t = unit(sub(hi, lo))
        e = unit(sub((1, 0, 0), mul(t[0], t)))
        out[j] = (t, e)
    return out


def build(lig, upper_lig, calib, slack):
    g = GEOM
    rows = read_csv(os.path.join(SRC, "hyoid", "derived_bodies_joints.csv"))
    by = {r["body"]: r for r in rows}
    joints = {}
    for r in rows:
        joints[r["parent_joint"]] = model_frame(float(r["joint_center_ground_x"]), float(r["joint_center_ground_y"]),
                                                float(r["joint_center_ground_z"]))
    frames = level_frames(joints)
    M = Model()

    # Bodies ------------------------------------------------------------------------------------
    sk = by["skull"]
    Ixx, Iyy, Izz = float(sk["Ixx"]), float(sk["Iyy"]), float(sk["Izz"])
    M.body("Head", float(sk["mass_kg"]), (Ixx, Izz, Iyy),
           model_frame(float(sk["com_ground_x"]), float(sk["com_ground_y"]), float(sk["com_ground_z"])),
           HYOID + ": skull mass, centre of mass and inertia (axes converted to x fwd, y right, z down)")
    # HYOID's seven cervical masses sum to 3.42 kg, which with its 4.3 kg skull is 9.9 % of a 78 kg man,
    # above every published head+neck share. The neck gets de Leva's head+neck less HYOID's head, split
    # in HYOID's proportions (docs/models.md#bodies).
    hyoid_neck = sum(float(by["cerv%d" % k]["mass_kg"]) for k in range(1, 8))
    neck_scale = (HEAD_NECK_SHARE * BODY_MASS - float(sk["mass_kg"])) / hyoid_neck
    for k in range(1, 8):
        r = by["cerv%d" % k]
        m = float(r["mass_kg"]) * neck_scale
        com = model_frame(float(r["com_ground_x"]), float(r["com_ground_y"]), float(r["com_ground_z"]))
        M.body("C%d" % k, m, slab_inertia(m, 0.05, 0.055, 0.016), com,
               "mass: de Leva 1996 (J Biomech 29:1223) head+neck 6.94 %% of a 78 kg male less the head, in "
               "the proportions of HYOID's cerv%d segment (x %.4f); centre of mass: " % (k, neck_scale) + HYOID +
               "; inertia of an elliptic neck slice (semi-axes 50 x 55 mm, 16 mm thick) of that mass, " + DOC +
               "#bodies")
    # T1 is prescribed in every HCSM scenario; its slice mass (Pearsall et al. 1996, 1.1 % of 78 kg).
    jt1 = joints["auxt1jnt"]
    c7 = M.bodies["C7"]["com"]
    t1com = add(jt1, sub(c7, joints["aux7jnt"]))  # same offset from its upper joint as C7's
    M.body("T1", 0.86, slab_inertia(0.86, 0.07, 0.10, 0.02), t1com,
           "Pearsall et al. 1996 Ann Biomed Eng 24:198 (T1 slice 1.1 % of body mass, 78 kg); position and "
           "inertia: " + DOC + "#bodies")

    # Discs -------------------------------------------------------------------------------------
    def disc(name, lower, upper, centre, t, half, constants, source):
        where = ("endplate centre of %s: the joint centre of %s less and plus half the disc height along the "
                 "disc axis; %s#geometry" % (name, HYOID, DOC))
        lo = M.node(lower, "disc_" + upper.lower() + name_suffix(centre), add(centre, mul(-half, t)), where)
        up = M.node(upper, "disc_" + lower.lower() + name_suffix(centre), add(centre, mul(half, t)), where)
        M.add("disc", '    <disc name="%s" lower="%s" upper="%s" %s source="%s"/>' % (name, lo, up, constants, source))

    def name_suffix(p):
        return "_r" if p[1] > 1e-9 else "_l" if p[1] < -1e-9 else ""

    for j, lower, upper in LEVELS:
        t, e = frames[j]
        J = joints[j]
        level = "%s-%s" % (upper, lower)
        c = calib.get(level)
        if c is None:
            raise SystemExit("models/sources/hcsm_calibration.csv has no row for level " + level)
        if j == "aux2jnt":  # C1-C2: a matched pair at the lateral atlanto-axial joints (HSM-PC)
            y = (0, 1, 0)
            xml, src = with_stops(level, c["xml"], c["disc_source"], share=2)
            for side in (1, -1):
                centre = add(J, mul(side * g["atlantoaxial_lateral"], y))
                disc("disc %s %s" % (level, "R" if side > 0 else "L"), lower, upper, centre, t,
                     g["upper_joint_gap"] / 2, xml, src)
        else:
            half = (g["upper_joint_gap"] if j == "aux1jnt" else g["disc_height"]) / 2
            disc("disc " + level, lower, upper, J, t, half, *with_stops(level, c["xml"], c["disc_source"]))

    # Ligaments and facets, C2-C3 to C7-T1 ---------------------------------------------------------
    D, h = g["endplate_depth"], g["disc_height"]
    y = (0, 1, 0)

    def spring(name, a, b, params, source, kind="tension", group=None):
        lax = slack.get(group) if group else None
        if lax:  # laxity: the ligament takes load only past its initial length plus the slack
            params += ' slack_length="%.6g"' % (norm(sub(M.pos[a], M.pos[b])) + lax["slack"])
            source += "; slack %.3g mm: %s" % (lax["slack"] * 1e3, lax["source"])
        M.add("ligament", '    <spring name="%s" type="%s" from="%s" to="%s" %s source="%s"/>' %
              (name, kind, a, b, params, source))

    def ligament_params(kind, level):
        f = ligament_fit(lig, kind, level)
        return 'k1="%.6g" k2="%.6g" damping="0.1"' % (f["k1"], f["k2"]), f["source"]

    for j, lower, upper in LEVELS[:6]:
        t, e = frames[j]
        J = joints[j]
        level = "%s-%s" % (upper, lower)
        U, L = upper.lower(), lower.lower()
        geo = "geometry: " + DOC + "#geometry"
        for kind, ap, half in (("ALL", D / 2, h / 2 + g["ll_overlap"]), ("PLL", -D / 2, h / 2 + g["ll_overlap"]),
                               ("LF", -(D / 2 + g["canal_depth"]), g["lf_half_span"]),
                               ("ISL", -(D / 2 + g["canal_depth"] + g["isl_offset"]), g["isl_half_span"])):
            where = ("attachment of the %s %s: offsets in the level's frame from the joint centre of %s; %s#geometry" %
                     (kind, level, HYOID, DOC))
            a = M.node(lower, "%s_%s" % (kind.lower(), U), add(J, mul(ap, e), mul(-half, t)), where)
            b = M.node(upper, "%s_%s" % (kind.lower(), L), add(J, mul(ap, e), mul(half, t)), where)
            p, s = ligament_params(kind, level)
            spring("%s %s" % (kind, level), a, b, p, s + "; " + geo, group=(kind, level))
        beta, alpha = (math.radians(a) for a in FACET_ORIENTATION[lower])
        gamma = math.pi / 2 - alpha  # > 0: the facet's normal turned from straight back towards the midline
        for side, tag in ((1, "r"), (-1, "l")):
            back = add(mul(-math.cos(gamma), e), mul(-side * math.sin(gamma), y))  # horizontal, back (and medial)
            n = unit(add(mul(math.cos(beta), t), mul(math.sin(beta), back)))  # lower's superior facet: up and back
            s_ = unit(sub(t, mul(dot(t, n), n)))  # in the facet plane, up its slope
            w = cross(s_, n) if side > 0 else cross(n, s_)  # in the plane, across the slope, towards the side
            c = add(J, mul(-(D / 2 + g["facet_behind_wall"]), e), mul(side * g["facet_lateral"], y))
            lower_nodes, upper_nodes = [], []
            where = ("corner of facet %s %s: the level's measured facet orientation, its place behind the body and "
                     "its size; %s#geometry" % (level, tag.upper(), DOC))
            for k, th in enumerate((90.0, 210.0, 330.0)):
                th = math.radians(th)
                p = add(c, mul(g["facet_radius"] * math.cos(th), s_), mul(g["facet_radius"] * math.sin(th), w))
                lower_nodes.append(M.node(lower, "facet_%s_%s%d" % (U, tag, k + 1), p, where))
                upper_nodes.append(M.node(upper, "facet_%s_%s%d" % (L, tag, k + 1), add(p, mul(g["facet_gap"], n)), where))
            if side < 0:  # keep the triangles' winding the same seen from the joint
                lower_nodes.reverse(), upper_nodes.reverse()
            cal = calib[level]
            # the calibrated (drained) modulus for slow loads, the spec's 4e7 Pa for fast ones (docs/models.md#facets)
            M.add("facet", '    <facet name="facet %s %s" lower="%s" upper="%s" bulk_modulus="%.6g" damping="1e-4" '
                  'pressure_law="hyperbolic" instantaneous_modulus="%.6g" relaxation_time="%g" '
                  'source="bulk modulus: %s; pressure law, instantaneous modulus and relaxation time: '
                  'docs/models.md#facets; damping: HSM-PC Appendix D example (1e-4 s); %s"/>' %
                  (level, tag.upper(), " ".join(lower_nodes), " ".join(upper_nodes), cal["facet_bulk"],
                   max(g["facet_instantaneous_modulus"], cal["facet_bulk"]), g["facet_relaxation_time"], cal["source"], geo))
            out = mul(side * 0.003, y)
            where = "attachment of the CL %s %s: across the facet joint, 3 mm lateral to it; %s#geometry" % (level, tag.upper(), DOC)
            a = M.node(lower, "cl_%s_%s" % (U, tag), add(c, mul(-g["cl_half_span"], s_), out), where)
            b = M.node(upper, "cl_%s_%s" % (L, tag), add(c, mul(g["facet_gap"], n), mul(g["cl_half_span"], s_), out), where)
            p, src = ligament_params("CL", level)
            spring("CL %s %s" % (level, tag.upper()), a, b, p, src + "; " + geo, group=("CL", level))

    # Upper cervical: C0-C1-C2 --------------------------------------------------------------------
    M.node_source = ("upper-cervical landmark, placed by offsets in the frames of the atlanto-occipital and "
                     "atlanto-axial joints of %s; %s#upper-cervical" % (HYOID, DOC))
    J2, (t2, e2) = joints["aux2jnt"], frames["aux2jnt"]
    J1, (t1, e1) = joints["aux1jnt"], frames["aux1jnt"]
    J3 = joints["aux3jnt"]
    at = lambda base, tt, ee, up=0.0, fwd=0.0, right=0.0: add(base, mul(up, tt), mul(fwd, ee), mul(right, y))
    geo_u = "geometry: " + DOC + "#upper-cervical"

    def upper_params(name):
        f = upper_lig.get(name)
        if f is None:
            raise SystemExit("models/sources/upper_cervical_ligaments.csv has no row " + name)
        return 'k1="%.6g" k2="%.6g" damping="0.1"' % (f["k1"], f["k2"]), f["source"] + "; " + geo_u, "tension", (name, "upper")

    dens_tip = M.node("C2", "dens_tip", at(J2, t2, e2, up=g["dens_tip_height"]))
    basion = at(J1, t1, e1, up=0.008, fwd=0.003)
    opisthion = add(basion, mul(-g["foramen_length"], e1))
    # alar ligaments: dens tip to the medial sides of the condyles
    for side, tag in ((1, "R"), (-1, "L")):
        b = M.node("Head", "alar_" + tag.lower(), at(J1, t1, e1, up=0.004, right=side * 0.012))
        spring("alar " + tag, dens_tip, b, *upper_params("alar"))
    spring("apical", dens_tip, M.node("Head", "basion", basion), *upper_params("apical"))
    spring("tectorial membrane", M.node("C2", "tectorial", at(J3, frames["aux3jnt"][0], frames["aux3jnt"][1],
                                                               up=0.012, fwd=-D / 2)),
           M.node("Head", "clivus", add(basion, mul(0.004, t1), mul(-0.004, e1))), *upper_params("tectorial membrane"))
    # atlas arches
    ant_arch_lo = M.node("C1", "ant_arch_inf", at(J2, t2, e2, up=0.002, fwd=g["atlas_anterior"]))
    ant_arch_hi = M.node("C1", "ant_arch_sup", at(J2, t2, e2, up=0.010, fwd=g["atlas_anterior"]))
    post_arch_lo = M.node("C1", "post_arch_inf", at(J2, t2, e2, up=0.002, fwd=-g["atlas_posterior"]))
    post_arch_hi = M.node("C1", "post_arch_sup", at(J2, t2, e2, up=0.010, fwd=-g["atlas_posterior"]))
    spring("anterior atlanto-occipital membrane", ant_arch_hi,
           M.node("Head", "foramen_ant", add(basion, mul(0.004, e1))), *upper_params("anterior atlanto-occipital membrane"))
    spring("posterior atlanto-occipital membrane", post_arch_hi, M.node("Head", "opisthion", opisthion),
           *upper_params("posterior atlanto-occipital membrane"))
    spring("anterior atlanto-axial membrane", M.node("C2", "body_ant", at(J2, t2, e2, up=-0.010, fwd=0.008)),
           ant_arch_lo, *upper_params("anterior atlanto-axial membrane"))
    spring("posterior atlanto-axial membrane", M.node("C2", "lamina_sup", at(J2, t2, e2, up=-0.006, fwd=-0.030)),
           post_arch_lo, *upper_params("posterior atlanto-axial membrane"))
    # transverse ligament: holds the dens against the anterior arch; a compression-only spring from the
    # ligament's midpoint behind the dens (C1) to the dens axis (C2) resists C1 moving forward on C2, and
    # one from the arch's inner face resists it moving back (docs/models.md#upper-cervical).
    dens_axis = M.node("C2", "dens_axis", at(J2, t2, e2, up=0.006))
    tl_mid = M.node("C1", "transverse_mid", at(J2, t2, e2, up=0.006, fwd=-(g["dens_radius"] + 0.001)))
    p, src, _, _ = upper_params("transverse")
    spring("transverse ligament", tl_mid, dens_axis, p, src, kind="compression")
    arch_in = M.node("C1", "ant_arch_inner", at(J2, t2, e2, up=0.006, fwd=g["dens_radius"] + 0.0015))
    spring("dens-arch contact", arch_in, dens_axis, 'k1="1e6" k2="0" damping="0.1"',
           "cartilage contact of the median atlanto-axial joint, stiff (modelling choice); " + geo_u, kind="compression")
    # lateral atlanto-axial facets: a triangle of the published area centred on each lateral joint (where
    # the disc pair's nodes are), in C2's superior facet plane, sloping down laterally; C1's triangle lies
    # the joint's cartilage thickness along the facet normal (docs/models.md#upper-cervical).
    level12 = "C1-C2"
    radius = math.sqrt(4 * g["atlantoaxial_facet_area"] / (3 * math.sqrt(3)))  # equilateral triangle of that area
    slope = math.radians(g["atlantoaxial_facet_slope_deg"])
    for side, tag in ((1, "r"), (-1, "l")):
        lateral = mul(side, y)
        n = unit(add(mul(math.cos(slope), t2), mul(math.sin(slope), lateral)))  # C2's facet faces up and laterally
        fwd = unit(sub(e2, mul(dot(e2, n), n)))
        out_ = unit(sub(lateral, add(mul(dot(lateral, n), n), mul(dot(lateral, fwd), fwd))))
        centre = add(J2, mul(g["atlantoaxial_lateral"], lateral))
        lo_c = add(centre, mul(-g["upper_joint_gap"] / 2, n))
        lower_pts = [add(lo_c, mul(radius * math.cos(math.radians(th)), fwd), mul(radius * math.sin(math.radians(th)), out_))
                     for th in (90.0, 210.0, 330.0)]
        upper_pts = [add(p, mul(g["upper_joint_gap"], n)) for p in lower_pts]
        if prism_volume(lower_pts + upper_pts) < 0:  # the element needs V0 > 0: wind I J K away from the upper plate
            lower_pts = [lower_pts[0], lower_pts[2], lower_pts[1]]
            upper_pts = [upper_pts[0], upper_pts[2], upper_pts[1]]
        lower_nodes = [M.node("C2", "facet_c1_%s%d" % (tag, k + 1), p) for k, p in enumerate(lower_pts)]
        upper_nodes = [M.node("C1", "facet_c2_%s%d" % (tag, k + 1), p) for k, p in enumerate(upper_pts)]
        cal = calib[level12]
        M.add("facet", '    <facet name="facet %s %s" lower="%s" upper="%s" bulk_modulus="%.6g" damping="1e-4" '
              'source="bulk modulus: %s; damping: HSM-PC Appendix D example (1e-4 s); area 2.2 cm2: Spine 2008 33(14):1503 '
              '(lateral atlanto-axial articular surfaces, 212-235 mm2); slope 20 deg: Neumann 2010; %s"/>' %
              (level12, tag.upper(), " ".join(lower_nodes), " ".join(upper_nodes), cal["facet_bulk"], cal["source"], geo_u))
    for side, tag in ((1, "R"), (-1, "L")):
        # capsules of the C0-C1 and C1-C2 joints
        c01 = at(J1, t1, e1, right=side * (g["condyle_lateral"] + 0.006))
        spring("capsule C0-C1 " + tag, M.node("C1", "cap01_" + tag.lower(), add(c01, mul(-0.004, t1))),
               M.node("Head", "cap01_" + tag.lower(), add(c01, mul(0.004, t1))), *upper_params("capsule C0-C1"))
        c12 = at(J2, t2, e2, right=side * (g["atlantoaxial_lateral"] + 0.007))
        spring("capsule C1-C2 " + tag, M.node("C2", "cap12_" + tag.lower(), add(c12, mul(-0.004, t2))),
               M.node("C1", "cap12_" + tag.lower(), add(c12, mul(0.004, t2))), *upper_params("capsule C1-C2"))
    # Virtual load cells (docs/injury.md#load-cells) ------------------------------------------------
    # Upper neck: what the neck transmits to the head, about HYOID's atlanto-occipital joint centre
    # (the occipital condyles), in the head frame: SAE J211's upper-neck load cell. Lower neck: what
    # T1 transmits to everything above it, about the C7-T1 joint centre, in T1's frame.
    oc = M.node("Head", "occipital_condyles", joints["aux1jnt"],
                "the atlanto-occipital joint centre aux1jnt of " + HYOID + " (the upper-neck load cell's point)")
    M.add("load_cell", '    <load_cell name="upper_neck" bodies="Head" at="%s" source="%s: atlanto-occipital joint '
          'centre; frame: the head\'s (SAE J211 axes in the upright posture)"/>' % (oc, HYOID))
    c7t1 = M.node("T1", "c7_t1_joint", joints["auxt1jnt"],
                  "the C7-T1 joint centre auxt1jnt of " + HYOID + " (the lower-neck load cell's point)")
    M.node_source = None
    M.add("load_cell", '    <load_cell name="lower_neck" bodies="Head C1 C2 C3 C4 C5 C6 C7" at="%s" source="%s: C7-T1 '
          'joint centre; frame: T1\'s (SAE J211 axes in the upright posture)"/>' % (c7t1, HYOID))
    # Limits (docs/models.md#limits): a run reports when an intervertebral disc is pressed to half its
    # height, a state the linear axial law is not meant for (docs/validation.md: the NBDL rebound).
    for lo, up in (("C2", "C3"), ("C3", "C4"), ("C4", "C5"), ("C5", "C6"), ("C6", "C7"), ("C7", "T1")):
        M.add("limit", '    <limit element="disc %s-%s" quantity="axial_strain" min="-0.5" source="calibrated: %s#limits '
              '(half the disc height; in vivo cervical discs compress by at most 12 %% (nucleus) to 20 %% (annulus) in '
              'functional flexion-extension: biplane radiography of 20 asymptomatic subjects, PMC4843113)"/>' % (lo, up, DOC))
    ligament_limits(M)
    return M, joints, frames


# The springs of the upper-cervical ligaments whose failure force (Dvorak et al. 1988's row of
# models/sources/upper_cervical_ligaments.csv) gives them a limit.
UPPER_FAILURE = {"alar R": "alar", "alar L": "alar", "transverse ligament": "transverse"}


def ligament_limits(M):
    """A force limit on each ligament with a measured failure force (docs/models.md#limits): the mean quasi-static
    peak force of the tests its stiffness comes from (pooled, or the level pair for CL), per side for CL and alar."""
    fits = read_ligament_fits()
    for level in LEVEL_PAIR:
        for kind, names in (("ALL", [""]), ("PLL", [""]), ("LF", [""]), ("ISL", [""]), ("CL", [" R", " L"])):
            f = ligament_fit(fits, kind, level)
            for side in names:
                M.add("limit", '    <limit element="%s %s%s" quantity="force" max="%.4g" source="quasi-static failure: '
                      'mean peak force %.4g +- %.3g N of the %s %s tests of %s (models/sources/ligament_fits.csv); '
                      'failure forces rise with strain rate: %s#limits"/>' %
                      (kind, level, side, f["peak"], f["peak"], f["peak_sd"], kind, f["level"], MATTUCCI_PAPER, DOC))
    dvorak = {r["ligament"]: float(r["failure_force_N"]) for r in read_csv(os.path.join(SRC, "upper_cervical_ligaments.csv"))
              if r["source"].startswith("Dvorak")}
    for name, row in UPPER_FAILURE.items():
        force = dvorak[row]
        M.add("limit", '    <limit element="%s" quantity="force" max="%g" source="failure force of the %s ligament, Dvorak J, '
              'Schneider E, Saldinger P, Rahn B, J Orthop Res 6:452-461 (1988), abstract '
              '(models/sources/upper_cervical_ligaments.csv): %s#limits"/>' % (name, force, row, DOC))


MATTUCCI = "Mattucci and Cronin 2015 J Mech Behav Biomed Mater 41:251 quasi-static tests, cubic fit (docs/ligaments.md)"
MATTUCCI_PAPER = "Mattucci and Cronin 2015 (J Mech Behav Biomed Mater 41:251)"
# Which fit row each level uses: pooled where the data show no level effect, the level pair for CL (docs/ligaments.md).
LEVEL_PAIR = {"C2-C3": "C2-C4", "C3-C4": "C2-C4", "C4-C5": "C4-C6", "C5-C6": "C4-C6", "C6-C7": "C6-T1", "C7-T1": "C6-T1"}


def read_ligament_fits():
    """(type, 'pooled' | level pair) -> k1, k2 of models/sources/ligament_fits.csv."""
    out = {}
    for r in read_csv(os.path.join(SRC, "ligament_fits.csv")):
        out[(r["type"], r["level"])] = dict(k1=float(r["k1_N_per_m"]), k2=float(r["k2_N_per_m3"]),
                                            peak=float(r["peak_force_mean_N"]), peak_sd=float(r["peak_force_sd_N"]),
                                            level=r["level"],
                                            source="%s, %s %s" % (MATTUCCI, r["type"], r["level"]))
    return out


def ligament_fit(fits, kind, level):
    pair = LEVEL_PAIR[level] if kind == "CL" else "pooled"
    return fits[(kind, pair)]


# Upper cervical ligaments have failure forces but no stiffness in any source we could read
# (models/sources/upper_cervical_ligaments.csv): each takes the Mattucci fit of the lower-cervical ligament
# it is most like, as docs/ligaments.md proposes, and says so.
UPPER_ANALOGUE = {
    "anterior atlanto-occipital membrane": "ALL", "anterior atlanto-axial membrane": "ALL",
    "posterior atlanto-occipital membrane": "LF", "posterior atlanto-axial membrane": "LF",
    "capsule C0-C1": "CL", "capsule C1-C2": "CL", "tectorial membrane": "PLL",
    # not proposed there: strong short straps (failure ~200 N alar, ~350 N transverse, about CL's and PLL's)
    "alar": "CL", "transverse": "PLL",
    # a thin cord (no data): the weakest lower ligament
    "apical": "ISL",
}


def read_upper_ligaments(fits):
    out = {}
    for name, kind in UPPER_ANALOGUE.items():
        f = fits[(kind, "pooled")]
        out[name] = dict(k1=f["k1"], k2=f["k2"], source="no stiffness data (models/sources/upper_cervical_ligaments.csv); "
                         "analogue: the pooled %s fit of %s" % (kind, MATTUCCI))
    return out


def read_slack():
    """(ligament group, level) -> slack (m): laxity calibrated per level, models/sources/hcsm_ligament_slack.csv."""
    path = os.path.join(SRC, "hcsm_ligament_slack.csv")
    out = {}
    if os.path.exists(path):
        for r in read_csv(path):
            if float(r["slack_m"]) > 0:
                out[(r["ligament"], r["level"])] = dict(slack=float(r["slack_m"]), source=r["source"])
    return out


# where a level's disc has a stiffening compression side (axial_compression, axial_compression_blend; not calibrated)
COMPRESSION_SOURCE = ("; compression side 1.4e6 N/m beyond a 0.5 mm toe: intact lumbar motion segments, 1.4 +- 0.48 kN/mm "
                      "(PMC4844119 Table 3), cervical and lumbar compression stiffnesses being similar (Moroney et al. 1988, "
                      "J Biomech 21:769); the toe is a modelling choice: docs/models.md#disc-compression")


# where a level's disc has a compression side, its bending, shear and torsion stiffen under compressive preload
# (docs/theory.md §8.6, docs/models.md#disc-preload): g = 1 + (7.95 - 1) u (2 - u), u = min(P / 654 N, 1), the
# law through the isolated porcine lumbar discs' mean stiffening of 4.6 times at 200 N and 6.9 times at 400 N
PRELOAD_XML = ' preload_factor="7.95" preload_saturation="654"'
PRELOAD_SOURCE = ("; bending, shear and torsion stiffen under compressive preload, 4.6 times at 200 N and 6.9 times at "
                  "400 N (isolated porcine lumbar discs, mean of the stiffness matrix's diagonal terms: Gardner-Morse and "
                  "Stokes 2003, J Orthop Res 21:547), through g = 1 + 6.95 u (2 - u), u = min(P / 654 N, 1): "
                  "docs/models.md#disc-preload")


# End-of-range stops where nothing else stiffens a level past the range of Panjabi et al.'s (2001) tests
# (docs/models.md#stops): Head-C1 in extension (41 deg at 5 N m without), C1-C2 in flexion and extension (31 and 42
# deg at 5 N m, no equilibrium at 10 N m in extension). Each stop begins at the level's mean flexion or extension at
# 1.5 N m (shared/validation/cervical_ROM_per_level.csv: C0-C1 extension 20.2 deg, C1-C2 12.3 / 12.1 deg, split as
# derived there) and stiffens over STOP_BLEND to the quasi-static stiffness of cervical joints past their toe
# region, 1.03 +- 0.11 N m/deg (Voo, Pintar, Yoganandan, Liu 1998, J Biomech Eng 120:693, abstract; mid-lower
# cervical specimens, flexion).
STOPS = {"Head-C1": (None, 20.2), "C1-C2": (12.3, 12.1)}  # level: (flexion, extension), deg; None: no stop
STOP_STIFFNESS = 1.03 * 180 / math.pi  # N m/rad
STOP_BLEND = 2.0  # deg: a modelling choice, so that the moment is continuously differentiable
STOP_SOURCE = ("; %s stop%s from Panjabi et al. 2001's range at 1.5 N m (%s), stiffening over 2 deg to 1.03 N m/deg%s "
               "(Voo et al. 1998, J Biomech Eng 120:693, quasi-static, mid-lower cervical): docs/models.md#stops")


def with_stops(level, xml, source, share=1):
    """The disc's attributes and source with its level's stops, if it has any; a level joined by `share` discs
    gives each 1/share of the stiffness. The disc's +y rotation is flexion (its x forward, z up the spine)."""
    if level not in STOPS:
        return xml, source
    flex, ext = STOPS[level]
    xml += ' rotation_stop_stiffness="0 %.6g 0"' % (STOP_STIFFNESS / share)
    if flex is not None:
        xml += ' rotation_stop_positive="0 %.6g 0"' % math.radians(flex)
    if ext is not None:
        xml += ' rotation_stop_negative="0 %.6g 0"' % math.radians(ext)
    xml += ' rotation_stop_blend="%.6g"' % math.radians(STOP_BLEND)
    sides = [(w, a) for w, a in (("flexion", flex), ("extension", ext)) if a is not None]
    return xml, source + STOP_SOURCE % (" and ".join(w for w, _ in sides), "s" if len(sides) > 1 else "",
                                        ", ".join("%s %s deg" % side for side in sides),
                                        " in all, half on each disc of the pair" if share == 2 else "")


def read_calibration():
    path = os.path.join(SRC, "hcsm_calibration.csv")
    out = {}
    for r in read_csv(path):
        # axial_tension / axial_blend: the distraction side of an asymmetric axial law (docs/theory.md §8.2), empty
        # where the level's law is symmetric
        tension = (' axial_tension="%s" axial_blend="%s"' % (r["axial_tension"], r["axial_blend"] or "0")
                   if r.get("axial_tension") else "")
        # axial_compression / axial_compression_blend: the stiffening compression side of an intervertebral disc
        # (docs/models.md#disc-compression), empty where the level's compression is linear
        if r.get("axial_compression"):
            tension += ' axial_compression="%s" axial_compression_blend="%s"%s' % (
                r["axial_compression"], r["axial_compression_blend"] or "0", PRELOAD_XML)
        xml = ('axial="%s"%s bending="%s %s" torsion="%s" shear="%s %s" rotation_cubic="%s %s %s" damping="0.1 0.1"' %
               (r["axial"], tension, r["kbx"], r["kby"], r["kt"], r["phix"], r["phiy"], r["k3x"], r["k3y"], r["k3z"]))
        out[r["level"]] = dict(xml=xml, source=r["source"], facet_bulk=float(r["facet_bulk"] or 0),
                               disc_source=r["source"] + (COMPRESSION_SOURCE + PRELOAD_SOURCE if r.get("axial_compression") else ""))
    return out


# --- muscles ----------------------------------------------------------------------------------------

APTER_PEAK_STRESS = 0.30e6  # Pa: isometric stress of the default material at full activation (theory §12.5)
# 1/s: postural control gain k2 of every Apter muscle; 100 settles the HCSM under 1 G in about 3.4 s with the
# head 10 deg flexed, 250 does not settle within 5 s (docs/models.md#muscles).
POSTURAL_GAIN = 100
# Hill variant: length feedback alone cannot hold an inverted load at any gain (docs/hill-muscle.md §10); with the
# spindle-like velocity term the HCSM settles at gain 0.5, velocity gain 0.2 s and stays there; gain 1 does not.
HILL_GAIN = 0.5
HILL_VELOCITY_GAIN = 0.2


# The vertebral chain, top to bottom: a muscle segment whose ends are two or more levels apart crosses the
# vertebrae between them.
CHAIN = ["Head", "C1", "C2", "C3", "C4", "C5", "C6", "C7", "T1"]


def crossing_nodes(M, stem, a_ref, b_ref, anchor="#muscles"):
    """Sliding nodes for the straight segment a-b of a muscle path: one on each vertebra strictly between
    a's body and b's, where the segment crosses the level (the z) of that vertebra's centre of mass. At the
    initial posture they lie on the straight line, so the path, its length and its initial forces are
    HYOID's; when the neck bends they keep the muscle on the vertebrae it runs along instead of letting it
    cut across the curve of the neck (docs/models.md#muscles)."""
    ba, bb = a_ref.split("/")[0], b_ref.split("/")[0]
    ia, ib = CHAIN.index(ba), CHAIN.index(bb)
    step = 1 if ib > ia else -1
    A, B = M.pos[a_ref], M.pos[b_ref]
    refs = []
    for v in CHAIN[ia + step:ib:step]:
        z = M.bodies[v]["com"][2]
        if (A[2] - z) * (B[2] - z) >= 0:
            continue  # the segment does not reach that vertebra's level
        s = (z - A[2]) / (B[2] - A[2])
        where = ("crossing node: where the straight path from %s to %s crosses the centre-of-mass level of %s; %s%s" %
                 (a_ref, b_ref, v, DOC, anchor))
        refs.append(M.node(v, "%s_via_%s" % (stem, v.lower()), tuple(A[k] + s * (B[k] - A[k]) for k in range(3)), where))
    return refs


def muscles(M):
    rows = read_csv(os.path.join(SRC, "hyoid", "derived_muscle_paths.csv"))
    paths = {}
    for r in rows:
        if r["muscle"] == "muscle":
            continue
        paths.setdefault(r["muscle"], []).append(r)
    out = []
    for name in sorted(paths, key=lambda n: (n.replace("_L", ""), n.endswith("_L"))):
        pts = sorted(paths[name], key=lambda r: int(r["point_index"]))
        left = name.endswith("_L")
        base = name[:-2] if left else name
        side = "l" if left else "r"
        # The two sides are made mirror images: the mean of HYOID's right point and the mirrored left one.
        # HYOID's hyoid-group points differ by up to 1.2 mm between the sides; in a sagittal pulse that
        # asymmetry grew into a lateral drift of the head (docs/models.md#muscles).
        other = paths.get(base + "_L" if not left else base)
        if other is not None and len(other) != len(pts):
            raise SystemExit("muscle %s: %d points on one side, %d on the other" % (base, len(pts), len(other)))
        other = sorted(other, key=lambda r: int(r["point_index"])) if other else None
        refs = []
        for k, r in enumerate(pts):
            body = HYOID_BODY[r["body"]]
            p = model_frame(float(r["ground_x"]), float(r["ground_y"]), float(r["ground_z"]))
            if other is not None:
                o = other[k]
                if HYOID_BODY[o["body"]] != body:
                    raise SystemExit("muscle %s point %d: on %s on one side, %s on the other" % (base, k + 1, body,
                                                                                              HYOID_BODY[o["body"]]))
                q = model_frame(float(o["ground_x"]), float(o["ground_y"]), float(o["ground_z"]))
                p = ((p[0] + q[0]) / 2, (p[1] - q[1]) / 2, (p[2] + q[2]) / 2)
            where = ("path point %d of %s in %s (models/sources/hyoid/derived_muscle_paths.csv), the mean of the "
                     "right side's point and the mirrored left one; %s#muscles" % (k + 1, base, HYOID, DOC))
            ref = M.node(body, "%s_%s%d" % (base.lower(), side, k + 1), p, where)
            if refs:
                refs += crossing_nodes(M, "%s_%s%d" % (base.lower(), side, k), refs[-1], ref)
            refs.append(ref)
        r0 = pts[0]
        fmax = float(r0["max_isometric_force_N"])
        out.append(dict(name="%s %s" % (base, "L" if left else "R"), path=" ".join(refs), fmax=fmax,
                        lopt=float(r0["optimal_fiber_length_m"]), lts=float(r0["tendon_slack_length_m"]),
                        penn=float(r0["pennation_angle_at_optimal_rad"]),
                        source="%s: area = max isometric force %.6g N / 0.30 MPa, the default material's peak "
                        "isometric stress (docs/theory.md §12.5)" % (HYOID, fmax), hill_source=HYOID))
    return out


# --- cervical multifidus (docs/models.md#multifidus) ---------------------------------------------------
# Not in HYOID. The anatomy gives where the fascicles run: from the articular processes (the facet capsules)
# of C4-C7 and the transverse processes of the upper thoracic vertebrae, up and medially to the spinous
# processes of the vertebrae above, C2 the highest (GRAY); each spans 2 to 5 segments (ANDERSON). Each origin
# gets a deep fascicle to the spinous process two levels up and a superficial one four levels up (C2 if that
# is higher): 9 per side.
MULTIFIDUS_ORIGINS = ["C4", "C5", "C6", "C7", "T1"]
MULTIFIDUS_SPANS = (2, 4)
# ANDERSON's abstract gives ranges over the fascicle groups: physiological cross-sectional area 0.1-1.0 cm^2,
# musculotendon length 2.0-6.9 cm, fascicle length 1.2-3.7 cm. Their table per group was not within reach:
# every fascicle takes the middle of the area range, and (for the Hill variant) its fibre length follows its
# musculotendon length linearly across the two length ranges, the rest being tendon.
MULTIFIDUS_AREA = 0.55e-4  # m^2
MULTIFIDUS_MTL = (0.020, 0.069)  # m
MULTIFIDUS_FL = (0.012, 0.037)  # m
ANDERSON = "Anderson, Hsu and Vasavada 2005, Spine 30:E86 (abstract)"
GRAY = "Gray 1918 (Anatomy of the Human Body, 20th ed., p. 400)"


def multifidus(M):
    """The multifidus fascicles, right then left. The origin is the capsule attachment on the origin vertebra
    at the joint above it (T1's for the thoracic origin, for want of a transverse-process landmark), the
    insertion the interspinous ligament's attachment on the spinous process (docs/models.md#multifidus)."""
    out = []
    for side, tag in (("R", "r"), ("L", "l")):
        for o in MULTIFIDUS_ORIGINS:
            io = CHAIN.index(o)
            targets = sorted({max(io - span, CHAIN.index("C2")) for span in MULTIFIDUS_SPANS}, reverse=True)
            for ii in targets:
                if io - ii < 2:
                    continue
                ins = CHAIN[ii]
                a = "%s/cl_%s_%s" % (o, CHAIN[io - 1].lower(), tag)
                b = "%s/isl_%s" % (ins, CHAIN[ii + 1].lower())
                stem = "multifidus_%s%s_%s" % (o.lower(), ins.lower(), tag)
                refs = [a] + crossing_nodes(M, stem, a, b, "#multifidus") + [b]
                mtl = norm(sub(M.pos[b], M.pos[a]))
                f = min(max((mtl - MULTIFIDUS_MTL[0]) / (MULTIFIDUS_MTL[1] - MULTIFIDUS_MTL[0]), 0.0), 1.0)
                lopt = MULTIFIDUS_FL[0] + f * (MULTIFIDUS_FL[1] - MULTIFIDUS_FL[0])
                out.append(dict(name="multifidus %s-%s %s" % (o, ins, side), path=" ".join(refs),
                                fmax=MULTIFIDUS_AREA * APTER_PEAK_STRESS, lopt=lopt, lts=mtl - lopt, penn=0.0,
                                source="attachments: %s and %s; area 0.55 cm^2: the middle of the range 0.1-1.0 "
                                "cm^2 in %s; %s#multifidus" % (GRAY, ANDERSON, ANDERSON, DOC),
                                hill_source="attachments: %s and %s; max isometric force: 0.55 cm^2 (the middle of the "
                                "range 0.1-1.0 cm^2 in %s) times 0.30 MPa, as in the Apter variant; fibre length: the "
                                "musculotendon length mapped linearly from 2.0-6.9 cm onto the fascicle lengths 1.2-3.7 cm "
                                "of %s, the rest tendon; %s#multifidus" % (GRAY, ANDERSON, ANDERSON, ANDERSON, DOC)))
    return out


# --- writing ----------------------------------------------------------------------------------------

HEADER = """<?xml version="1.0"?>
<!-- GENERATED by models/tools/build_hcsm.py from models/sources/ (do not edit by hand; edit the
     script or its sources and run it again). %s
     Frame: x forward, y right, z down (SAE J211), origin that of HYOID's thorax frame; upright
     seated posture. Every value carries its source; docs/models.md explains the choices.
     Geometry and muscles derived from HYOID 1.2 (c) 2018 J. Mortensen, A. Vasavada, A. Merryweather,
     MIT licence (models/sources/hyoid/license_MIT.txt). -->
"""


def check_xml_text(lines):
    """Sources are free text: an '&' would make the file invalid XML."""
    bad = [ln for ln in lines if "&" in ln]
    if bad:
        raise SystemExit("unescaped '&' in: " + bad[0])


def write_base(M, path):
    lines = [HEADER % "Bodies, nodes and passive elements of the HCSM.", '<hsm version="1">',
             '  <model name="HCSM" source="HYOID 1.2 geometry with literature tissue data; %s">' % DOC]
    for b in M.order:
        d = M.bodies[b]
        lines.append('    <body name="%s" mass="%r" inertia="%s" position="%s" source="%s">' %
                     (b, d["mass"], " ".join("%.6g" % c for c in d["inertia"]), fmt(d["com"]), d["source"]))
        for n, p, src in M.nodes[b]:
            lines.append('      <node name="%s" position="%s" source="%s"/>' % (n, fmt(sub(p, d["com"])), src))
        lines.append("    </body>")
    lines += M.elements
    lines += ["  </model>", "</hsm>", ""]
    check_xml_text(lines)
    open(path, "w").write("\n".join(lines))


def write_muscles(ms, path, hill):
    what = ("The HCSM with its neck muscles as Hill-type elements (HYOID's Millard constants, rigid tendon)."
            if hill else "The HCSM with its neck muscles as Apter-Graessley elements (as HSM-PC).")
    lines = [HEADER % what, '<hsm version="1">', '  <include file="hcsm-base.xml"/>', "  <model>"]
    if hill:
        lines.append('    <muscle_material name="hyoid-hill" type="hill" source="%s; curves: docs/hill-muscle.md"/>' % HYOID)
    for m in ms:
        if hill:
            lines.append('    <muscle name="%s" path="%s" area="%.6g" material="hyoid-hill" max_isometric_force="%.6g" '
                         'optimal_fiber_length="%.6g" tendon_slack_length="%.6g" pennation="%.6g" control="postural" '
                         'reflex_gain="%g" reflex_velocity_gain="%g" source="%s; postural gains: %s#muscles"/>' %
                         (m["name"], m["path"], m["fmax"] / APTER_PEAK_STRESS, m["fmax"], m["lopt"], m["lts"], m["penn"],
                          HILL_GAIN, HILL_VELOCITY_GAIN, m["hill_source"], DOC))
        else:
            lines.append('    <muscle name="%s" path="%s" area="%.6g" control="postural" k2="%g" source="%s; postural gain: '
                         '%s#muscles"/>' % (m["name"], m["path"], m["fmax"] / APTER_PEAK_STRESS, POSTURAL_GAIN,
                                            m["source"], DOC))
    lines += ["  </model>", "</hsm>", ""]
    check_xml_text(lines)
    open(path, "w").write("\n".join(lines))


def chin_chest(M):
    """The chest as a sensor of the chin (docs/models.md#chin-chest): a plane fixed in T1 that pushes nothing
    (no chin-chest stiffness was found) and a limit that reports when a node passes it."""
    manubrium = M.pos["T1/stern_mast_r1"]  # HYOID: the sternocleidomastoid's sternal origin
    genial = mul(0.5, add(M.pos["Head/geniohyoid_r2"], M.pos["Head/geniohyoid_l2"]))  # on the mandible's symphysis
    M.node("Head", "chin", add(genial, (0.007, 0.0, 0.016)),
           "the skin under the chin, estimated: 7 mm ahead of and 16 mm below the geniohyoid's insertion (" + HYOID +
           "), for the symphysis below the genial tubercles and about 7 mm of soft tissue; " + DOC + "#chin-chest")
    x = manubrium[0] + 0.018
    top = manubrium[2] - 0.010
    corners = ((x, -0.03, top), (x, 0.03, top), (x, -0.03, top + 0.15))  # normal +x: forward
    M.add("plane", '    <plane name="chest" body="T1" p1="%s" p2="%s" p3="%s" stiffness="0" source="the skin over the '
          'manubrium, vertical in T1\'s axes: 18 mm (17.9 +- 8.9 mm of soft tissue in men, CT, digitalcommons.wayne.edu/'
          'som_srs/70) in front of the sternocleidomastoid\'s sternal origin (%s), from 10 mm above it (the sternal notch) '
          '15 cm down, 30 mm each side; stiffness 0: a sensor until a chin-chest stiffness is known, %s#chin-chest"/>'
          % (fmt(corners[0]), fmt(corners[1]), fmt(corners[2]), HYOID, DOC))
    M.add("limit", '    <limit element="chest" quantity="penetration" max="0" source="the chin (or another node) passes the '
          'skin of the chest: results after it are of a neck whose chin can pass through the chest, %s#chin-chest"/>' % DOC)


def main():
    check = "--check" in sys.argv[1:]
    fits = read_ligament_fits()
    M, joints, frames = build(fits, read_upper_ligaments(fits), read_calibration(), read_slack())
    ms = muscles(M) + multifidus(M)
    chin_chest(M)
    outputs = {"hcsm-base.xml": lambda p: write_base(M, p), "hcsm.xml": lambda p: write_muscles(ms, p, hill=False),
               "hcsm-hill.xml": lambda p: write_muscles(ms, p, hill=True)}
    stale = []
    for name, write in outputs.items():
        path = os.path.join(ROOT, "models", name)
        if not check:
            write(path)
            continue
        tmp = path + ".check"
        write(tmp)
        same = open(tmp).read() == (open(path).read() if os.path.exists(path) else None)
        os.remove(tmp)
        if not same:
            stale.append(name)
    if stale:
        print("build_hcsm.py --check: models/%s differ from what the sources give; run python3 "
              "models/tools/build_hcsm.py" % ", models/".join(stale), file=sys.stderr)
        return 1
    mass = sum(b["mass"] for b in M.bodies.values())
    print("bodies %d (%.4f kg), %s, muscles %d" % (len(M.bodies), mass,
          ", ".join("%s %d" % kv for kv in sorted(M.counts.items())), len(ms)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
