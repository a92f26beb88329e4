#include "hsm/model/XmlReader.h"

#include "hsm/elements/MuscleSet.h"
#include "hsm/analysis/CfcFilter.h"
#include "hsm/analysis/CsvTable.h"
#include "hsm/environment/ForcingFunction.h"
#include "hsm/model/Schema.h"
#include "hsm/model/Validator.h"
#include "hsm/output/NumberFormat.h"
#include "XmlAttributes.h"

#include <tinyxml2.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

namespace hsm {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;

using namespace xml_detail;

SpringType springType(const std::string& t)
{
    if (t == "tension") return SpringType::Tension;
    if (t == "compression") return SpringType::Compression;
    return SpringType::Dual;
}

IntegratorKind integrator(const std::string& t)
{
    static const std::map<std::string, IntegratorKind> m = {
        {"rk-merson", IntegratorKind::RungeKuttaMerson}, {"rk-merson-simbody", IntegratorKind::RungeKuttaMersonSimbody},
        {"rk-feldberg", IntegratorKind::RungeKuttaFeldberg},
        {"rk3", IntegratorKind::RungeKutta3},           {"cpodes-bdf", IntegratorKind::CPodesBDF},
        {"verlet", IntegratorKind::Verlet},             {"semi-explicit-euler2", IntegratorKind::SemiExplicitEuler2}};
    auto it = m.find(t);
    return it == m.end() ? IntegratorKind::RungeKuttaMerson : it->second;
}

class Reader {
public:
    Reader(Scenario& sc, Diagnostics& diags, const ReadOptions& options = {})
        : sc_(sc), diags_(diags), options_(options), matches_(options.overrides.size())
    {
    }

    /// After the last file: each override must have matched exactly one element.
    void checkOverrides()
    {
        std::string files;
        for (const auto& f : sc_.files) files += (files.empty() ? "" : ", ") + f;
        for (size_t i = 0; i < options_.overrides.size(); ++i) {
            const AttributeOverride& o = options_.overrides[i];
            const std::string what = "<" + o.element + (o.name.empty() ? "" : " name=\"" + o.name + "\"") + "> attribute '" +
                                     o.attribute + "': ";
            const OverrideTarget target = resolveOverrideTarget(o.element, o.attribute);
            if (!target.error.empty()) {
                diags_.error(o.loc, "<parameter>", what + target.error);
                continue;
            }
            if (sc_.incomplete && matches_[i].empty()) continue;  // a file could not be read: it may hold the element
            if (matches_[i].empty()) {
                diags_.error(o.loc, "<parameter>", what + "no such element in the scenario (files read: " + files + ")");
            } else if (matches_[i].size() > 1) {
                std::string where;
                for (const auto& l : matches_[i]) where += (where.empty() ? "" : ", ") + l.file + ":" + std::to_string(l.line);
                diags_.error(o.loc, "<parameter>", what + "matches " + std::to_string(matches_[i].size()) + " elements (" + where +
                                                       "); name one as Parent/name");
            }
        }
    }

    /// Whether the element at `loc` had `attribute` overridden, and by which override.
    const AttributeOverride* overrideAt(const SourceLoc& loc, const std::string& message) const
    {
        for (const auto& [l, i] : applied_) {
            const AttributeOverride& o = options_.overrides[i];
            const std::string name = resolveOverrideTarget(o.element, o.attribute).attribute;
            if (l.file == loc.file && l.line == loc.line && message.find("attribute '" + name + "'") != std::string::npos)
                return &o;
        }
        return nullptr;
    }

    void readFile(const std::string& path, const SourceLoc& includedFrom)
    {
        std::string canon;
        std::error_code ec;
        canon = fs::weakly_canonical(fs::path(path), ec).string();
        if (ec) canon = path;
        if (active_.count(canon)) {
            diags_.error(includedFrom, "<include>", "file '" + path + "' includes itself (directly or indirectly)");
            sc_.incomplete = true;
            return;
        }
        tinyxml2::XMLDocument doc;
        const auto rc = doc.LoadFile(path.c_str());
        if (rc == tinyxml2::XML_ERROR_FILE_NOT_FOUND || rc == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
            rc == tinyxml2::XML_ERROR_FILE_READ_ERROR) {
            sc_.incomplete = true;
            diags_.error(includedFrom.file.empty() ? SourceLoc{path, 0} : includedFrom,
                         includedFrom.file.empty() ? "" : "<include>", "cannot open file '" + path + "'");
            return;
        }
        sc_.files.push_back(path);
        applyOverrides(doc, path);
        active_.insert(canon);
        readDocument(doc, path, fs::path(path).parent_path().string());
        active_.erase(canon);
    }

    void readText(const std::string& xml, const std::string& name, const std::string& baseDir)
    {
        tinyxml2::XMLDocument doc;
        doc.Parse(xml.c_str(), xml.size());
        sc_.files.push_back(name);
        applyOverrides(doc, name);
        readDocument(doc, name, baseDir);
    }

private:
    /// Writes the overrides into the parsed document, before anything of it is read.
    void applyOverrides(tinyxml2::XMLDocument& doc, const std::string& file)
    {
        if (options_.overrides.empty() || doc.Error()) return;
        applyOverrides(doc.RootElement(), "", file);
    }

