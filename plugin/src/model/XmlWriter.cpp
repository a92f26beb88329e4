#include "hsm/model/XmlWriter.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace hsm {

std::string exactNumber(double x)
{
    char buf[40];
    if (x == 0) return "0";  // -0 too: no quantity here depends on the sign of a zero
    if (std::fabs(x) < 1e15 && std::floor(x) == x) {  // whole numbers as "800", not "8e+02"
        std::snprintf(buf, sizeof buf, "%.0f", x);
        return buf;
    }
    for (int digits = 1; digits <= 17; ++digits) {
        std::snprintf(buf, sizeof buf, "%.*g", digits, x);
        if (std::strtod(buf, nullptr) == x) break;
    }
    return buf;
}

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

std::string vec3(const Vec3d& v) { return exactNumber(v[0]) + " " + exactNumber(v[1]) + " " + exactNumber(v[2]); }

void set(XMLElement* e, const char* name, const std::string& value) { e->SetAttribute(name, value.c_str()); }
void set(XMLElement* e, const char* name, double value) { set(e, name, exactNumber(value)); }

/// A list of node references as the reader splits it: by spaces, or by `;` when a name has a space.
std::string nodeRefs(const std::vector<std::string>& refs)
{
    bool spaced = false;
    for (const auto& r : refs) spaced = spaced || r.find(' ') != std::string::npos;
    std::string out;
    for (const auto& r : refs) {
        if (r.find(';') != std::string::npos || r.empty())
            throw std::invalid_argument("the XML writer cannot write the node reference '" + r + "' in a list; nothing was written");
        out += (out.empty() ? "" : spaced ? "; " : " ") + r;
    }
    return out;
}

std::string vec2(const std::array<double, 2>& v) { return exactNumber(v[0]) + " " + exactNumber(v[1]); }

void addSpring(XMLElement* parent, const SpringSpec& s)
{
    XMLElement* e = parent->InsertNewChildElement("spring");
    set(e, "name", s.name);
    set(e, "type", toString(s.type));
    set(e, "from", s.from);
    set(e, "to", s.to);
    set(e, "k1", s.k1);
    set(e, "k2", s.k2);
    if (s.damping_ratio) set(e, "damping", *s.damping_ratio);
    if (s.damping_coefficient) set(e, "damping_coefficient", *s.damping_coefficient);
    if (s.slack_length) set(e, "slack_length", *s.slack_length);
    if (s.reference_strain) set(e, "reference_strain", *s.reference_strain);
    if (s.damping_ramp) set(e, "damping_ramp", *s.damping_ramp);
    if (!s.source.empty()) set(e, "source", s.source);
}

/// A <forcing> with every attribute the Spec holds; a user table is written inline (already filtered,
/// so without `cfc`), which reads back to the same pairs.
void addForcing(XMLElement* parent, const ForcingSpec& f)
{
    XMLElement* e = parent->InsertNewChildElement("forcing");
    set(e, "shape", f.shape);
    if (!f.type.empty()) set(e, "type", f.type);  // none for loads
    set(e, "begin", f.begin);
    if (f.hasEnd) set(e, "end", f.end);
    if (f.hasPeak) set(e, "peak", f.peak);
    set(e, "offset", f.offset);
    set(e, "amplitude", f.amplitude);
    if (!f.table.empty()) {
        std::string t;
        for (const auto& [time, v] : f.table) t += (t.empty() ? "" : "; ") + exactNumber(time) + " " + exactNumber(v);
        set(e, "table", t);
    }
    set(e, "extrapolation", f.hold ? "hold" : "zero");
}

void addNodes(XMLElement* parent, const std::vector<NodeSpec>& nodes)
{
    for (const NodeSpec& n : nodes) {
        XMLElement* ne = parent->InsertNewChildElement("node");
        set(ne, "name", n.name);
        set(ne, "position", vec3(n.position));
    }
}

void addFrame(XMLElement* env, const FrameSpec& f)
{
    XMLElement* e = env->InsertNewChildElement("frame");
    set(e, "name", f.name);
    if (f.translations.empty()) {  // the reader refuses both
        set(e, "direction", vec3(f.direction));
        set(e, "velocity", f.velocity);
        if (f.forcing) addForcing(e, *f.forcing);
    }
    for (const TranslationSpec& t : f.translations) {
        XMLElement* te = e->InsertNewChildElement("translation");
        set(te, "direction", vec3(t.direction));
        set(te, "velocity", t.velocity);
        if (t.forcing) addForcing(te, *t.forcing);
    }
    if (f.rotation) {
        XMLElement* re = e->InsertNewChildElement("rotation");
        set(re, "axis", vec3(f.rotation_axis));
        set(re, "center", vec3(f.rotation_center));
        addForcing(re, *f.rotation);
    }
    addNodes(e, f.nodes);
}

