// The Head-Cervical Spine Model database (models/hcsm*.xml): what it holds, that every value
// says where it comes from (and every file and docs section it cites exists), and that it settles
// under 1 G with T1 fixed (spec 6.3).

#include <hsm/hsm.h>

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

const std::string kModels = std::string(HSM_SOURCE_DIR) + "/models/";

std::string t1Fixed(const std::string& model, const std::string& settle = "")
{
    return R"(<hsm version="1"><include file=")" + kModels + model + R"("/>
  <environment><constraint name="T1 fixed" body="T1" axes="x y z rx ry rz"/></environment>
  <simulation end="0.2" print_interval="0.01">)" + settle + R"(<gravity g="1"/></simulation></hsm>)";
}

/// Masses of the HYOID segments the model's bodies come from, read from the source table itself.
std::map<std::string, double> hyoidMasses()
{
    std::ifstream in(kModels + "sources/hyoid/derived_bodies_joints.csv");
    std::map<std::string, double> m;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::istringstream s(line);
        std::string body, mass;
        std::getline(s, body, ',');
        std::getline(s, mass, ',');
        m[body] = std::stod(mass);
    }
    return m;
}

TEST(HcsmModel, ElementCountsAndMasses)
{
    hsm::Diagnostics warnings;
    hsm::Scenario sc = hsm::loadScenario(kModels + "hcsm.xml", &warnings);
    EXPECT_EQ(warnings.numWarnings(), 0) << warnings.format();
    const hsm::ModelSpec& m = sc.model;
    EXPECT_EQ(m.bodies.size(), 9u);      // Head, C1-C7, T1
    EXPECT_EQ(m.discs.size(), 9u);       // one per level, C1-C2 a matched pair (spec 4.4.10)
    EXPECT_EQ(m.facets.size(), 14u);     // both sides, C1-C2 (lateral atlanto-axial) to C7-T1, as HSM-PC
    EXPECT_EQ(m.springs.size(), 50u);    // 6 per level C2-C3..C7-T1, 14 upper cervical
    EXPECT_EQ(m.muscles.size(), 90u);    // HYOID's 36 per side and 9 multifidus fascicles per side
    const auto hy = hyoidMasses();
    std::map<std::string, double> mass;
    for (const auto& b : m.bodies) mass[b.name] = b.mass;
    EXPECT_DOUBLE_EQ(mass.at("Head"), hy.at("skull"));
    double neck = 0, hyNeck = 0;
    for (int k = 1; k <= 7; ++k) {
        neck += mass.at("C" + std::to_string(k));
        hyNeck += hy.at("cerv" + std::to_string(k));
    }
    EXPECT_NEAR(hyNeck, 3.4189, 1e-4);  // HYOID's seven cervical segments: too heavy (docs/models.md#bodies)
    // de Leva's head+neck, 6.94 % of a 78 kg male (5.413 kg), less the head: 1.113 kg of neck
    EXPECT_NEAR(neck, 0.0694 * 78.0 - hy.at("skull"), 1e-12);
    EXPECT_NEAR(hy.at("skull") + neck, 5.4132, 1e-12);
    for (int k = 1; k <= 7; ++k)  // in HYOID's proportions
        EXPECT_NEAR(mass.at("C" + std::to_string(k)) / neck, hy.at("cerv" + std::to_string(k)) / hyNeck, 1e-12);
    EXPECT_DOUBLE_EQ(mass.at("T1"), 0.86);  // 1.1 % of 78 kg (Pearsall 1996)
    hsm::Simulation sim(hsm::loadScenarioString(t1Fixed("hcsm.xml"), "t1.xml"));
    EXPECT_NEAR(sim.matter().calcSystemMass(sim.state()), 5.4132 + 0.86, 1e-12);
}