    /// `ancestor`: the name of the nearest named element above `first` and its siblings.
    void applyOverrides(XMLElement* first, const std::string& ancestor, const std::string& file)
    {
        for (XMLElement* e = first; e; e = e->NextSiblingElement()) {
            const char* own = e->Attribute("name");
            const std::string address = own ? std::string(own) : ancestor;
            for (size_t i = 0; i < options_.overrides.size(); ++i) {
                const AttributeOverride& o = options_.overrides[i];
                if (o.element != e->Name()) continue;
                if (!(o.name == address || (own && !ancestor.empty() && o.name == ancestor + "/" + own))) continue;
                const OverrideTarget target = resolveOverrideTarget(o.element, o.attribute);
                if (!target.error.empty()) continue;  // reported by checkOverrides()
                const SourceLoc at{file, e->GetLineNum()};
                matches_[i].push_back(at);
                applied_.emplace_back(at, i);
                if (target.component < 0) {
                    e->SetAttribute(target.attribute.c_str(), o.value.c_str());
                    continue;
                }
                // One component: the other numbers are the file's, or the attribute's default.
                const ElementDef& def = *findElementDef(o.element);
                const AttributeDef& ad = *def.find(target.attribute);
                const char* own = e->Attribute(target.attribute.c_str());
                const std::string what = "<" + o.element + (o.name.empty() ? "" : " name=\"" + o.name + "\"") + "> attribute '" +
                                         o.attribute + "': ";
                if (!own && !ad.default_text) {
                    diags_.error(o.loc, "<parameter>", what + "the element at " + file + ":" + std::to_string(at.line) +
                                                           " has no '" + target.attribute +
                                                           "' and it has no default, so one component cannot be set; vary the whole attribute");
                    continue;
                }
                if (splitWords(o.value).size() != 1) {
                    diags_.error(o.loc, "<parameter>", what + "a component takes one number, got '" + o.value + "'");
                    continue;
                }
                std::vector<std::string> words = splitWords(own ? own : ad.default_text);
                if (static_cast<int>(words.size()) <= target.component) continue;  // malformed in the file: reported there
                words[target.component] = trim(o.value);
                std::string joined;
                for (const auto& w : words) joined += (joined.empty() ? "" : " ") + w;
                e->SetAttribute(target.attribute.c_str(), joined.c_str());
            }
            applyOverrides(e->FirstChildElement(), own ? std::string(own) : ancestor, file);
        }
    }

    void readDocument(tinyxml2::XMLDocument& doc, const std::string& file, const std::string& dir)
    {
        if (doc.Error()) {
            sc_.incomplete = true;
            diags_.error({file, doc.ErrorLineNum()}, "", "malformed XML: " + describeXmlError(doc));
            return;
        }
        const XMLElement* root = doc.RootElement();
        if (!root) {
            diags_.error({file, 1}, "", "no root element; expected <hsm version=\"1\">");
            return;
        }
        const SourceLoc rootLoc{file, root->GetLineNum()};
        if (std::string(root->Name()) != "hsm") {
            diags_.error(rootLoc, "", std::string("root element is <") + root->Name() + ">; expected <hsm version=\"1\">");
            return;
        }
        Attributes ra(*root, *findElementDef("hsm"), rootLoc, diags_);
        if (ra.has("version") && ra.text("version") != "1")
            diags_.error(rootLoc, "<hsm>", "unsupported format version '" + ra.text("version") + "'; this program reads version 1");

        for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
            const std::string tag = e->Name();
            const SourceLoc loc{file, e->GetLineNum()};
            if (tag == "include") {
                Attributes a(*e, *findElementDef("include"), loc, diags_);
                noChildren(*e, file, a.label());
                if (!a.has("file")) continue;
                fs::path p = a.text("file");
                if (p.is_relative()) p = fs::path(dir.empty() ? "." : dir) / p;
                readFile(p.lexically_normal().string(), loc);
            } else if (tag == "model") {
                appendCanonical(*e);
                readModel(*e, file);
            } else if (tag == "environment") {
                appendCanonical(*e);
                readEnvironment(*e, file);
            } else if (tag == "simulation") {
                readSimulation(*e, file);
            } else {
                unknownChild(loc, "<hsm>", tag, "hsm");
            }
        }
    }

    /// Appends `x` to the settled-state basis: its tag, its attributes sorted by
    /// name, its children; without what a settled state does not depend on.
    void appendCanonical(const XMLElement& x)
    {
        const std::string tag = x.Name();
        if (tag == "forcing") return;  // histories start after settling; the start pose enters separately
        if (tag == "load_cell" || tag == "limit") return;  // measurements: no force, no state
        std::map<std::string, std::string> attrs;
        for (const tinyxml2::XMLAttribute* at = x.FirstAttribute(); at; at = at->Next()) {
            const std::string n = at->Name();
            if (n == "source" || (tag == "muscle" && (n == "stimulus" || n == "stimulus_table"))) continue;
            attrs[n] = trim(at->Value());
        }
        std::string& out = sc_.settledStateBasis;
        out += "<" + tag;
        for (const auto& [n, v] : attrs) out += " " + n + "=\"" + v + "\"";
        out += ">";
        for (const XMLElement* c = x.FirstChildElement(); c; c = c->NextSiblingElement()) appendCanonical(*c);
        out += "</" + tag + ">\n";
    }

    void noChildren(const XMLElement& x, const std::string& file, const std::string& label)
    {
        for (const XMLElement* e = x.FirstChildElement(); e; e = e->NextSiblingElement())
            unknownChild({file, e->GetLineNum()}, label, e->Name(), x.Name());
    }

    /// `parentTag` names the schema element whose children are allowed here.
    void unknownChild(const SourceLoc& loc, const std::string& parent, const std::string& tag, const char* parentTag)
    {
        diags_.error(loc, parent, "unknown element <" + tag + "> (allowed here: " + allowedChildren(parentTag) + ")");
    }