void addPlane(XMLElement* parent, const PlaneSpec& p)
{
    XMLElement* e = parent->InsertNewChildElement("plane");
    set(e, "name", p.name);
    if (!p.body.empty()) set(e, "body", p.body);
    else set(e, "frame", p.frame);
    set(e, "p1", vec3(p.p1));
    set(e, "p2", vec3(p.p2));
    set(e, "p3", vec3(p.p3));
    set(e, "stiffness", p.stiffness);
    set(e, "damping", p.damping);
    set(e, "onset", p.onset);
    set(e, "friction", p.friction);
    set(e, "slip_velocity", p.slip_velocity);
    if (!p.source.empty()) set(e, "source", p.source);
}

void addModel(XMLElement* root, const Scenario& sc)
{
    const ModelSpec& m = sc.model;
    XMLElement* model = root->InsertNewChildElement("model");
    if (!m.name.empty()) set(model, "name", m.name);
    for (const BodySpec& b : m.bodies) {
        XMLElement* e = model->InsertNewChildElement("body");
        set(e, "name", b.name);
        set(e, "mass", b.mass);
        set(e, "inertia", vec3(b.inertia));
        set(e, "products", vec3(b.products));
        set(e, "position", vec3(b.position));
        set(e, "orientation", vec3(b.orientation_deg));
        set(e, "velocity", vec3(b.velocity));
        set(e, "angular_velocity", vec3(b.angular_velocity));
        if (!b.source.empty()) set(e, "source", b.source);
        addNodes(e, b.nodes);
    }
    for (const AttachedMassSpec& a : m.attached_masses) {
        XMLElement* e = model->InsertNewChildElement("attached_mass");
        set(e, "name", a.name);
        set(e, "body", a.body);
        set(e, "mass", a.mass);
        set(e, "com", vec3(a.com));
        set(e, "gyration", vec3(a.gyration));
        if (!a.source.empty()) set(e, "source", a.source);
    }
    for (const SpringSpec& s : m.springs)
        if (!s.in_environment) addSpring(model, s);
    for (const DiscSpec& d : m.discs) {
        XMLElement* e = model->InsertNewChildElement("disc");
        set(e, "name", d.name);
        set(e, "lower", d.lower);
        set(e, "upper", d.upper);
        set(e, "type", d.type == DiscType::Rib ? "rib" : "disc");
        set(e, "axial", d.axial);
        if (d.axial_tension) set(e, "axial_tension", *d.axial_tension);
        if (d.axial_blend) set(e, "axial_blend", *d.axial_blend);
        if (d.axial_compression) set(e, "axial_compression", *d.axial_compression);
        if (d.axial_compression_blend) set(e, "axial_compression_blend", *d.axial_compression_blend);
        if (d.preload_factor) set(e, "preload_factor", *d.preload_factor);
        if (d.preload_saturation) set(e, "preload_saturation", *d.preload_saturation);
        set(e, "bending", vec2(d.bending));
        set(e, "torsion", d.torsion);
        set(e, "shear", vec2(d.shear));
        set(e, "rotation_cubic", vec3(d.rotation_cubic));
        if (d.rotation_stop_stiffness) set(e, "rotation_stop_stiffness", vec3(*d.rotation_stop_stiffness));
        if (d.rotation_stop_positive) set(e, "rotation_stop_positive", vec3(*d.rotation_stop_positive));
        if (d.rotation_stop_negative) set(e, "rotation_stop_negative", vec3(*d.rotation_stop_negative));
        if (d.rotation_stop_blend) set(e, "rotation_stop_blend", *d.rotation_stop_blend);
        set(e, "damping", vec2(d.damping));
        if (d.shear_damping) set(e, "shear_damping", *d.shear_damping);
        if (!d.source.empty()) set(e, "source", d.source);
    }
    for (const FacetSpec& f : m.facets) {
        XMLElement* e = model->InsertNewChildElement("facet");
        set(e, "name", f.name);
        set(e, "lower", nodeRefs({f.lower.begin(), f.lower.end()}));
        set(e, "upper", nodeRefs({f.upper.begin(), f.upper.end()}));
        set(e, "bulk_modulus", f.bulk_modulus);
        set(e, "damping", f.damping);
        set(e, "force_model", f.centroid_line ? "centroid-line" : "virtual-work");
        set(e, "pressure_law", f.hyperbolic ? "hyperbolic" : "linear");
        if (f.instantaneous_modulus) set(e, "instantaneous_modulus", *f.instantaneous_modulus);
        if (f.relaxation_time) set(e, "relaxation_time", *f.relaxation_time);
        if (!f.source.empty()) set(e, "source", f.source);
    }
    for (const MuscleMaterialSpec& mm : m.muscle_materials) {
        XMLElement* e = model->InsertNewChildElement("muscle_material");
        set(e, "name", mm.name);
        set(e, "type", mm.hill ? "hill" : "apter");
        // The reader fills in every constant of the material's own type and refuses the other type's.
        if (mm.hill)
            for (const auto& [n, v] : mm.hill_values) set(e, n.c_str(), v);
        else
            for (const auto& [n, v] : mm.values) set(e, n.c_str(), v);
        if (!mm.source.empty()) set(e, "source", mm.source);
    }
    for (const MuscleSpec& mu : m.muscles) {
        XMLElement* e = model->InsertNewChildElement("muscle");
        set(e, "name", mu.name);
        set(e, "path", nodeRefs(mu.path));
        set(e, "area", mu.area);
        set(e, "material", mu.material);
        if (!mu.stimulus_table.empty()) {
            std::string t;
            for (const auto& [time, v] : mu.stimulus_table) t += (t.empty() ? "" : "; ") + exactNumber(time) + " " + exactNumber(v);
            set(e, "stimulus_table", t);
        } else if (!mu.stimulus_forcing) {
            set(e, "stimulus", mu.stimulus);  // the reader takes one of stimulus, stimulus_table, <forcing>
        }
        set(e, "passive", mu.passive ? "true" : "false");
        set(e, "control", mu.postural ? "postural" : "reflex");
        if (mu.latency) set(e, "latency", *mu.latency);
        for (const auto& [n, v] : mu.overrides) set(e, n.c_str(), v);
        for (const auto& [n, v] : mu.hill_overrides) set(e, n.c_str(), v);
        if (!mu.source.empty()) set(e, "source", mu.source);
        if (mu.stimulus_forcing) addForcing(e, *mu.stimulus_forcing);
    }
    for (const LoadCellSpec& c : m.load_cells) {
        XMLElement* e = model->InsertNewChildElement("load_cell");
        set(e, "name", c.name);
        std::string bodies;
        for (const auto& b : c.bodies) {
            if (b.find(' ') != std::string::npos)
                throw std::invalid_argument("the XML writer cannot write load cell '" + c.name + "': its body '" + b +
                                            "' has a space in its name (`bodies` is a list of words); nothing was written");
            bodies += (bodies.empty() ? "" : " ") + b;
        }
        set(e, "bodies", bodies);
        set(e, "at", c.at);
        set(e, "orientation", vec3(c.orientation_deg));
        if (!c.source.empty()) set(e, "source", c.source);
    }
    for (const PlaneSpec& p : m.planes)
        if (p.in_model) addPlane(model, p);
    for (const LimitSpec& l : m.limits) {
        XMLElement* e = model->InsertNewChildElement("limit");
        set(e, "element", l.element);
        set(e, "quantity", l.quantity);
        if (l.min) set(e, "min", *l.min);
        if (l.max) set(e, "max", *l.max);
        if (!l.source.empty()) set(e, "source", l.source);
    }
}