TEST(HcsmModel, EveryValueCarriesItsSource)
{
    for (const char* file : {"hcsm-base.xml", "hcsm.xml", "hcsm-hill.xml"}) {
        tinyxml2::XMLDocument doc;
        ASSERT_EQ(doc.LoadFile((kModels + file).c_str()), tinyxml2::XML_SUCCESS) << file;
        int checked = 0, nodes = 0;
        const tinyxml2::XMLElement* model = doc.RootElement()->FirstChildElement("model");
        ASSERT_NE(model, nullptr) << file;
        // Every element of the model and every element inside one (a body's nodes, a muscle's material).
        std::vector<const tinyxml2::XMLElement*> todo;
        for (const auto* e = model->FirstChildElement(); e; e = e->NextSiblingElement()) todo.push_back(e);
        while (!todo.empty()) {
            const tinyxml2::XMLElement* e = todo.back();
            todo.pop_back();
            for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) todo.push_back(c);
            const char* src = e->Attribute("source");
            EXPECT_TRUE(src && std::string(src).size() > 10) << file << ":" << e->GetLineNum() << ": <" << e->Name() << "> "
                                                             << (e->Attribute("name") ? e->Attribute("name") : "");
            ++checked;
            nodes += std::string(e->Name()) == "node";
        }
        EXPECT_GT(checked, 70) << file;
        if (std::string(file) == "hcsm-base.xml") EXPECT_GT(nodes, 600);
    }
}

// Every file and docs anchor a source names exists: a `source` that cites docs/models.md#facets
// must lead a reader to that section, and one that cites models/sources/x.csv to that table.
TEST(HcsmModel, EveryReferenceInTheSourcesResolves)
{
    const std::string root = std::string(HSM_SOURCE_DIR) + "/";
    const auto slurp = [](const std::string& path) {
        std::ifstream in(path);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    };
    // A Markdown file's anchors: its <a id="..."> and its headings' GitHub slugs.
    const auto anchors = [&](const std::string& text) {
        std::set<std::string> a;
        const std::regex id("<a id=\"([^\"]+)\">");
        for (auto it = std::sregex_iterator(text.begin(), text.end(), id); it != std::sregex_iterator(); ++it)
            a.insert((*it)[1]);
        std::istringstream lines(text);
        std::string line;
        while (std::getline(lines, line)) {
            if (line.empty() || line[0] != '#') continue;
            std::string slug;
            for (char c : line.substr(line.find_first_not_of('#')))
                if (std::isalnum(static_cast<unsigned char>(c))) slug += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
                else if (c == ' ' || c == '-') slug += '-';
            a.insert(slug.substr(slug.find_first_not_of('-')));
        }
        return a;
    };
    const std::regex fileRef("((?:docs|models/sources)/[A-Za-z0-9_./-]*[A-Za-z0-9_])(#[a-z0-9-]+)?");
    std::map<std::string, std::set<std::string>> docAnchors;
    int refs = 0, anchored = 0;
    for (const char* file : {"hcsm-base.xml", "hcsm.xml", "hcsm-hill.xml"}) {
        tinyxml2::XMLDocument doc;
        ASSERT_EQ(doc.LoadFile((kModels + file).c_str()), tinyxml2::XML_SUCCESS) << file;
        std::vector<const tinyxml2::XMLElement*> todo{doc.RootElement()};
        while (!todo.empty()) {
            const tinyxml2::XMLElement* e = todo.back();
            todo.pop_back();
            for (const auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) todo.push_back(c);
            const char* src = e->Attribute("source");
            if (!src) continue;
            const std::string s = src;
            for (auto it = std::sregex_iterator(s.begin(), s.end(), fileRef); it != std::sregex_iterator(); ++it) {
                const std::string path = (*it)[1], anchor = (*it)[2];
                ++refs;
                EXPECT_TRUE(std::ifstream(root + path).good()) << file << ":" << e->GetLineNum() << ": no file " << path;
                if (anchor.empty()) continue;
                ++anchored;
                if (!docAnchors.count(path)) docAnchors[path] = anchors(slurp(root + path));
                EXPECT_TRUE(docAnchors[path].count(anchor.substr(1)))
                    << file << ":" << e->GetLineNum() << ": " << path << " has no anchor " << anchor;
            }
        }
    }
    EXPECT_GT(refs, 300);
    EXPECT_GT(anchored, 300);
}