    void readModel(const XMLElement& x, const std::string& file)
    {
        const SourceLoc loc{file, x.GetLineNum()};
        Attributes a(x, *findElementDef("model"), loc, diags_);
        if (sc_.model.name.empty()) {
            sc_.model.name = a.text("name");
            sc_.model.loc = loc;
        }
        for (const XMLElement* e = x.FirstChildElement(); e; e = e->NextSiblingElement()) {
            const std::string tag = e->Name();
            const SourceLoc l{file, e->GetLineNum()};
            if (tag == "body") readBody(*e, l);
            else if (tag == "attached_mass") readAttachedMass(*e, l);
            else if (tag == "spring") readSpring(*e, l, false);
            else if (tag == "disc") readDisc(*e, l);
            else if (tag == "facet") readFacet(*e, l);
            else if (tag == "muscle_material") readMuscleMaterial(*e, l);
            else if (tag == "muscle") readMuscle(*e, l);
            else if (tag == "load_cell") readLoadCell(*e, l);
            else if (tag == "limit") readLimit(*e, l);
            else if (tag == "plane") readPlane(*e, l, file, true);
            else unknownChild(l, a.label(), tag, "model");
        }
    }

    /// A contact plane, in <environment> (fixed, or moving with a frame or a body) or in <model> (fixed in a body).
    void readPlane(const XMLElement& x, const SourceLoc& l, const std::string& file, bool inModel)
    {
        Attributes pa(x, *findElementDef("plane"), l, diags_);
        PlaneSpec p;
        // A plane with its own forcing or nodes moves with a frame of its own name (spec 4.3.1:
        // planes have forcing functions and nodes for restraints).
        FrameSpec own;
        own.name = pa.text("name");
        own.loc = l;
        for (const XMLElement* c = x.FirstChildElement(); c; c = c->NextSiblingElement()) {
            const SourceLoc cl{file, c->GetLineNum()};
            const std::string ct = c->Name();
            if (ct == "forcing") {
                if (own.forcing) diags_.error(cl, pa.label(), "a plane has one <forcing>");
                own.forcing = readForcing(*c, cl, fs::path(file).parent_path().string());
            } else if (ct == "node") {
                Attributes na(*c, *findElementDef("node"), cl, diags_);
                noChildren(*c, file, na.label());
                own.nodes.push_back({na.text("name"), na.vec3("position"), cl});
            } else {
                unknownChild(cl, pa.label(), ct, "plane");
            }
        }
        p.name = pa.text("name");
        p.frame = pa.text("frame");
        p.in_model = inModel;
        if (pa.has("body")) {
            p.body = pa.text("body");
            if (x_has(x, "frame")) diags_.error(l, pa.label(), "give 'body' or 'frame', not both: a plane is fixed in one of them");
            if (own.forcing || !own.nodes.empty())
                diags_.error(l, pa.label(), "a plane fixed in a body moves with it: it has no <forcing> or <node>s of its own");
        } else if (inModel) {
            diags_.error(l, pa.label(), "a plane in <model> is part of the anatomy and is fixed in a body: give 'body'");
        }
        p.p1 = pa.vec3("p1");
        p.p2 = pa.vec3("p2");
        p.p3 = pa.vec3("p3");
        p.stiffness = pa.real("stiffness");
        p.damping = pa.real("damping");
        p.onset = pa.real("onset");
        p.friction = pa.real("friction");
        p.slip_velocity = pa.real("slip_velocity");
        p.source = pa.text("source");
        p.loc = l;
        if (p.body.empty() && (own.forcing || !own.nodes.empty())) {
            if (x_has(x, "frame"))
                diags_.error(l, pa.label(), "a plane with its own <forcing> or <node>s moves with its own frame; drop 'frame'");
            if (pa.has("direction")) own.direction = pa.vec3("direction");
            else {  // the normal
                const Vec3d a{p.p2[0] - p.p1[0], p.p2[1] - p.p1[1], p.p2[2] - p.p1[2]};
                const Vec3d b{p.p3[0] - p.p1[0], p.p3[1] - p.p1[1], p.p3[2] - p.p1[2]};
                own.direction = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
            }
            p.frame = own.name;
            sc_.model.frames.push_back(std::move(own));
        } else if (pa.has("direction")) {
            diags_.warning(l, pa.label(), "'direction' has no effect without a <forcing> inside the plane");
        }
        sc_.model.planes.push_back(std::move(p));
    }