void addEnvironment(XMLElement* root, const Scenario& sc)
{
    const ModelSpec& m = sc.model;
    XMLElement* env = root->InsertNewChildElement("environment");
    for (const FixedNodeSpec& f : m.fixed_nodes) {
        XMLElement* e = env->InsertNewChildElement("fixed_node");
        set(e, "name", f.name);
        set(e, "position", vec3(f.position));
    }
    // Frames first and planes with `frame=` (never a plane's own <forcing>), so the frames read back
    // in the same order whatever planes own them.
    for (const FrameSpec& f : m.frames) addFrame(env, f);
    for (const SpringSpec& s : m.springs)
        if (s.in_environment) addSpring(env, s);
    for (const PlaneSpec& p : m.planes)
        if (!p.in_model) addPlane(env, p);
    for (const WeldSpec& w : m.welds) {
        XMLElement* e = env->InsertNewChildElement("weld");
        set(e, "name", w.name);
        set(e, "body", w.body);
        set(e, "frame", w.frame);
    }
    for (const NodeMotionSpec& nm : m.node_motions) {
        XMLElement* e = env->InsertNewChildElement("node_motion");
        set(e, "name", nm.drive.name);
        set(e, "node", nm.node);
        set(e, "direction", vec3(nm.drive.direction));
        set(e, "velocity", nm.drive.velocity);
        if (nm.drive.forcing) addForcing(e, *nm.drive.forcing);
    }
    for (const LoadSpec& l : m.loads) {
        XMLElement* e = env->InsertNewChildElement("load");
        set(e, "name", l.name);
        set(e, "node", l.node);
        set(e, "direction", vec3(l.direction));
        set(e, "kind", l.moment ? "moment" : "force");
        if (l.forcing) addForcing(e, *l.forcing);
    }
    static const char* axisNames[6] = {"x", "y", "z", "rx", "ry", "rz"};
    for (const ConstraintSpec& c : sc.model.constraints) {
        XMLElement* e = env->InsertNewChildElement("constraint");
        set(e, "name", c.name);
        set(e, "body", c.body);
        std::string axes;
        for (int i = 0; i < 6; ++i)
            if (c.axes[i]) axes += std::string(axes.empty() ? "" : " ") + axisNames[i];
        set(e, "axes", axes);
    }
}