TEST(HcsmModel, HillVariantHasTheSameAnatomyAndHyoidsConstants)
{
    const hsm::Scenario apter = hsm::loadScenario(kModels + "hcsm.xml");
    const hsm::Scenario hill = hsm::loadScenario(kModels + "hcsm-hill.xml");
    ASSERT_EQ(apter.model.muscles.size(), hill.model.muscles.size());
    for (size_t i = 0; i < apter.model.muscles.size(); ++i) EXPECT_EQ(apter.model.muscles[i].path, hill.model.muscles[i].path);
    hsm::Simulation sim(hsm::loadScenarioString(t1Fixed("hcsm-hill.xml"), "hill.xml"));
    const auto& set = sim.model().muscles();
    const int scm = set.indexOf("stern_mast R");
    ASSERT_GE(scm, 0);
    EXPECT_EQ(set.params(scm).material, hsm::MuscleMaterialKind::Hill);
    EXPECT_DOUBLE_EQ(set.params(scm).hill.maxIsometricForce, 186.165);  // HYOID's sternocleidomastoid
    EXPECT_DOUBLE_EQ(set.params(scm).hill.optimalFiberLength, 0.108);
}

/// Head pitch (deg) about the model's y axis, z-y-x angles as in the output channels.
double headPitch(const hsm::Simulation& sim)
{
    SimTK::State s = sim.state();
    sim.system().realize(s, SimTK::Stage::Position);
    const SimTK::Rotation R = sim.model().body("Head").getBodyRotation(s);
    return R.convertThreeAxesRotationToThreeAngles(SimTK::BodyRotationSequence, SimTK::ZAxis, SimTK::YAxis, SimTK::XAxis)[1] *
           180 / SimTK::Pi;
}

TEST(HcsmModel, SettlesUnderOneGWithT1FixedAndStaysThere)
{
    // Spec 6.3: settled under 1 G, constrained at T1. The postural muscles hold the head; the
    // proportional control leaves it about 10 deg flexed (docs/models.md#settling).
    hsm::Simulation sim(hsm::loadScenarioString(t1Fixed("hcsm.xml", R"(<settle max_time="6"/>)"), "t1.xml"));
    EXPECT_DOUBLE_EQ(headPitch(sim), 0.0);
    const hsm::SettleResult r = sim.settle();
    ASSERT_TRUE(r.settled) << r.message;
    const double pitch = headPitch(sim);
    EXPECT_LT(pitch, -5.0);
    EXPECT_GT(pitch, -15.0);
    // From the settled state nothing moves: 0.2 s later the head is where it was.
    const hsm::RunResult run = sim.run();
    ASSERT_TRUE(run.completed) << run.failure;
    EXPECT_NEAR(headPitch(sim), pitch, 0.05);
}

}  // namespace

// The two sides are mirror images (y -> -y) in every muscle attachment and via point, so a
// sagittal pulse has no asymmetry to amplify (docs/models.md#muscles): bodies on the midline,
// and each right muscle's path the mirror of its left twin's, node by node.
TEST(HcsmModel, MusclePathsAreMirrorImagesOfEachOther)
{
    const hsm::ModelSpec m = hsm::loadScenario(kModels + "hcsm.xml").model;
    std::map<std::string, hsm::Vec3d> node;  // "Body/node" -> position in the model frame
    for (const auto& b : m.bodies) {
        EXPECT_EQ(b.position[1], 0.0) << b.name;
        for (const auto& n : b.nodes)
            node[b.name + "/" + n.name] = {b.position[0] + n.position[0], b.position[1] + n.position[1],
                                           b.position[2] + n.position[2]};
    }
    std::map<std::string, const hsm::MuscleSpec*> byName;
    for (const auto& mu : m.muscles) byName[mu.name] = &mu;
    int pairs = 0;
    for (const auto& [name, right] : byName) {
        if (name.size() < 2 || name.substr(name.size() - 2) != " R") continue;
        const auto it = byName.find(name.substr(0, name.size() - 2) + " L");
        ASSERT_NE(it, byName.end()) << name << " has no left twin";
        const hsm::MuscleSpec* left = it->second;
        ASSERT_EQ(right->path.size(), left->path.size()) << name;
        for (size_t k = 0; k < right->path.size(); ++k) {
            const hsm::Vec3d& r = node.at(right->path[k]);
            const hsm::Vec3d& l = node.at(left->path[k]);
            EXPECT_NEAR(r[0], l[0], 1e-9) << name << " point " << k;
            EXPECT_NEAR(r[1], -l[1], 1e-9) << name << " point " << k;
            EXPECT_NEAR(r[2], l[2], 1e-9) << name << " point " << k;
        }
        ++pairs;
    }
    EXPECT_EQ(pairs, 45);
}