    void readEnvironment(const XMLElement& x, const std::string& file)
    {
        const SourceLoc loc{file, x.GetLineNum()};
        Attributes a(x, *findElementDef("environment"), loc, diags_);
        for (const XMLElement* e = x.FirstChildElement(); e; e = e->NextSiblingElement()) {
            const std::string tag = e->Name();
            const SourceLoc l{file, e->GetLineNum()};
            if (tag == "spring") {
                readSpring(*e, l, true);
            } else if (tag == "fixed_node") {
                Attributes fa(*e, *findElementDef("fixed_node"), l, diags_);
                noChildren(*e, file, fa.label());
                sc_.model.fixed_nodes.push_back({fa.text("name"), fa.vec3("position"), l});
            } else if (tag == "frame") {
                Attributes fa(*e, *findElementDef("frame"), l, diags_);
                FrameSpec fr;
                fr.name = fa.text("name");
                fr.direction = fa.vec3("direction");
                fr.velocity = fa.real("velocity");
                fr.loc = l;
                for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
                    const SourceLoc cl{file, c->GetLineNum()};
                    if (std::string(c->Name()) == "forcing") {
                        if (fr.forcing) diags_.error(cl, fa.label(), "a frame has one <forcing>");
                        fr.forcing = readForcing(*c, cl, fs::path(file).parent_path().string());
                        continue;
                    }
                    if (std::string(c->Name()) == "translation") {
                        Attributes ta(*c, *findElementDef("translation"), cl, diags_);
                        if (fr.translations.size() == 3) diags_.error(cl, fa.label(), "a frame has at most three <translation>s");
                        TranslationSpec tr;
                        tr.direction = ta.vec3("direction");
                        tr.velocity = ta.real("velocity");
                        tr.loc = cl;
                        tr.forcing = readOptionalForcing(*c, cl, ta.label(), "translation");
                        fr.translations.push_back(std::move(tr));
                        continue;
                    }
                    if (std::string(c->Name()) == "rotation") {
                        Attributes ra(*c, *findElementDef("rotation"), cl, diags_);
                        if (fr.rotation) diags_.error(cl, fa.label(), "a frame has one <rotation>");
                        fr.rotation_axis = ra.vec3("axis");
                        fr.rotation_center = ra.vec3("center");
                        fr.rotation_loc = cl;
                        fr.rotation = readOnlyForcing(*c, cl, "<rotation>", "rotation");
                        continue;
                    }
                    if (std::string(c->Name()) != "node") {
                        unknownChild(cl, fa.label(), c->Name(), "frame");
                        continue;
                    }
                    Attributes na(*c, *findElementDef("node"), cl, diags_);
                    noChildren(*c, file, na.label());
                    fr.nodes.push_back({na.text("name"), na.vec3("position"), cl});
                }
                if (!fr.translations.empty()) {
                    // Two ways of saying one thing would leave it open which one counts.
                    for (const char* attr : {"direction", "velocity"})
                        if (x_has(*e, attr))
                            diags_.error(l, fa.label(), std::string("attribute '") + attr +
                                                            "': a frame with <translation>s has none of its own; give it on each <translation>");
                    if (fr.forcing)
                        diags_.error(fr.forcing->loc, fa.label(),
                                     "a frame with <translation>s has no <forcing> of its own; put it in the <translation> it drives");
                }
                sc_.model.frames.push_back(std::move(fr));
            } else if (tag == "node_motion") {
                Attributes na(*e, *findElementDef("node_motion"), l, diags_);
                NodeMotionSpec nm;
                nm.node = na.text("node");
                nm.drive.name = na.text("name");
                nm.drive.direction = na.vec3("direction");
                nm.drive.velocity = na.real("velocity");
                nm.drive.loc = l;
                nm.loc = l;
                nm.drive.forcing = readOnlyForcing(*e, l, na.label(), "node_motion");
                sc_.model.node_motions.push_back(std::move(nm));
            } else if (tag == "load") {
                Attributes la(*e, *findElementDef("load"), l, diags_);
                LoadSpec ld;
                ld.name = la.text("name");
                ld.node = la.text("node");
                ld.direction = la.vec3("direction");
                ld.moment = la.text("kind") == "moment";
                ld.loc = l;
                ld.forcing = readOnlyForcing(*e, l, la.label(), "load");
                sc_.model.loads.push_back(std::move(ld));
            } else if (tag == "weld") {
                Attributes wa(*e, *findElementDef("weld"), l, diags_);
                noChildren(*e, file, wa.label());
                sc_.model.welds.push_back({wa.text("name"), wa.text("body"), wa.text("frame"), l});
            } else if (tag == "plane") {
                readPlane(*e, l, file, false);
            } else if (tag == "constraint") {
                Attributes ca(*e, *findElementDef("constraint"), l, diags_);
                noChildren(*e, file, ca.label());
                ConstraintSpec c;
                c.name = ca.text("name");
                c.body = ca.text("body");
                c.loc = l;
                static const char* axisNames[6] = {"x", "y", "z", "rx", "ry", "rz"};
                for (const auto& w : ca.words("axes"))
                    for (int i = 0; i < 6; ++i)
                        if (w == axisNames[i]) c.axes[i] = true;
                sc_.model.constraints.push_back(c);
            } else {
                unknownChild(l, "<environment>", tag, "environment");
            }
        }
    }

    void readAttachedMass(const XMLElement& x, const SourceLoc& loc)
    {
        Attributes a(x, *findElementDef("attached_mass"), loc, diags_);
        noChildren(x, loc.file, a.label());
        AttachedMassSpec m;
        m.name = a.text("name");
        m.body = a.text("body");
        m.mass = a.real("mass");
        m.com = a.vec3("com");
        m.gyration = a.vec3("gyration");
        m.source = a.text("source");
        m.loc = loc;
        sc_.model.attached_masses.push_back(std::move(m));
    }

    void readBody(const XMLElement& x, const SourceLoc& loc)
    {
        Attributes a(x, *findElementDef("body"), loc, diags_);
        BodySpec b;
        b.name = a.text("name");
        b.mass = a.real("mass");
        b.inertia = a.vec3("inertia");
        b.products = a.vec3("products");
        b.position = a.vec3("position");
        b.orientation_deg = a.vec3("orientation");
        b.velocity = a.vec3("velocity");
        b.angular_velocity = a.vec3("angular_velocity");
        b.source = a.text("source");
        b.loc = loc;
        for (const XMLElement* e = x.FirstChildElement(); e; e = e->NextSiblingElement()) {
            const SourceLoc l{loc.file, e->GetLineNum()};
            if (std::string(e->Name()) != "node") {
                unknownChild(l, a.label(), e->Name(), "body");
                continue;
            }
            Attributes na(*e, *findElementDef("node"), l, diags_);
            noChildren(*e, loc.file, na.label());
            b.nodes.push_back({na.text("name"), na.vec3("position"), l});
        }
        sc_.model.bodies.push_back(std::move(b));
    }

    void readSpring(const XMLElement& x, const SourceLoc& loc, bool environment)
    {
        Attributes a(x, *findElementDef("spring"), loc, diags_);
        for (const XMLElement* e = x.FirstChildElement(); e; e = e->NextSiblingElement())
            unknownChild({loc.file, e->GetLineNum()}, a.label(), e->Name(), "spring");
        SpringSpec s;
        s.name = a.text("name");
        s.type = springType(a.text("type"));
        s.k1 = a.real("k1");
        s.k2 = a.real("k2");
        s.damping_ratio = a.optReal("damping");
        s.damping_coefficient = a.optReal("damping_coefficient");
        s.slack_length = a.optReal("slack_length");
        s.reference_strain = a.optReal("reference_strain");
        s.damping_ramp = a.optReal("damping_ramp");
        s.from = a.text("from");
        s.to = a.text("to");
        s.in_environment = environment;
        s.source = a.text("source");
        s.loc = loc;
        sc_.model.springs.push_back(std::move(s));
    }

    void readDisc(const XMLElement& x, const SourceLoc& loc)
    {
        Attributes a(x, *findElementDef("disc"), loc, diags_);
        noChildren(x, loc.file, a.label());
        DiscSpec d;
        d.name = a.text("name");
        d.type = a.text("type") == "rib" ? DiscType::Rib : DiscType::Disc;
        d.lower = a.text("lower");
        d.upper = a.text("upper");
        d.axial = a.real("axial");
        d.axial_tension = a.optReal("axial_tension");
        d.axial_blend = a.optReal("axial_blend");
        d.axial_compression = a.optReal("axial_compression");
        d.axial_compression_blend = a.optReal("axial_compression_blend");
        d.preload_factor = a.optReal("preload_factor");
        d.preload_saturation = a.optReal("preload_saturation");
        d.bending = a.vec2("bending");
        d.torsion = a.real("torsion");
        d.shear = a.vec2("shear");
        d.rotation_cubic = a.vec3("rotation_cubic");
        d.rotation_stop_stiffness = a.optVec3("rotation_stop_stiffness");
        d.rotation_stop_positive = a.optVec3("rotation_stop_positive");
        d.rotation_stop_negative = a.optVec3("rotation_stop_negative");
        d.rotation_stop_blend = a.optReal("rotation_stop_blend");
        d.damping = a.vec2("damping");
        d.shear_damping = a.optReal("shear_damping");
        d.source = a.text("source");
        d.loc = loc;
        sc_.model.discs.push_back(std::move(d));
    }

    /// The single <forcing> that element `x` (a `tag`) must contain, and nothing else.
    std::optional<ForcingSpec> readOnlyForcing(const XMLElement& x, const SourceLoc& loc, const std::string& label, const char* tag)
    {
        std::optional<ForcingSpec> f = readOptionalForcing(x, loc, label, tag);
        if (!f) diags_.error(loc, label, std::string("a ") + tag + " needs a <forcing>");
        return f;
    }

    /// At most one <forcing> in element `x` (a `tag`), and nothing else.
    std::optional<ForcingSpec> readOptionalForcing(const XMLElement& x, const SourceLoc& loc, const std::string& label,
                                                   const char* tag)
    {
        std::optional<ForcingSpec> f;
        for (const XMLElement* c = x.FirstChildElement(); c; c = c->NextSiblingElement()) {
            const SourceLoc cl{loc.file, c->GetLineNum()};
            if (std::string(c->Name()) != "forcing") {
                unknownChild(cl, label, c->Name(), tag);
                continue;
            }
            if (f) diags_.error(cl, label, std::string("a ") + tag + " has one <forcing>");
            f = readForcing(*c, cl, fs::path(loc.file).parent_path().string());
        }
        return f;
    }

    static bool x_has(const XMLElement& e, const char* attr) { return e.Attribute(attr) != nullptr; }

    /// "t v; t v; ..." as pairs; each malformed pair is reported.
    std::vector<std::pair<double, double>> readPairs(const std::string& text, const SourceLoc& loc, const std::string& label,
                                                     const char* attr, const char* form)
    {
        std::vector<std::pair<double, double>> out;
        std::istringstream in(text);
        for (std::string pair; std::getline(in, pair, ';');) {
            if (trim(pair).empty()) continue;
            const auto w = splitWords(pair);
            double t, v;
            if (w.size() != 2 || !parseReal(w[0], t) || !parseReal(w[1], v))
                diags_.error(loc, label, std::string("attribute '") + attr + "': '" + trim(pair) + "' is not a pair of numbers '" + form + "'");
            else
                out.emplace_back(t, v);
        }
        return out;
    }

    void readMuscleMaterial(const XMLElement& x, const SourceLoc& loc)
    {
        Attributes a(x, *findElementDef("muscle_material"), loc, diags_);
        noChildren(x, loc.file, a.label());
        MuscleMaterialSpec m;
        m.name = a.text("name");
        m.source = a.text("source");
        m.loc = loc;
        for (const auto& d : apterParameterTable()) m.values.emplace_back(d.name, a.real(d.name));
        m.hill = a.text("type") == "hill";
        for (const auto& d : hillParameterTable())
            if (const auto v = a.optReal(d.name)) m.hill_values.emplace_back(d.name, *v);
        // A constant of the other material would be silently ignored: say so.
        for (const auto& d : hillParameterTable())
            if (!m.hill && x.Attribute(d.name))
                diags_.error(loc, a.label(), std::string("attribute '") + d.name +
                                                 "' is a Hill-type constant, but this material is of type apter (give type=\"hill\")");
        for (const auto& d : apterParameterTable())
            if (m.hill && x.Attribute(d.name))
                diags_.error(loc, a.label(), std::string("attribute '") + d.name +
                                                 "' is an Apter-Graessley constant, but this material is of type hill");
        sc_.model.muscle_materials.push_back(std::move(m));
    }

    void readMuscle(const XMLElement& x, const SourceLoc& loc)
    {
        Attributes a(x, *findElementDef("muscle"), loc, diags_);
        MuscleSpec m;
        m.stimulus_forcing = readOptionalForcing(x, loc, a.label(), "muscle");
        if (m.stimulus_forcing && (x.Attribute("stimulus") || x.Attribute("stimulus_table")))
            diags_.error(loc, a.label(), "give the stimulus once: a <forcing>, 'stimulus' or 'stimulus_table'");
        m.name = a.text("name");
        m.path = a.nodeRefs("path");
        for (const auto& r : m.path) {
            const auto slash = r.find('/');
            if (slash == std::string::npos || slash == 0 || slash + 1 == r.size() || r.find('/', slash + 1) != std::string::npos)
                diags_.error(loc, a.label(), "attribute 'path': '" + r + "' is not a node reference of the form Body/node");
        }
        if (!m.path.empty() && m.path.size() < 2) diags_.error(loc, a.label(), "attribute 'path': a muscle needs at least two nodes");
        m.area = a.real("area");
        m.material = a.text("material");
        m.stimulus = a.real("stimulus");
        m.passive = a.text("passive") == "true";
        m.postural = a.text("control") == "postural";
        m.latency = a.optReal("latency");
        if (a.has("stimulus_table")) {
            if (x.Attribute("stimulus")) diags_.error(loc, a.label(), "give either 'stimulus' or 'stimulus_table', not both");
            m.stimulus_table = readPairs(a.text("stimulus_table"), loc, a.label(), "stimulus_table", "t S");
        }
        for (const auto& d : apterParameterTable())
            if (a.has(d.name)) m.overrides.emplace_back(d.name, a.real(d.name));
        for (const auto& d : hillParameterTable())
            if (a.has(d.name)) m.hill_overrides.emplace_back(d.name, a.real(d.name));
        m.source = a.text("source");
        m.loc = loc;
        sc_.model.muscles.push_back(std::move(m));
    }

    ForcingSpec readForcing(const XMLElement& x, const SourceLoc& loc, const std::string& dir)
    {
        Attributes a(x, *findElementDef("forcing"), loc, diags_);
        noChildren(x, loc.file, a.label());
        ForcingSpec f;
        f.loc = loc;
        f.shape = a.text("shape");
        f.type = a.text("type");
        f.begin = a.real("begin");
        f.hasEnd = a.has("end");
        f.end = a.real("end");
        f.hasPeak = a.has("peak");
        f.peak = a.real("peak");
        f.offset = a.real("offset");
        f.amplitude = a.real("amplitude");
        f.hold = a.text("extrapolation") == "hold";
        if (a.has("table") && a.has("file"))
            diags_.error(loc, "<forcing>", "give either 'table' or 'file', not both");
        if (a.has("table")) {
            f.table = readPairs(a.text("table"), loc, "<forcing>", "table", "t v");
        } else if (a.has("file")) {
            fs::path p = a.text("file");
            if (p.is_relative()) p = fs::path(dir.empty() ? "." : dir) / p;
            try {
                f.table = readForcingTableCsv(p.lexically_normal().string());
            } catch (const std::exception& e) {
                diags_.error(loc, "<forcing>", std::string("attribute 'file': ") + e.what());
            }
        }
        if (a.has("cfc") && !f.table.empty()) {
            std::vector<double> v;
            for (const auto& [t, y] : f.table) v.push_back(y);
            const double dt = (f.table.back().first - f.table.front().first) / (f.table.size() - 1);
            bool uniform = true;
            for (size_t i = 1; i < f.table.size(); ++i)
                uniform = uniform && std::abs(f.table[i].first - f.table[i - 1].first - dt) <= 1e-6 * dt;
            if (!uniform) diags_.error(loc, "<forcing>", "attribute 'cfc': the table is not uniformly sampled, so it cannot be filtered");
            else {
                const auto y = cfcFilter(v, dt, a.real("cfc"));
                for (size_t i = 0; i < y.size(); ++i) f.table[i].second = y[i];
            }
        }
        return f;
    }

    void readFacet(const XMLElement& x, const SourceLoc& loc)
    {
        Attributes a(x, *findElementDef("facet"), loc, diags_);
        noChildren(x, loc.file, a.label());
        FacetSpec f;
        f.name = a.text("name");
        const auto lower = a.nodeRefs("lower"), upper = a.nodeRefs("upper");
        for (size_t i = 0; i < 3; ++i) {
            f.lower[i] = i < lower.size() ? lower[i] : "";
            f.upper[i] = i < upper.size() ? upper[i] : "";
        }
        f.bulk_modulus = a.real("bulk_modulus");
        f.damping = a.real("damping");
        f.centroid_line = a.text("force_model") == "centroid-line";
        f.hyperbolic = a.text("pressure_law") == "hyperbolic";
        f.instantaneous_modulus = a.optReal("instantaneous_modulus");
        f.relaxation_time = a.optReal("relaxation_time");
        f.source = a.text("source");
        f.loc = loc;
        sc_.model.facets.push_back(std::move(f));
    }

    void readLimit(const XMLElement& x, const SourceLoc& loc)
    {
        Attributes a(x, *findElementDef("limit"), loc, diags_);
        noChildren(x, loc.file, a.label());
        LimitSpec l;
        l.element = a.text("element");
        l.quantity = a.text("quantity");
        l.min = a.optReal("min");
        l.max = a.optReal("max");
        l.source = a.text("source");
        l.loc = loc;
        sc_.model.limits.push_back(std::move(l));
    }

    void readLoadCell(const XMLElement& x, const SourceLoc& loc)
    {
        Attributes a(x, *findElementDef("load_cell"), loc, diags_);
        noChildren(x, loc.file, a.label());
        LoadCellSpec c;
        c.name = a.text("name");
        c.bodies = a.words("bodies");
        c.at = a.text("at");
        c.orientation_deg = a.vec3("orientation");
        c.source = a.text("source");
        c.loc = loc;
        sc_.model.load_cells.push_back(std::move(c));
    }

    /// A <corridor>: its band is read here, so that a bad file is an input error before any run.
    CorridorSpec readCorridor(const XMLElement& x, const SourceLoc& loc)
    {
        Attributes a(x, *findElementDef("corridor"), loc, diags_);
        noChildren(x, loc.file, a.label());
        CorridorSpec c;
        c.element = a.text("element");
        c.quantity = a.text("quantity");
        c.source = a.text("source");
        c.fromStart = a.text("baseline") == "start";
        c.loc = loc;
        const std::string label = "<corridor " + c.channel() + ">";
        if (!a.has("file")) return c;
        fs::path p = a.text("file");
        if (p.is_relative()) p = fs::path(loc.file).parent_path() / p;
        c.file = p.lexically_normal().string();
        c.label = a.has("label") ? a.text("label") : p.filename().string();
        CsvTable t;
        try {
            t = readCsvTable(c.file);
        } catch (const std::exception& e) {
            diags_.error(loc, label, std::string("attribute 'file': ") + e.what());
            return c;
        }
        const int iMean = t.indexOf("mean"), iSd = t.indexOf("sd"), iLo = t.indexOf("lower"), iUp = t.indexOf("upper");
        if (!(iLo > 0 && iUp > 0) && !(iMean > 0 && iSd > 0)) {
            diags_.error(loc, label, "attribute 'file': " + c.file + " has no columns 'lower' and 'upper', nor 'mean' and 'sd' (it has: " +
                                         t.namesList() + ")");
            return c;
        }
        const double ts = a.real("time_scale"), t0 = a.real("time_offset"), k = a.real("scale");
        const auto& time = t.columns[0];
        for (size_t r = 0; r < time.size(); ++r) {
            if (r > 0 && !(time[r] > time[r - 1])) {
                diags_.error(loc, label, "attribute 'file': " + c.file + ": the times are not increasing at data row " +
                                             std::to_string(r + 1) + " (" + formatNumber(time[r - 1]) + ", then " + formatNumber(time[r]) + ")");
                return c;
            }
            double lo, up;
            if (iLo > 0 && iUp > 0) {
                lo = t.columns[iLo][r], up = t.columns[iUp][r];
            } else {
                lo = t.columns[iMean][r] - t.columns[iSd][r], up = t.columns[iMean][r] + t.columns[iSd][r];
            }
            if (up < lo) {
                diags_.error(loc, label, "attribute 'file': " + c.file + ": data row " + std::to_string(r + 1) +
                                             " has its upper bound below its lower bound");
                return c;
            }
            c.t.push_back(ts * time[r] + t0);
            c.lower.push_back(k * (k >= 0 ? lo : up));
            c.upper.push_back(k * (k >= 0 ? up : lo));
            if (iMean > 0) c.mean.push_back(k * t.columns[iMean][r]);
        }
        return c;
    }

    void readSimulation(const XMLElement& x, const std::string& file)
    {
        const SourceLoc loc{file, x.GetLineNum()};
        if (sc_.simulation.present) {
            diags_.error(loc, "<simulation>",
                         "a second <simulation> (the first is at " + sc_.simulation.loc.file + ":" +
                             std::to_string(sc_.simulation.loc.line) + ")");
            return;
        }
        Attributes a(x, *findElementDef("simulation"), loc, diags_);
        SimulationSpec& s = sc_.simulation;
        s.present = true;
        s.loc = loc;
        s.start = a.real("start");
        s.end = a.real("end");
        s.print_interval = a.real("print_interval");
        s.accuracy = a.real("accuracy");
        s.max_step = a.optReal("max_step");
        s.min_step = a.optReal("min_step");
        s.integrator = integrator(a.text("integrator"));
        if (a.given("step_control")) s.step_control = a.text("step_control") == "simbody" ? StepControl::Simbody : StepControl::PI;
        if (a.given("rows")) s.rows = a.text("rows") == "exact" ? RowTiming::Exact : RowTiming::Interpolated;
        s.units = a.text("units") == "English" ? OutputUnits::English : OutputUnits::SI;
        if (a.has("initial_state")) {
            fs::path p = a.text("initial_state");
            if (p.is_relative()) p = fs::path(file).parent_path() / p;
            s.initial_state = p.lexically_normal().string();
        }
        bool haveGravity = false;
        for (const XMLElement* e = x.FirstChildElement(); e; e = e->NextSiblingElement()) {
            const std::string tag = e->Name();
            const SourceLoc l{file, e->GetLineNum()};
            if (tag == "gravity") {
                Attributes g(*e, *findElementDef("gravity"), l, diags_);
                noChildren(*e, file, g.label());
                if (haveGravity) diags_.error(l, "<gravity>", "gravity is given twice");
                haveGravity = true;
                appendCanonical(*e);
                s.gravity_g = g.real("g");
                s.gravity_direction = g.vec3("direction");
                const auto& d = s.gravity_direction;
                if (s.gravity_g > 0 && d[0] == 0 && d[1] == 0 && d[2] == 0)
                    diags_.error(l, "<gravity>", "attribute 'direction' is the zero vector");
            } else if (tag == "settle") {
                Attributes g(*e, *findElementDef("settle"), l, diags_);
                noChildren(*e, file, g.label());
                s.settle.method = g.text("method") == "static" ? SettleMethod::Static : SettleMethod::Dynamic;
                s.settle.max_time = g.real("max_time");
                s.settle.kinetic_energy = g.real("kinetic_energy");
                s.settle.speed = g.real("speed");
                s.settle.hold = g.real("hold");
            } else if (tag == "output") {
                Attributes o(*e, *findElementDef("output"), l, diags_);
                noChildren(*e, file, o.label());
                OutputRequest r;
                const std::string kind = o.text("element");
                r.kind = kind == "spring"  ? ElementKind::Spring
                         : kind == "disc"  ? ElementKind::Disc
                         : kind == "facet" ? ElementKind::Facet
                         : kind == "plane" ? ElementKind::Plane
                         : kind == "muscle" ? ElementKind::Muscle
                         : kind == "load_cell" ? ElementKind::LoadCell
                         : kind == "frame" ? ElementKind::Frame
                                           : ElementKind::Body;
                r.quantities = o.words("quantities");
                r.loc = l;
                const std::string names = o.text("names");
                if (trim(names) != "*") {
                    std::string item;
                    std::istringstream in(names);
                    while (std::getline(in, item, ';'))
                        if (!trim(item).empty()) r.names.push_back(trim(item));
                }
                if (o.has("element")) s.outputs.push_back(r);
            } else if (tag == "corridor") {
                s.corridors.push_back(readCorridor(*e, l));
            } else {
                unknownChild(l, "<simulation>", tag, "simulation");
            }
        }
    }

    Scenario& sc_;
    Diagnostics& diags_;
    const ReadOptions& options_;
    std::vector<std::vector<SourceLoc>> matches_;           ///< per override: the elements it matched
    std::vector<std::pair<SourceLoc, size_t>> applied_;     ///< element, override index
    std::set<std::string> active_;
};

