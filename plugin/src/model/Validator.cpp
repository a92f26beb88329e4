#include "hsm/model/Validator.h"

#include "hsm/output/NumberFormat.h"

#include "hsm/elements/MuscleSet.h"
#include "hsm/elements/HydrodynamicFacetSet.h"
#include "hsm/environment/PrescribedFrame.h"
#include "hsm/model/Builder.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <optional>
#include <map>
#include <set>

namespace hsm {
namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

std::string quoted(const char* kind, const std::string& name) { return std::string(kind) + " '" + name + "'"; }

std::string whereAt(const SourceLoc& l) { return l.file + ":" + std::to_string(l.line); }

/// R_MB for yaw-pitch-roll (body-fixed z-y-x) applied to a body-frame vector.
Vec3d rotateYPR(const Vec3d& yprDeg, const Vec3d& v)
{
    const double cy = std::cos(yprDeg[0] * kDegToRad), sy = std::sin(yprDeg[0] * kDegToRad);
    const double cp = std::cos(yprDeg[1] * kDegToRad), sp = std::sin(yprDeg[1] * kDegToRad);
    const double cr = std::cos(yprDeg[2] * kDegToRad), sr = std::sin(yprDeg[2] * kDegToRad);
    // R = Rz(y) * Ry(p) * Rx(r)
    const double R[3][3] = {{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                            {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
                            {-sp, cp * sr, cp * cr}};
    return {R[0][0] * v[0] + R[0][1] * v[1] + R[0][2] * v[2], R[1][0] * v[0] + R[1][1] * v[1] + R[1][2] * v[2],
            R[2][0] * v[0] + R[2][1] * v[1] + R[2][2] * v[2]};
}

/// Where each name of one kind was first defined.
using NameTable = std::map<std::string, SourceLoc>;

class Checker {
public:
    Checker(const Scenario& sc, Diagnostics& d) : sc_(sc), m_(sc.model), d_(d) {}

    void run()
    {
        bodies();
        fixedNodes();
        frames();
        welds();
        attachedMasses();
        nodeMotions();
        loads();
        planes();
        springs();
        discs();
        facets();
        muscles();
        loadCells();
        limits();
        constraints();
        simulation();
    }

private:
    void bodies()
    {
        if (m_.bodies.empty() && !sc_.incomplete) {
            const SourceLoc l = m_.loc.line ? m_.loc : SourceLoc{sc_.files.empty() ? "" : sc_.files[0], 0};
            d_.error(l, "", "the model has no bodies");
        }
        for (const auto& b : m_.bodies) {
            const std::string label = quoted("body", b.name);
            if (b.name.empty()) continue;  // reported by the reader
            if (b.name == "ground") d_.error(b.loc, label, "the name 'ground' is reserved for the fixed frame");
            if (b.name.find('/') != std::string::npos) d_.error(b.loc, label, "a body name must not contain '/'");
            auto [it, fresh] = bodyByName_.emplace(b.name, &b);
            if (!fresh) d_.error(b.loc, label, "duplicate body name (first defined at " + whereAt(it->second->loc) + ")");
            if (finite(b.inertia) && finite(b.products)) inertia(b, label);
            std::map<std::string, const NodeSpec*> nodes;
            for (const auto& n : b.nodes) {
                const std::string nl = quoted("node", b.name + "/" + n.name);
                if (n.name == "cm") d_.error(n.loc, nl, "the node name 'cm' is reserved for the centre of mass");
                if (n.name.find('/') != std::string::npos) d_.error(n.loc, nl, "a node name must not contain '/'");
                auto [nit, nfresh] = nodes.emplace(n.name, &n);
                if (!nfresh && !n.name.empty())
                    d_.error(n.loc, nl, "duplicate node name in body (first defined at " + whereAt(nit->second->loc) + ")");
            }
        }
    }

    void inertia(const BodySpec& b, const std::string& label)
    {
        const Vec3d p = principalMoments(b.inertia, b.products);
        const double scale = std::max({std::abs(p[0]), std::abs(p[1]), std::abs(p[2])});
        if (!(p[0] > 0)) {
            d_.error(b.loc, label, "inertia is not positive definite (principal moments " + str(p) + " kg m^2)");
            return;
        }
        // Each principal moment must not exceed the sum of the other two.
        if (p[2] > p[0] + p[1] + 1e-12 * scale)
            d_.error(b.loc, label, "inertia violates the triangle inequality: principal moments " + str(p) +
                                       " kg m^2, and " + num(p[2]) + " > " + num(p[0]) + " + " + num(p[1]));
    }

    void fixedNodes()
    {
        NameTable seen;
        for (const auto& f : m_.fixed_nodes) {
            firstUse(seen, f.name, f.loc, quoted("fixed_node", f.name), "fixed node");
        }
    }

    /// Resolves `ref`; reports what is wrong with it otherwise. Returns the body name or "" on failure.
    bool reference(const SourceLoc& loc, const std::string& label, const char* attr, const std::string& ref)
    {
        if (ref.empty()) return false;  // missing or malformed: reported by the reader
        const auto slash = ref.find('/');
        const std::string body = ref.substr(0, slash), node = ref.substr(slash + 1);
        if (body == "ground") {
            for (const auto& f : m_.fixed_nodes)
                if (f.name == node) return true;
            d_.error(loc, label, std::string("attribute '") + attr + "': there is no fixed node '" + node +
                                       "' (declare it as <fixed_node> in <environment>)");
            return false;
        }
        auto it = bodyByName_.find(body);
        if (it == bodyByName_.end()) {
            if (const FrameSpec* fr = frame(body)) {
                for (const auto& n : fr->nodes)
                    if (n.name == node) return true;
                d_.error(loc, label, std::string("attribute '") + attr + "': frame '" + body + "' has no node '" + node + "'");
                return false;
            }
            d_.error(loc, label, std::string("attribute '") + attr + "': unknown body '" + body + "'");
            return false;
        }
        if (node == "cm") return true;
        for (const auto& n : it->second->nodes)
            if (n.name == node) return true;
        d_.error(loc, label, std::string("attribute '") + attr + "': body '" + body + "' has no node '" + node + "'");
        return false;
    }

    /// Builds a forcing function to check it: its error, or its warnings, at the <forcing>'s line.
    template <class Make>
    void forcing(const std::optional<ForcingSpec>& f, Make&& make, bool motion = true)
    {
        if (!f || d_.hasErrorAt(f->loc)) return;
        try {
            const ForcingFunction ff = make();
            if (motion)
                for (const auto& w : ff.discontinuityWarnings()) d_.warning(f->loc, "<forcing>", w);
            for (const auto& w : ff.parameterWarnings()) d_.warning(f->loc, "<forcing>", w);
        } catch (const std::invalid_argument& e) {
            d_.error(f->loc, "<forcing>", e.what());
        }
    }

    void nonZero(const Vec3d& v, const SourceLoc& loc, const std::string& label, const char* attr)
    {
        if (std::isfinite(v[0]) && v[0] == 0 && v[1] == 0 && v[2] == 0)
            d_.error(loc, label, std::string("attribute '") + attr + "' is the zero vector");
    }

    /// A node reference that must be on a body (not ground, not a frame).
    void bodyNode(const SourceLoc& loc, const std::string& label, const std::string& ref)
    {
        if (ref.rfind("ground/", 0) == 0 || frame(ref.substr(0, ref.find('/'))))
            d_.error(loc, label, "attribute 'node': the node must be on a body");
        else if (!ref.empty())
            reference(loc, label, "node", ref);
    }

    /// Records `name` of a `kind` ("spring", ...); reports its second definition. True if it is the first.
    bool firstUse(NameTable& seen, const std::string& name, const SourceLoc& loc, const std::string& label, const char* kind)
    {
        auto [it, fresh] = seen.emplace(name, loc);
        if (!fresh && !name.empty())
            d_.error(loc, label, std::string("duplicate ") + kind + " name (first defined at " + whereAt(it->second) + ")");
        return fresh;
    }

    const FrameSpec* frame(const std::string& name) const
    {
        for (const auto& f : m_.frames)
            if (f.name == name) return &f;
        return nullptr;
    }

    void frames()
    {
        NameTable seen;
        for (const auto& f : m_.frames) {
            const std::string label = quoted("frame", f.name);
            firstUse(seen, f.name, f.loc, label, "frame");
            if (f.name == "ground" || bodyByName_.count(f.name))
                d_.error(f.loc, label, "the name '" + f.name + "' is already a body's (or the fixed frame's)");
            if (f.translations.empty()) {
                nonZero(f.direction, f.loc, label, "direction");
                forcing(f.forcing, [&] { return forcingFunctionOf(f); });
            }
            translations(f);
            if (f.rotation) nonZero(f.rotation_axis, f.rotation_loc, "<rotation>", "axis");
            forcing(f.rotation, [&] { return rotationFunctionOf(f); });
            std::set<std::string> nodes;
            for (const auto& n : f.nodes)
                if (!nodes.insert(n.name).second && !n.name.empty())
                    d_.error(n.loc, quoted("node", f.name + "/" + n.name), "duplicate node name in frame");
        }
    }

    /// A frame's <translation>s: each a valid motion, their directions linearly independent.
    void translations(const FrameSpec& f)
    {
        std::vector<SimTK::Vec3> directions;
        bool readable = true;
        for (const auto& t : f.translations) {
            nonZero(t.direction, t.loc, "<translation>", "direction");
            forcing(t.forcing, [&] { return forcingFunctionOf(t); });
            readable = readable && std::isfinite(t.direction[0] + t.direction[1] + t.direction[2]);
            directions.emplace_back(t.direction[0], t.direction[1], t.direction[2]);
        }
        if (!readable || f.translations.size() > 3) return;  // reported by the reader
        for (const auto& d : directions)
            if (d.normSqr() == 0) return;  // reported above
        const DependentTranslation dep = firstDependentTranslation(directions);
        if (dep.index < 0) return;
        const auto& t = f.translations;
        const std::string why = ": a frame's translations need linearly independent directions";
        if (dep.parallelTo >= 0)
            d_.error(t[dep.index].loc, "<translation>",
                     "attribute 'direction' is parallel to that of the <translation> at " + whereAt(t[dep.parallelTo].loc) + why);
        else
            d_.error(t[dep.index].loc, "<translation>",
                     "attribute 'direction' lies in the plane of the directions of the <translation>s at " + whereAt(t[0].loc) +
                         " and " + whereAt(t[1].loc) + why);
    }

    void muscles()
    {
        NameTable materials;
        for (const auto& mm : m_.muscle_materials)
            firstUse(materials, mm.name, mm.loc, quoted("muscle_material", mm.name), "material");
        NameTable seen;
        for (const auto& mu : m_.muscles) {
            const std::string label = quoted("muscle", mu.name);
            firstUse(seen, mu.name, mu.loc, label, "muscle");
            if (mu.material != "default" && !materials.count(mu.material))
                d_.error(mu.loc, label, "attribute 'material': there is no muscle_material '" + mu.material + "'");
            bool hill = false;
            for (const auto& mm : m_.muscle_materials) hill = hill || (mm.name == mu.material && mm.hill);
            for (const auto& [name, value] : hill ? mu.overrides : mu.hill_overrides)
                d_.error(mu.loc, label, "attribute '" + name + "' is " + (hill ? "an Apter-Graessley" : "a Hill-type") +
                                            " constant, but material '" + mu.material + "' is of type " + (hill ? "hill" : "apter"));
            for (const auto& mm : m_.muscle_materials) {
                if (mm.name != mu.material || !mm.hill) continue;
                const auto given = [](const std::vector<std::pair<std::string, double>>& v, const char* n) {
                    for (const auto& kv : v)
                        if (kv.first == n) return true;
                    return false;
                };
                for (const auto& d : hillParameterTable())
                    if (d.requiredForHill && !given(mm.hill_values, d.name) && !given(mu.hill_overrides, d.name))
                        d_.error(mu.loc, label, std::string("muscle_material '") + mm.name + "' is of type hill: attribute '" +
                                                    d.name + "' must be given (on the material or the muscle)");
                break;
            }
            bool ok = mu.path.size() >= 2;
            for (const auto& r : mu.path) {
                if (r.find('/') == std::string::npos) { ok = false; continue; }  // reported by the reader
                ok = reference(mu.loc, label, "path", r) && ok;
            }
            forcing(mu.stimulus_forcing, [&] { return stimulusFunctionOf(mu); }, false);
            for (size_t i = 1; i < mu.stimulus_table.size(); ++i)
                if (!(mu.stimulus_table[i].first > mu.stimulus_table[i - 1].first))
                    d_.error(mu.loc, label, "attribute 'stimulus_table': the times must increase");
            if (!ok) continue;
            for (size_t i = 1; i < mu.path.size(); ++i) {
                const auto a = initialNodePosition(m_, mu.path[i - 1]), b = initialNodePosition(m_, mu.path[i]);
                const double L = std::sqrt(sq((*b)[0] - (*a)[0]) + sq((*b)[1] - (*a)[1]) + sq((*b)[2] - (*a)[2]));
                if (L < 1e-12)
                    d_.error(mu.loc, label, "path nodes " + mu.path[i - 1] + " and " + mu.path[i] +
                                                " coincide in the initial pose, so that segment has no direction");
            }
        }
    }

    void nodeMotions()
    {
        NameTable seen;
        for (const auto& nm : m_.node_motions) {
            const std::string label = quoted("node_motion", nm.drive.name);
            firstUse(seen, nm.drive.name, nm.loc, label, "node_motion");
            bodyNode(nm.loc, label, nm.node);
            nonZero(nm.drive.direction, nm.loc, label, "direction");
            forcing(nm.drive.forcing, [&] { return forcingFunctionOf(nm.drive); });
            heldAgainst(nm, label);
        }
    }

    /// A node motion along a direction that a constraint of its body holds: the node's coordinate
    /// d . p is then fixed, so it cannot follow the forcing (the integrator would fail at the start).
    /// Decidable when the node moves with the centre of mass (the node is `cm`, or every rotation is
    /// held): the motion is impossible if d has no component along a free translation axis.
    void heldAgainst(const NodeMotionSpec& nm, const std::string& label)
    {
        const auto slash = nm.node.find('/');
        if (slash == std::string::npos) return;
        const std::string body = nm.node.substr(0, slash);
        const Vec3d& d = nm.drive.direction;
        for (const auto& c : m_.constraints) {
            if (c.body != body) continue;
            const bool translatesWithCm = nm.node.substr(slash + 1) == "cm" || (c.axes[3] && c.axes[4] && c.axes[5]);
            if (!translatesWithCm) continue;
            bool free = false;
            std::string held;
            static const char* names[3] = {"x", "y", "z"};
            for (int i = 0; i < 3; ++i) {
                if (c.axes[i]) held += std::string(held.empty() ? "" : " ") + names[i];
                else free = free || d[i] != 0;
            }
            if (!free && !held.empty())
                d_.error(nm.loc, label, "its direction " + num(d[0]) + " " + num(d[1]) + " " + num(d[2]) + " lies along the axes (" + held +
                                            ") that constraint '" + c.name + "' holds fixed for body '" + body +
                                            "', so the node cannot move as the forcing says");
        }
    }

    void loads()
    {
        NameTable seen;
        for (const auto& l : m_.loads) {
            const std::string label = quoted("load", l.name);
            firstUse(seen, l.name, l.loc, label, "load");
            bodyNode(l.loc, label, l.node);
            nonZero(l.direction, l.loc, label, "direction");
            forcing(l.forcing, [&] { return forcingFunctionOf(l); }, false);
        }
    }

    void attachedMasses()
    {
        NameTable seen;
        for (const auto& a : m_.attached_masses) {
            const std::string label = quoted("attached_mass", a.name);
            firstUse(seen, a.name, a.loc, label, "attached mass");
            if (!a.body.empty() && !bodyByName_.count(a.body))
                d_.error(a.loc, label, "is fixed to body '" + a.body + "', which does not exist");
            // Its central inertia m diag(k^2) must be one a rigid body can have (as a body's inertia).
            const double k2[3] = {a.gyration[0] * a.gyration[0], a.gyration[1] * a.gyration[1], a.gyration[2] * a.gyration[2]};
            static const char* axis[3] = {"kx", "ky", "kz"};
            for (int i = 0; i < 3; ++i) {
                const double other = k2[(i + 1) % 3] + k2[(i + 2) % 3];
                if (k2[i] > other * (1 + 1e-12))
                    d_.error(a.loc, label, std::string("attribute 'gyration': ") + axis[i] + "^2 = " + num(k2[i]) +
                                               " m^2 exceeds the sum of the other two (" + num(other) +
                                               " m^2); no rigid body has that inertia");
            }
        }
    }

    void welds()
    {
        NameTable seen;
        for (const auto& w : m_.welds) {
            const std::string label = quoted("weld", w.name);
            firstUse(seen, w.name, w.loc, label, "weld");
            if (!w.body.empty() && !bodyByName_.count(w.body))
                d_.error(w.loc, label, "welds body '" + w.body + "', which does not exist");
            if (!w.frame.empty() && !frame(w.frame)) d_.error(w.loc, label, "there is no frame '" + w.frame + "'");
            for (const auto& c : m_.constraints)
                if (c.body == w.body && !w.body.empty())
                    d_.error(w.loc, label, "body '" + w.body + "' is also held by constraint '" + c.name + "'; a weld fixes all its axes");
            // The builder makes a welded body a child of its frame: it has one parent.
            for (const auto& other : m_.welds) {
                if (&other == &w) break;
                if (other.body == w.body && !w.body.empty())
                    d_.error(w.loc, label, "body '" + w.body + "' is already welded by weld '" + other.name + "'");
            }
            // As for a locked axis: the input is not wrong, but it cannot be honoured.
            auto bit = bodyByName_.find(w.body);
            if (bit != bodyByName_.end()) {
                const BodySpec& b = *bit->second;
                const bool moving = b.velocity[0] != 0 || b.velocity[1] != 0 || b.velocity[2] != 0 ||
                                    b.angular_velocity[0] != 0 || b.angular_velocity[1] != 0 || b.angular_velocity[2] != 0;
                if (moving)
                    d_.warning(w.loc, label, "body '" + w.body + "' has an initial velocity, but it moves with frame '" +
                                                 w.frame + "'; its velocity and angular_velocity are ignored");
            }
        }
    }

    void planes()
    {
        NameTable seen;
        for (const auto& p : m_.planes) {
            const std::string label = quoted("plane", p.name);
            firstUse(seen, p.name, p.loc, label, "plane");
            if (!p.body.empty()) {
                if (!bodyByName_.count(p.body)) d_.error(p.loc, label, "attribute 'body': there is no body '" + p.body + "'");
            } else if (p.frame != "ground" && !frame(p.frame)) {
                d_.error(p.loc, label, "attribute 'frame': there is no frame '" + p.frame + "'");
            }
            const Vec3d e1{p.p2[0] - p.p1[0], p.p2[1] - p.p1[1], p.p2[2] - p.p1[2]};
            const Vec3d e2{p.p3[0] - p.p1[0], p.p3[1] - p.p1[1], p.p3[2] - p.p1[2]};
            const Vec3d n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
            const double nn = std::sqrt(sq(n[0]) + sq(n[1]) + sq(n[2]));
            if (!std::isfinite(nn)) continue;  // a corner could not be read
            if (!(nn > 0)) {
                d_.error(p.loc, label, "its corners p1, p2, p3 lie on one line, so it has no normal");
                continue;
            }
            // A node that starts inside the plane would be thrown out at the first step (spec 6.4).
            const double a11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2], a22 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
            const double a12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2], det = a11 * a22 - a12 * a12;
            for (const auto& b : m_.bodies) {
                if (b.name == p.body) continue;  // a body's own nodes do not touch the plane fixed in it
                for (const auto& nd : b.nodes) {
                    const auto pos = initialNodePosition(m_, b.name + "/" + nd.name);
                    if (!pos) continue;
                    const Vec3d r{(*pos)[0] - p.p1[0], (*pos)[1] - p.p1[1], (*pos)[2] - p.p1[2]};
                    const double x = -(r[0] * n[0] + r[1] * n[1] + r[2] * n[2]) / nn;
                    const double b1 = r[0] * e1[0] + r[1] * e1[1] + r[2] * e1[2], b2 = r[0] * e2[0] + r[1] * e2[1] + r[2] * e2[2];
                    const double s = (a22 * b1 - a12 * b2) / det, t = (a11 * b2 - a12 * b1) / det;
                    if (x > 0 && s >= 0 && s <= 1 && t >= 0 && t <= 1)
                        d_.error(p.loc, label, "node '" + nd.name + "' of body '" + b.name + "' starts " + num(x) +
                                                   " m inside the plane");
                }
            }
        }
    }

    void springs()
    {
        NameTable seen;
        for (const auto& s : m_.springs) {
            const std::string label = quoted("spring", s.name);
            const bool fresh = firstUse(seen, s.name, s.loc, label, "spring");
            const bool okFrom = reference(s.loc, label, "from", s.from);
            const bool okTo = reference(s.loc, label, "to", s.to);
            if (s.damping_ratio && s.damping_coefficient)
                d_.error(s.loc, label, "give either 'damping' (a ratio) or 'damping_coefficient' (N s/m), not both");
            if (s.slack_length && s.reference_strain)
                d_.error(s.loc, label, "give either 'slack_length' or 'reference_strain', not both");
            if (s.reference_strain && *s.reference_strain <= -1)
                d_.error(s.loc, label, "attribute 'reference_strain' must be greater than -1");
            if (s.damping_ramp && s.type == SpringType::Dual)
                d_.warning(s.loc, label, "'damping_ramp' has no effect on a dual spring");
            if (s.damping_ratio && *s.damping_ratio > 0 && s.k1 == 0)
                d_.warning(s.loc, label, "damping ratio with k1 = 0 gives no damping (c = 2 zeta sqrt(k1 m))");
            if (!fresh || !okFrom || !okTo) continue;
            const std::string bodyFrom = s.from.substr(0, s.from.find('/'));
            const std::string bodyTo = s.to.substr(0, s.to.find('/'));
            if (bodyFrom == bodyTo) {
                if (bodyFrom == "ground")
                    d_.error(s.loc, label, "both ends are fixed nodes: the spring would act on nothing");
                else
                    d_.warning(s.loc, label, "both ends are on body '" + bodyFrom + "': the spring has no effect");
            }
            const auto pa = initialNodePosition(m_, s.from), pb = initialNodePosition(m_, s.to);
            const double L = std::sqrt(sq((*pb)[0] - (*pa)[0]) + sq((*pb)[1] - (*pa)[1]) + sq((*pb)[2] - (*pa)[2]));
            if (L < 1e-12)  // false for NaN: an end whose position could not be read
                d_.error(s.loc, label, "zero-length spring: its ends " + s.from + " and " + s.to +
                                           " coincide in the initial pose, so its line of action is undefined");
        }
    }

    void discs()
    {
        NameTable seen;
        for (const auto& d : m_.discs) {
            const std::string label = quoted("disc", d.name);
            firstUse(seen, d.name, d.loc, label, "disc");
            if (d.axial_blend && !d.axial_tension)
                d_.error(d.loc, label, "attribute 'axial_blend': it blends 'axial' into 'axial_tension', which is not given");
            if (d.axial_compression_blend && !d.axial_compression)
                d_.error(d.loc, label,
                         "attribute 'axial_compression_blend': it blends 'axial' into 'axial_compression', which is not given");
            if (d.preload_factor && !d.preload_saturation)
                d_.error(d.loc, label, "attribute 'preload_factor': it needs 'preload_saturation', the compressive force at which it is reached");
            if (d.preload_saturation && !d.preload_factor)
                d_.error(d.loc, label, "attribute 'preload_saturation': it needs 'preload_factor'");
            if (d.rotation_stop_stiffness && !d.rotation_stop_positive && !d.rotation_stop_negative)
                d_.error(d.loc, label, "attribute 'rotation_stop_stiffness': it needs 'rotation_stop_positive' or "
                                       "'rotation_stop_negative' (or both), the rotations at which the stops begin");
            for (const auto& [attr, given] : {std::pair<const char*, bool>{"rotation_stop_positive", d.rotation_stop_positive.has_value()},
                                              {"rotation_stop_negative", d.rotation_stop_negative.has_value()},
                                              {"rotation_stop_blend", d.rotation_stop_blend.has_value()}})
                if (given && !d.rotation_stop_stiffness)
                    d_.error(d.loc, label, std::string("attribute '") + attr + "': it belongs to a stop, and 'rotation_stop_stiffness' is not given");
            if (d.preload_factor && *d.preload_factor < 1)
                d_.error(d.loc, label, "attribute 'preload_factor' is " + formatNumber(*d.preload_factor) +
                                           ": a compressive preload stiffens a disc, so the factor must be at least 1");
            bool ok = true;
            for (const auto& [attr, ref] : {std::pair<const char*, const std::string&>{"lower", d.lower}, {"upper", d.upper}}) {
                if (ref.rfind("ground/", 0) == 0 || frame(ref.substr(0, ref.find('/')))) {
                    d_.error(d.loc, label, std::string("attribute '") + attr + "': a disc joins two bodies, not a fixed node or frame");
                    ok = false;
                } else {
                    ok = reference(d.loc, label, attr, ref) && ok;
                }
            }
            if (!ok) continue;
            const std::string bl = d.lower.substr(0, d.lower.find('/')), bu = d.upper.substr(0, d.upper.find('/'));
            if (bl == bu) {
                d_.error(d.loc, label, "both endplates are on body '" + bl + "'");
                continue;
            }
            const auto pa = initialNodePosition(m_, d.lower), pb = initialNodePosition(m_, d.upper);
            const double L = std::sqrt(sq((*pb)[0] - (*pa)[0]) + sq((*pb)[1] - (*pa)[1]) + sq((*pb)[2] - (*pa)[2]));
            if (L < 1e-12) {  // false for NaN: a position that could not be read
                d_.error(d.loc, label, "zero-length disc: its endplates " + d.lower + " and " + d.upper +
                                           " coincide in the initial pose, so its axis is undefined");
                continue;
            }
            // The disc x axis is the mean of the bodies' x axes made normal to the disc axis.
            const Vec3d xl = rotateYPR(bodyByName_.at(bl)->orientation_deg, {1, 0, 0});
            const Vec3d xu = rotateYPR(bodyByName_.at(bu)->orientation_deg, {1, 0, 0});
            const Vec3d z{((*pb)[0] - (*pa)[0]) / L, ((*pb)[1] - (*pa)[1]) / L, ((*pb)[2] - (*pa)[2]) / L};
            Vec3d x{0.5 * (xl[0] + xu[0]), 0.5 * (xl[1] + xu[1]), 0.5 * (xl[2] + xu[2])};
            const double xz = x[0] * z[0] + x[1] * z[1] + x[2] * z[2];
            for (int k = 0; k < 3; ++k) x[k] -= xz * z[k];
            if (std::sqrt(sq(x[0]) + sq(x[1]) + sq(x[2])) < 1e-6)
                d_.error(d.loc, label, "the mean x axis of bodies '" + bl + "' and '" + bu +
                                           "' lies along the disc axis, so the disc frame is undefined");
        }
    }

    void facets()
    {
        NameTable seen;
        for (const auto& f : m_.facets) {
            const std::string label = quoted("facet", f.name);
            firstUse(seen, f.name, f.loc, label, "facet");
            if (f.lower[0].empty() || f.upper[0].empty()) continue;  // reported by the reader
            bool ok = true;
            std::string bodies[2];
            for (int side = 0; side < 2; ++side) {
                const auto& refs = side == 0 ? f.lower : f.upper;
                const char* attr = side == 0 ? "lower" : "upper";
                for (const auto& r : refs) {
                    if (r.rfind("ground/", 0) == 0 || frame(r.substr(0, r.find('/')))) {
                        d_.error(f.loc, label, std::string("attribute '") + attr + "': a facet joins two bodies, not fixed nodes or frames");
                        ok = false;
                        continue;
                    }
                    ok = reference(f.loc, label, attr, r) && ok;
                    const std::string b = r.substr(0, r.find('/'));
                    if (bodies[side].empty()) bodies[side] = b;
                    else if (b != bodies[side]) {
                        d_.error(f.loc, label, std::string("attribute '") + attr + "': the three nodes must be on one body, not on '" +
                                                   bodies[side] + "' and '" + b + "'");
                        ok = false;
                    }
                }
            }
            if (!ok) continue;
            if (bodies[0] == bodies[1]) {
                d_.error(f.loc, label, "both endplates are on body '" + bodies[0] + "'");
                continue;
            }
            if (f.instantaneous_modulus.has_value() != f.relaxation_time.has_value())
                d_.error(f.loc, label, f.instantaneous_modulus ? "'instantaneous_modulus' needs 'relaxation_time'"
                                                               : "'relaxation_time' needs 'instantaneous_modulus'");
            if (f.instantaneous_modulus && *f.instantaneous_modulus < f.bulk_modulus)
                d_.error(f.loc, label, "'instantaneous_modulus' (" + num(*f.instantaneous_modulus) +
                                           " Pa) is below 'bulk_modulus' (" + num(f.bulk_modulus) + " Pa)");
            SimTK::Vec3 x[6];
            bool finite = true;
            for (int n = 0; n < 6; ++n) {
                const Vec3d p = *initialNodePosition(m_, n < 3 ? f.lower[n] : f.upper[n - 3]);
                x[n] = SimTK::Vec3(p[0], p[1], p[2]);
                finite = finite && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
            }
            if (!finite) continue;
            const double V = std::abs(hsm::hydrodynamicFacetVolume(x));
            const double span = std::max((x[3] - x[0]).norm(), (x[1] - x[0]).norm());
            if (!(V > 1e-9 * span * span * span))
                d_.error(f.loc, label, "the facet has no volume in the initial pose (its nodes are coplanar or its "
                                       "plates degenerate), so its pressure is undefined");
        }
    }

    void loadCells()
    {
        NameTable seen;
        for (const auto& c : m_.load_cells) {
            const std::string label = quoted("load_cell", c.name);
            firstUse(seen, c.name, c.loc, label, "load cell");
            if (c.bodies.empty()) d_.error(c.loc, label, "attribute 'bodies' names no body");
            std::set<std::string> listed;
            for (const auto& b : c.bodies) {
                if (!bodyByName_.count(b))
                    d_.error(c.loc, label, "attribute 'bodies': unknown body '" + b + "'" +
                                               (b == "ground" || frame(b) ? " (a load cell weighs bodies, not ground or frames)" : ""));
                else if (!listed.insert(b).second)
                    d_.error(c.loc, label, "attribute 'bodies': body '" + b + "' is listed twice");
            }
            if (c.at.rfind("ground/", 0) == 0 || frame(c.at.substr(0, c.at.find('/'))))
                d_.error(c.loc, label, "attribute 'at': the node must be on a body (the cell frame is fixed in it)");
            else
                reference(c.loc, label, "at", c.at);
        }
    }

    /// Whether `element.quantity` names a channel: reports what is wrong with it under `label`.
    bool channelExists(const SourceLoc& loc, const std::string& label, const std::string& element, const std::string& quantity)
    {
        const std::optional<ElementKind> kind = elementKindOf(m_, element);
        if (!kind) {
            if (!element.empty()) d_.error(loc, label, "no element named '" + element + "'");
            return false;
        }
        const int errorsBefore = d_.numErrors();
            const std::string base = quantity.substr(0, quantity.find('.'));
            const std::string comp = quantity.find('.') == std::string::npos ? "" : quantity.substr(quantity.find('.') + 1);
            const auto& qs = channelQuantities(*kind);
            const auto comps = channelComponents(*kind, base);
            const auto join = [](const std::vector<std::string>& v) {
                std::string out;
                for (const auto& x : v) out += (out.empty() ? "" : " ") + x;
                return out;
            };
            if (std::find(qs.begin(), qs.end(), base) == qs.end())
                d_.error(loc, label, "a " + std::string(toString(*kind)) + " has no quantity '" + base + "' (it has: " + join(qs) + ")");
            else if (comps.empty() && !comp.empty())
                d_.error(loc, label, "quantity '" + base + "' of a " + toString(*kind) + " has no components");
            else if (!comps.empty() && std::find(comps.begin(), comps.end(), comp) == comps.end())
            {
                std::string choices;
                for (size_t i = 0; i < comps.size(); ++i)
                    choices += (i == 0 ? "" : i + 1 == comps.size() ? " or " : ", ") + base + "." + comps[i];
                d_.error(loc, label, "quantity '" + base + "' has components: give " + choices);
            }
        return d_.numErrors() == errorsBefore;
    }

    void limits()
    {
        for (const auto& l : m_.limits) {
            const std::string label = "<limit " + l.element + "." + l.quantity + ">";
            if (!channelExists(l.loc, label, l.element, l.quantity)) continue;
            if (!l.min && !l.max) d_.error(l.loc, label, "give min, max or both");
            else if (l.min && l.max && *l.min >= *l.max)  // false for a NaN: a malformed value, already reported
                d_.error(l.loc, label, "min " + num(*l.min) + " is not below max " + num(*l.max));
        }
    }

    void constraints()
    {
        NameTable seen;
        static const char* axisNames[6] = {"x", "y", "z", "rx", "ry", "rz"};
        std::map<std::string, std::array<bool, 6>> lockedByBody;
        for (const auto& c : m_.constraints) {
            const std::string label = quoted("constraint", c.name);
            firstUse(seen, c.name, c.loc, label, "constraint");
            if (c.body.empty()) continue;
            auto bit = bodyByName_.find(c.body);
            if (bit == bodyByName_.end()) {
                d_.error(c.loc, label, "constrains body '" + c.body + "', which does not exist");
                continue;
            }
            auto& locked = lockedByBody[c.body];
            const BodySpec& b = *bit->second;
            for (int i = 0; i < 6; ++i) {
                if (!c.axes[i]) continue;
                if (locked[i])
                    d_.warning(c.loc, label, std::string("axis ") + axisNames[i] + " of body '" + c.body +
                                                 "' is already constrained");
                locked[i] = true;
                const double v = i < 3 ? b.velocity[i] : b.angular_velocity[i - 3];
                if (v != 0)
                    d_.warning(c.loc, label, std::string("body '") + c.body + "' has an initial " +
                                                 (i < 3 ? "velocity along" : "angular velocity about") + " the locked axis " +
                                                 axisNames[i] + "; it is set to zero");
            }
        }
    }

    void simulation()
    {
        const SimulationSpec& s = sc_.simulation;
        if (!s.present) return;
        const std::string label = "<simulation>";
        if (std::isfinite(s.start) && std::isfinite(s.end) && std::isfinite(s.print_interval)) {
            if (!(s.end > s.start))
                d_.error(s.loc, label, "end time " + num(s.end) + " s is not after start time " + num(s.start) + " s");
            else if (s.print_interval > s.end - s.start)
                d_.error(s.loc, label, "print_interval " + num(s.print_interval) + " s is longer than the run (" +
                                           num(s.end - s.start) + " s)");
        }
        // Both bounds apply to every step, so a minimum above the maximum has no meaning (the
        // integrators would silently use one of them).
        if (s.min_step && s.max_step && std::isfinite(*s.min_step) && std::isfinite(*s.max_step) && *s.min_step > *s.max_step)
            d_.error(s.loc, label, "min_step " + num(*s.min_step) + " s is larger than max_step " + num(*s.max_step) + " s");
        // Simbody's integrators have their own step control; a step_control there would be ignored.
        if (s.step_control && s.integrator != IntegratorKind::RungeKuttaMerson)
            d_.error(s.loc, label, std::string("step_control applies only to integrator rk-merson, not ") + toString(s.integrator));
        // Only hsm's own stepper has a dense output; Simbody's integrators stop at every row.
        if (s.rows == RowTiming::Interpolated && s.integrator != IntegratorKind::RungeKuttaMerson)
            d_.error(s.loc, label, std::string("rows=\"interpolated\" needs integrator rk-merson, not ") + toString(s.integrator) +
                                       " (whose rows are exact stops)");
        for (const auto& o : s.outputs) {
            const auto& known = channelQuantities(o.kind);
            const std::set<std::string> allowed(known.begin(), known.end());
            const std::string ol = std::string("<output element=\"") + toString(o.kind) + "\">";
            for (const auto& q : o.quantities)
                if (!allowed.count(q))
                    d_.error(o.loc, ol, "unknown quantity '" + q + "' for a " + toString(o.kind));
            for (const auto& n : o.names) {
                bool found = false;
                if (o.kind == ElementKind::Body)
                    found = bodyByName_.count(n) > 0;
                else if (o.kind == ElementKind::Spring)
                    for (const auto& sp : m_.springs) found = found || sp.name == n;
                else if (o.kind == ElementKind::Disc)
                    for (const auto& dc : m_.discs) found = found || dc.name == n;
                else if (o.kind == ElementKind::Facet)
                    for (const auto& fc : m_.facets) found = found || fc.name == n;
                else if (o.kind == ElementKind::Plane)
                    for (const auto& pl : m_.planes) found = found || pl.name == n;
                else if (o.kind == ElementKind::Frame)
                    found = frame(n) != nullptr;
                else if (o.kind == ElementKind::LoadCell)
                    for (const auto& lc : m_.load_cells) found = found || lc.name == n;
                else
                    for (const auto& mu : m_.muscles) found = found || mu.name == n;
                if (!found) d_.error(o.loc, ol, "no " + std::string(toString(o.kind)) + " named '" + n + "'");
            }
        }
        std::set<std::string> corridorChannels;
        for (const auto& c : s.corridors) {
            const std::string cl = "<corridor " + c.channel() + ">";
            if (channelExists(c.loc, cl, c.element, c.quantity) && !corridorChannels.insert(c.channel()).second)
                d_.error(c.loc, cl, "a second corridor for channel '" + c.channel() + "'");
        }
    }

    static double sq(double x) { return x * x; }
    static bool finite(const Vec3d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
    static std::string num(double x) { return formatNumber(x); }
    static std::string str(const Vec3d& v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }

    const Scenario& sc_;
    const ModelSpec& m_;
    Diagnostics& d_;
    std::map<std::string, const BodySpec*> bodyByName_;
};

}  // namespace

Vec3d principalMoments(const Vec3d& m, const Vec3d& p)
{
    Eigen::Matrix3d I;
    I << m[0], p[0], p[1], p[0], m[1], p[2], p[1], p[2], m[2];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I, Eigen::EigenvaluesOnly);
    const auto& e = es.eigenvalues();
    return {e[0], e[1], e[2]};
}