// The multifidus (docs/models.md#multifidus): from the capsules of C4-C7 and T1 to the spinous processes
// two and four levels up (C2 the highest), 0.55 cm^2 each. Each fascicle pulls a spinous process down
// behind every joint it spans, so it extends every one of them: the moment of a unit pull about each joint
// centre (the disc's mid-point) is an extension, +y with x forward and z down (the head's pitch is negative
// in flexion). Its arm lies between the facets' distance behind the disc centre (8 mm of half endplate and
// 7 mm behind the body's wall, docs/models.md#geometry, less the line's slope: above 10 mm) and the spinous
// process's (below 30 mm), and it grows up the fascicle as the line nears the spinous process.
TEST(HcsmModel, MultifidusSpansTwoToFourLevelsAndExtendsEachOfThem)
{
    const hsm::ModelSpec m = hsm::loadScenario(kModels + "hcsm.xml").model;
    std::map<std::string, hsm::Vec3d> node;
    for (const auto& b : m.bodies)
        for (const auto& n : b.nodes)
            node[b.name + "/" + n.name] = {b.position[0] + n.position[0], b.position[1] + n.position[1],
                                           b.position[2] + n.position[2]};
    const std::vector<std::string> chain = {"Head", "C1", "C2", "C3", "C4", "C5", "C6", "C7", "T1"};
    const auto level = [&](const std::string& ref) {
        const std::string body = ref.substr(0, ref.find('/'));
        return int(std::find(chain.begin(), chain.end(), body) - chain.begin());
    };
    std::map<std::string, int> spans;
    int fascicles = 0;
    for (const auto& mu : m.muscles) {
        if (mu.name.rfind("multifidus ", 0) != 0) continue;
        ++fascicles;
        EXPECT_DOUBLE_EQ(mu.area, 0.55e-4) << mu.name;
        const int from = level(mu.path.front()), to = level(mu.path.back());
        EXPECT_TRUE(mu.path.front().find("/cl_") != std::string::npos) << mu.name;   // a facet capsule
        EXPECT_TRUE(mu.path.back().find("/isl_") != std::string::npos) << mu.name;   // a spinous process
        EXPECT_GE(to, 2) << mu.name;  // C2 or lower
        const int span = from - to;
        EXPECT_TRUE(span == 2 || span == 3 || span == 4) << mu.name << " spans " << span;
        ++spans[mu.name.substr(mu.name.size() - 1) + std::to_string(span)];
        ASSERT_EQ(int(mu.path.size()), span + 1) << mu.name;  // a sliding node on each vertebra in between
        double above = 0;
        for (int j = to; j < from; ++j) {  // the joint between chain[j] and chain[j+1], top down
            const std::string disc = chain[j] + "-" + chain[j + 1];
            const hsm::DiscSpec* d = nullptr;
            for (const auto& ds : m.discs) if (ds.name == "disc " + disc) d = &ds;
            ASSERT_NE(d, nullptr) << disc;
            // the straight segment of the path that crosses this joint: from the node on chain[j+1] up
            const hsm::Vec3d& a = node.at(mu.path[from - (j + 1)]);
            const hsm::Vec3d& b = node.at(mu.path[from - j]);
            const hsm::Vec3d& lo = node.at(d->lower);
            const hsm::Vec3d& up = node.at(d->upper);
            const hsm::Vec3d c = {(lo[0] + up[0]) / 2, (lo[1] + up[1]) / 2, (lo[2] + up[2]) / 2};
            // on the upper body, at b, the muscle pulls towards a
            const hsm::Vec3d f = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
            const double L = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
            const hsm::Vec3d r = {b[0] - c[0], b[1] - c[1], b[2] - c[2]};
            const double My = (r[2] * f[0] - r[0] * f[2]) / L;
            EXPECT_GT(My, 0.010) << mu.name << " about " << disc;
            EXPECT_LT(My, 0.030) << mu.name << " about " << disc;
            // higher up the fascicle is nearer the spinous process, farther behind the disc
            if (j > to) EXPECT_LT(My, above) << mu.name << " about " << disc;
            above = My;
        }
    }
    EXPECT_EQ(fascicles, 18);
    // deep (2 levels) from C4..T1, superficial (3: C5-C2; 4: C6-C2, C7-C3, T1-C4), per side
    EXPECT_EQ(spans["R2"], 5);
    EXPECT_EQ(spans["R3"], 1);
    EXPECT_EQ(spans["R4"], 3);
    EXPECT_EQ(spans["L2"], 5);
}