/// Reads with `options`; a diagnostic about an overridden value says where the value came from.
template <class ReadFn>
Scenario readWithOverrides(Diagnostics& diags, const ReadOptions& options, ReadFn read)
{
    Scenario sc;
    Diagnostics local;
    Reader reader(sc, local, options);
    read(reader);
    reader.checkOverrides();
    for (const Diagnostic& d : local.items()) {
        std::string message = d.message;
        if (const AttributeOverride* o = reader.overrideAt(d.loc, d.message))
            message += o->loc.file.empty() ? std::string(" (the value is an override: '") + o->value + "')"
                                           : " (the value '" + o->value + "' is set by " + o->loc.file + ":" +
                                                 std::to_string(o->loc.line) + ")";
        if (d.severity == Severity::Error) diags.error(d.loc, d.element, message);
        else diags.warning(d.loc, d.element, message);
    }
    return sc;
}

}  // namespace

OverrideTarget resolveOverrideTarget(const std::string& element, const std::string& attribute)
{
    OverrideTarget t;
    t.attribute = attribute;
    const ElementDef* def = findElementDef(element);
    if (!def) {
        t.error = "the file format has no element <" + element + ">";
        return t;
    }
    const auto bracket = attribute.find('[');
    if (bracket != std::string::npos) {
        t.attribute = attribute.substr(0, bracket);
        const std::string index = attribute.substr(bracket + 1);
        const bool digits = index.size() >= 2 && index.back() == ']' && index.size() <= 4 &&
                            index.find_first_not_of("0123456789") == index.size() - 1;
        if (!digits) {
            t.error = "'" + attribute + "' is not an attribute name or name[i] (one component, i = 0, 1, ...)";
            return t;
        }
        t.component = std::stoi(index.substr(0, index.size() - 1));
    }
    const AttributeDef* ad = def->find(t.attribute);
    if (!ad) {
        std::string known;
        for (const auto& d : def->attributes) known += std::string(known.empty() ? "" : ", ") + d.name;
        t.error = "<" + element + "> has no attribute '" + t.attribute + "' (known: " + known + ")";
        return t;
    }
    if (t.component >= 0) {
        const int n = ad->kind == ValueKind::Vec2 ? 2 : ad->kind == ValueKind::Vec3 ? 3 : 0;
        if (n == 0) {
            t.error = "'" + t.attribute + "' of <" + element + "> is not a vector of numbers; give it whole (attribute=\"" +
                      t.attribute + "\")";
            return t;
        }
        if (t.component >= n) {
            t.error = "'" + t.attribute + "' of <" + element + "> has " + std::to_string(n) + " numbers: its components are " +
                      t.attribute + "[0] to " + t.attribute + "[" + std::to_string(n - 1) + "]";
            return t;
        }
    }
    t.numeric = t.component >= 0 || ad->kind == ValueKind::Real;
    return t;
}