std::optional<Vec3d> initialNodePosition(const ModelSpec& model, const std::string& ref)
{
    const auto slash = ref.find('/');
    if (slash == std::string::npos) return std::nullopt;
    const std::string body = ref.substr(0, slash), node = ref.substr(slash + 1);
    if (body == "ground") {
        for (const auto& f : model.fixed_nodes)
            if (f.name == node) return f.position;
        return std::nullopt;
    }
    for (const auto& f : model.frames) {
        if (f.name != body) continue;
        for (const auto& n : f.nodes)
            if (n.name == node) return n.position;
        return std::nullopt;
    }
    for (const auto& b : model.bodies) {
        if (b.name != body) continue;
        const NodeSpec* n = nullptr;
        for (const auto& c : b.nodes)
            if (c.name == node) n = &c;
        if (!n && node != "cm") return std::nullopt;
        const Vec3d local = n ? n->position : Vec3d{0, 0, 0};
        const Vec3d r = rotateYPR(b.orientation_deg, local);
        return Vec3d{b.position[0] + r[0], b.position[1] + r[1], b.position[2] + r[2]};
    }
    return std::nullopt;
}

void validateScenario(const Scenario& scenario, Diagnostics& diags) { Checker(scenario, diags).run(); }

}  // namespace hsm