// Each lower joint's facets lie in the plane of the lower vertebra's superior facet as PMC2219934 Table 2
// measured it (docs/models.md#geometry): the plane's angle beta to the transverse plane and, seen from
// above, the angle alpha of its transverse line to the sagittal plane, the means of right and left. The
// facet's normal is computed here from the three nodes of its lower plate, in the joint's own axes:
// t along the disc (its two endplate nodes), e the model's x made normal to t.
TEST(HcsmModel, FacetPlanesHaveTheMeasuredOrientationOfEachLevel)
{
    using SimTK::Vec3;
    hsm::Simulation sim(hsm::loadScenarioString(t1Fixed("hcsm.xml"), "t1.xml"));  // the initial, upright pose
    const hsm::BuiltModel& model = sim.model();
    const SimTK::State& s = sim.state();
    sim.system().realize(s, SimTK::Stage::Position);
    const auto at = [&](const std::string& node) {
        const hsm::ModelNode n = model.node(node);
        return n.body.findStationLocationInGround(s, n.p_BS);
    };
    struct Row {
        const char *upper, *lower;
        double beta, alpha;  // deg, Table 2: (right + left) / 2; T1 takes C7's
    };
    const Row rows[] = {{"C2", "C3", (49.5 + 51.7) / 2, (69.8 + 70.9) / 2}, {"C3", "C4", (44.5 + 45.3) / 2, (77.2 + 79.8) / 2},
                        {"C4", "C5", (40.5 + 39.8) / 2, (91.8 + 90.7) / 2}, {"C5", "C6", (42.3 + 43.2) / 2, (92.3 + 93.5) / 2},
                        {"C6", "C7", (44.2 + 45.8) / 2, (94.5 + 94.3) / 2}, {"C7", "T1", (44.2 + 45.8) / 2, (94.5 + 94.3) / 2}};
    const double deg = 180 / SimTK::Pi;
    for (const Row& r : rows) {
        const std::string U = r.upper, L = r.lower;
        std::string u = U, l = L;
        u[0] = 'c', l[0] = (L == "T1" ? 't' : 'c');
        const Vec3 t = (at(U + "/disc_" + l) - at(L + "/disc_" + u)).normalize();  // up the spine
        const Vec3 e = (Vec3(1, 0, 0) - SimTK::dot(Vec3(1, 0, 0), t) * t).normalize();  // forward
        const Vec3 right = SimTK::cross(e, t);  // model y (right) made normal to t and e
        ASSERT_GT(SimTK::dot(right, Vec3(0, 1, 0)), 0.99) << L;
        for (const auto& [tag, side] : {std::pair<std::string, double>{"r", 1.0}, {"l", -1.0}}) {
            const std::string f = L + "/facet_" + u + "_" + tag;
            const Vec3 p1 = at(f + "1"), p2 = at(f + "2"), p3 = at(f + "3");
            Vec3 n = SimTK::cross(p2 - p1, p3 - p1).normalize();
            if (SimTK::dot(n, t) < 0) n = -n;  // the lower vertebra's superior facet faces up
            const double beta = std::acos(SimTK::dot(n, t)) * deg;
            // Horizontal part: back (-e), turned towards the midline (-side * right) by 90 deg - alpha.
            const double gamma = std::atan2(-side * SimTK::dot(n, right), -SimTK::dot(n, e)) * deg;
            EXPECT_NEAR(beta, r.beta, 0.02) << f;
            EXPECT_NEAR(gamma, 90 - r.alpha, 0.02) << f;
        }
    }
}