void addSimulation(XMLElement* root, const SimulationSpec& s)
{
    XMLElement* e = root->InsertNewChildElement("simulation");
    set(e, "start", s.start);
    set(e, "end", s.end);
    set(e, "print_interval", s.print_interval);
    set(e, "accuracy", s.accuracy);
    set(e, "integrator", toString(s.integrator));
    if (s.step_control) set(e, "step_control", toString(*s.step_control));
    if (s.rows) set(e, "rows", toString(*s.rows));
    if (s.max_step) set(e, "max_step", *s.max_step);
    if (s.min_step) set(e, "min_step", *s.min_step);
    set(e, "units", s.units == OutputUnits::English ? "English" : "SI");
    if (!s.initial_state.empty()) set(e, "initial_state", s.initial_state);
    XMLElement* g = e->InsertNewChildElement("gravity");
    set(g, "g", s.gravity_g);
    set(g, "direction", vec3(s.gravity_direction));
    XMLElement* st = e->InsertNewChildElement("settle");
    set(st, "method", s.settle.method == SettleMethod::Static ? "static" : "dynamic");
    set(st, "max_time", s.settle.max_time);
    set(st, "kinetic_energy", s.settle.kinetic_energy);
    set(st, "speed", s.settle.speed);
    set(st, "hold", s.settle.hold);
    for (const OutputRequest& o : s.outputs) {
        XMLElement* oe = e->InsertNewChildElement("output");
        set(oe, "element", toString(o.kind));
        std::string q, n;
        for (const auto& w : o.quantities) q += (q.empty() ? "" : " ") + w;
        for (const auto& w : o.names) n += (n.empty() ? "" : ";") + w;
        if (!q.empty()) set(oe, "quantities", q);  // absent: every quantity
        set(oe, "names", n.empty() ? std::string("*") : n);
    }
}

std::string print(XMLDocument& doc)
{
    tinyxml2::XMLPrinter printer;
    doc.Print(&printer);
    return printer.CStr();
}

XMLElement* newDocument(XMLDocument& doc)
{
    doc.InsertEndChild(doc.NewDeclaration());
    XMLElement* root = doc.NewElement("hsm");
    root->SetAttribute("version", "1");
    doc.InsertEndChild(root);
    return root;
}

}  // namespace

std::string writeModelXml(const Scenario& scenario)
{
    XMLDocument doc;
    addModel(newDocument(doc), scenario);
    return print(doc);
}

std::string writeEnvironmentXml(const Scenario& scenario)
{
    XMLDocument doc;
    addEnvironment(newDocument(doc), scenario);
    return print(doc);
}

std::string writeSimulationXml(const Scenario& scenario, const std::string& modelFile, const std::string& environmentFile)
{
    XMLDocument doc;
    XMLElement* root = newDocument(doc);
    for (const std::string& f : {modelFile, environmentFile})
        if (!f.empty()) set(root->InsertNewChildElement("include"), "file", f);
    addSimulation(root, scenario.simulation);
    return print(doc);
}

std::string writeScenarioXml(const Scenario& scenario)
{
    XMLDocument doc;
    XMLElement* root = newDocument(doc);
    addModel(root, scenario);
    addEnvironment(root, scenario);
    if (scenario.simulation.present) addSimulation(root, scenario.simulation);
    return print(doc);
}

}  // namespace hsm