Scenario readScenarioFile(const std::string& path, Diagnostics& diags)
{
    Scenario sc;
    Reader(sc, diags).readFile(path, SourceLoc{});
    return sc;
}

Scenario readScenarioFile(const std::string& path, Diagnostics& diags, const ReadOptions& options)
{
    return readWithOverrides(diags, options, [&](Reader& r) { r.readFile(path, SourceLoc{}); });
}

Scenario readScenarioString(const std::string& xml, const std::string& name, Diagnostics& diags,
                            const std::string& baseDir, const ReadOptions& options)
{
    return readWithOverrides(diags, options, [&](Reader& r) { r.readText(xml, name, baseDir); });
}

namespace {
Scenario finish(Scenario sc, Diagnostics& d, Diagnostics* warnings)
{
    validateScenario(sc, d);
    if (d.hasErrors()) throw InputError(d);
    if (warnings)
        for (const auto& w : d.items()) warnings->warning(w.loc, w.element, w.message);
    return sc;
}
}  // namespace

Scenario loadScenario(const std::string& path, Diagnostics* warnings)
{
    Diagnostics d;
    Scenario sc = readScenarioFile(path, d);
    return finish(std::move(sc), d, warnings);
}

Scenario loadScenario(const std::string& path, const ReadOptions& options, Diagnostics* warnings)
{
    Diagnostics d;
    Scenario sc = readScenarioFile(path, d, options);
    return finish(std::move(sc), d, warnings);
}

Scenario loadScenarioString(const std::string& xml, const std::string& name, Diagnostics* warnings)
{
    Diagnostics d;
    Scenario sc = readScenarioString(xml, name, d);
    return finish(std::move(sc), d, warnings);
}

}  // namespace hsm
