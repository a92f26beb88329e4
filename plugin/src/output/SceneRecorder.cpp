#include "hsm/output/SceneRecorder.h"

#include "hsm/output/NumberFormat.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <stdexcept>

using namespace SimTK;

namespace hsm {

namespace {

/// 9 significant digits: what a float32 (the report's storage) needs to come out as the
/// float32 of the exact value, so the animation agrees with results.csv to float precision.
constexpr int kDigits = 9;

void putNumber(std::ostream& out, double x)
{
    if (!std::isfinite(x)) {
        out << "null";
        return;
    }
    char buf[kMaxNumberChars];
    out.write(buf, static_cast<std::streamsize>(formatNumberTo(buf, x, kDigits)));
}

void putVec(std::ostream& out, const Vec3& v)
{
    out << '[';
    for (int k = 0; k < 3; ++k) {
        if (k) out << ',';
        putNumber(out, v[k]);
    }
    out << ']';
}

std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

void putPoint(std::ostream& out, const ScenePoint& p)
{
    out << "{\"body\":" << quoted(p.carrier) << ",\"p\":";
    putVec(out, p.p);
    out << '}';
}

Vec3 vec(const Vec3d& v) { return Vec3(v[0], v[1], v[2]); }

}  // namespace

SceneRecorder::SceneRecorder(const Scenario& scenario, const BuiltModel& model, int stride, long lastRow)
    : scenario_(scenario), model_(model), stride_(stride < 1 ? 1 : stride), lastRow_(lastRow)
{
    for (int i = 0; i < model.numBodies(); ++i) {
        names_[model.body(i).getMobilizedBodyIndex()] = model.bodyName(i);
        carrierNames_.push_back(model.bodyName(i));
        carrierIndex_.push_back(model.body(i).getMobilizedBodyIndex());
    }
    for (const std::string& f : model.frameNames()) {
        names_[model.frame(f).getMobilizedBodyIndex()] = f;
        carrierNames_.push_back(f);
        carrierIndex_.push_back(model.frame(f).getMobilizedBodyIndex());
    }
    const PlaneContactSet& planes = model.planes();
    for (int i = 0; i < planes.size(); ++i) {
        const PlaneParams& p = planes.params(i);
        planes_.push_back({p.name, carrierOf(p.carrier), p.p1, p.p2, p.p3});
    }

    const CubicSpringSet& springs = model.springs();
    for (int i = 0; i < springs.size(); ++i) {
        const CubicSpringParams& p = springs.params(i);
        const bool restraint = i < static_cast<int>(scenario.model.springs.size()) && scenario.model.springs[i].in_environment;
        elements_.push_back({p.name, "spring", restraint ? "restraint" : "ligament",
                             {{carrierOf(p.bodyA), p.p_AS}, {carrierOf(p.bodyB), p.p_BS}}});
    }
    const DiscBeamSet& discs = model.discs();
    for (int i = 0; i < discs.size(); ++i) {
        const DiscBeamParams& p = discs.params(i);
        elements_.push_back({p.name, "disc", "", {{carrierOf(p.bodyI), p.X_IF.p()}, {carrierOf(p.bodyJ), p.X_JF.p()}}});
    }
    const HydrodynamicFacetSet& facets = model.facets();
    for (int i = 0; i < facets.size(); ++i) {
        const HydrodynamicFacetParams& p = facets.params(i);
        SceneElement e{p.name, "facet", "", {}};
        for (const Vec3& v : p.p_lower) e.points.push_back({carrierOf(p.lowerBody), v});
        for (const Vec3& v : p.p_upper) e.points.push_back({carrierOf(p.upperBody), v});
        elements_.push_back(std::move(e));
    }
    const MuscleSet& muscles = model.muscles();
    for (int i = 0; i < muscles.size(); ++i) {
        const MuscleParams& p = muscles.params(i);
        SceneElement e{p.name, "muscle", "", {}};
        for (const MusclePathPoint& q : p.path) e.points.push_back({carrierOf(q.body), q.p_BS});
        elements_.push_back(std::move(e));
    }
    const LoadCellSet& cells = model.loadCells();
    for (int i = 0; i < cells.size(); ++i) {
        const LoadCellParams& p = cells.params(i);
        elements_.push_back({p.name, "load_cell", "", {{carrierOf(p.frameBody), p.X_BC.p()}}});
    }
    // A carrier met only through an element (a host body of an embedded model) is animated too.
    for (const auto& [index, name] : names_)
        if (std::find(carrierNames_.begin(), carrierNames_.end(), name) == carrierNames_.end()) {
            carrierNames_.push_back(name);
            carrierIndex_.push_back(index);
        }
}

std::string SceneRecorder::carrierOf(MobilizedBodyIndex i)
{
    if (i == GroundIndex) return "ground";
    auto it = names_.find(i);
    if (it != names_.end()) return it->second;
    // Not a body or a declared frame: a plane's own frame carries the plane's name, anything
    // else (the host of an embedded model) its index.
    for (int k = 0; k < model_.planes().size(); ++k)
        if (model_.planes().params(k).carrier == i) {
            const std::string name = model_.planes().params(k).name;
            names_[i] = name;
            return name;
        }
    const std::string name = "mobilized body " + std::to_string(static_cast<int>(i));
    names_[i] = name;
    return name;
}

int SceneRecorder::strideFor(long numRows, int maxFrames)
{
    if (maxFrames < 1 || numRows <= maxFrames) return 1;
    return static_cast<int>((numRows + maxFrames - 1) / maxFrames);
}

void SceneRecorder::record(const MultibodySystem& system, const State& state, long rowIndex)
{
    if (rowIndex % stride_ != 0 && rowIndex != lastRow_) return;
    system.realize(state, Stage::Velocity);
    const SimbodyMatterSubsystem& matter = system.getMatterSubsystem();
    times_.push_back(state.getTime());
    for (MobilizedBodyIndex i : carrierIndex_) {
        const Transform& X_GB = matter.getMobilizedBody(i).getBodyTransform(state);
        const Quaternion q = X_GB.R().convertRotationToQuaternion();
        for (int k = 0; k < 3; ++k) poses_.push_back(X_GB.p()[k]);
        for (int k = 0; k < 4; ++k) poses_.push_back(q[k]);
    }
    model_.springs().statuses(state, springs_);
    model_.discs().statuses(state, discs_);
    model_.muscles().statuses(state, muscles_);
    for (const CubicSpringStatus& s : springs_) forces_.push_back(s.tension);
    for (const DiscBeamStatus& d : discs_) forces_.push_back(-d.force_I[2]);
    for (int i = 0; i < model_.facets().size(); ++i) forces_.push_back(-model_.facets().status(state, i).force);
    for (const MuscleStatus& m : muscles_) forces_.push_back(m.force);
    for (int i = 0; i < model_.loadCells().size(); ++i) forces_.push_back(std::numeric_limits<double>::quiet_NaN());
}

void SceneRecorder::writeJson(std::ostream& out) const
{
    const ModelSpec& m = scenario_.model;
    out << "{\"format\":\"hsm-scene/1\",\n\"bodies\":[";
    for (size_t i = 0; i < m.bodies.size(); ++i) {
        const BodySpec& b = m.bodies[i];
        out << (i ? ",\n" : "\n") << "{\"name\":" << quoted(b.name) << ",\"mass\":";
        putNumber(out, b.mass);
        out << ",\"inertia\":";
        putVec(out, vec(b.inertia));
        out << ",\"nodes\":[";
        for (size_t k = 0; k < b.nodes.size(); ++k) {
            out << (k ? "," : "") << "{\"name\":" << quoted(b.nodes[k].name) << ",\"p\":";
            putVec(out, vec(b.nodes[k].position));
            out << '}';
        }
        out << "]}";
    }
    out << "],\n\"frames\":[";
    // Every carrier that is not a model body: the declared frames, a plane's own frame (named as
    // the plane), an embedded model's host.
    for (size_t c = static_cast<size_t>(model_.numBodies()); c < carrierNames_.size(); ++c)
        out << (c > static_cast<size_t>(model_.numBodies()) ? "," : "") << "{\"name\":" << quoted(carrierNames_[c]) << ",\"nodes\":[]}";
    out << "],\n\"ground_nodes\":[";
    for (size_t i = 0; i < m.fixed_nodes.size(); ++i) {
        out << (i ? "," : "") << "{\"name\":" << quoted(m.fixed_nodes[i].name) << ",\"p\":";
        putVec(out, vec(m.fixed_nodes[i].position));
        out << '}';
    }
    out << "],\n\"elements\":[";
    for (size_t i = 0; i < elements_.size(); ++i) {
        const SceneElement& e = elements_[i];
        out << (i ? ",\n" : "\n") << "{\"name\":" << quoted(e.name) << ",\"kind\":" << quoted(e.kind);
        if (!e.role.empty()) out << ",\"role\":" << quoted(e.role);
        out << ",\"points\":[";
        for (size_t k = 0; k < e.points.size(); ++k) {
            if (k) out << ',';
            putPoint(out, e.points[k]);
        }
        out << "]}";
    }
    out << "],\n\"planes\":[";
    for (size_t i = 0; i < planes_.size(); ++i) {
        const ScenePlane& p = planes_[i];
        out << (i ? "," : "") << "{\"name\":" << quoted(p.name) << ",\"frame\":" << quoted(p.carrier) << ",\"points\":[";
        putVec(out, p.p1);
        out << ',';
        putVec(out, p.p2);
        out << ',';
        putVec(out, p.p3);
        out << "]}";
    }
    out << "],\n\"time\":[";
    for (size_t f = 0; f < times_.size(); ++f) {
        if (f) out << ',';
        char buf[kMaxNumberChars];
        out.write(buf, static_cast<std::streamsize>(formatNumberTo(buf, times_[f], 15)));
    }
    out << "],\n\"poses\":{";
    const int nf = numFrames();
    for (size_t c = 0; c < carrierNames_.size(); ++c) {
        out << (c ? ",\n" : "\n") << quoted(carrierNames_[c]) << ":[";
        for (int f = 0; f < nf; ++f)
            for (int k = 0; k < 7; ++k) {
                if (f || k) out << ',';
                putNumber(out, pose(static_cast<int>(c), f)[k]);
            }
        out << ']';
    }
    out << "},\n\"forces\":{";
    bool first = true;
    for (size_t e = 0; e < elements_.size(); ++e) {
        if (elements_[e].kind == "load_cell") continue;
        out << (first ? "\n" : ",\n") << quoted(elements_[e].name) << ":[";
        first = false;
        for (int f = 0; f < nf; ++f) {
            if (f) out << ',';
            putNumber(out, force(static_cast<int>(e), f));
        }
        out << ']';
    }
    out << "}}\n";
}

}  // namespace hsm
