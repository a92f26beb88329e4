#include "hsm/model/Spec.h"

namespace hsm {

const char* toString(SpringType t)
{
    switch (t) {
    case SpringType::Tension: return "tension";
    case SpringType::Compression: return "compression";
    case SpringType::Dual: return "dual";
    }
    return "";
}

const char* toString(IntegratorKind i)
{
    switch (i) {
    case IntegratorKind::RungeKuttaMerson: return "rk-merson";
    case IntegratorKind::RungeKuttaMersonSimbody: return "rk-merson-simbody";
    case IntegratorKind::RungeKuttaFeldberg: return "rk-feldberg";
    case IntegratorKind::RungeKutta3: return "rk3";
    case IntegratorKind::CPodesBDF: return "cpodes-bdf";
    case IntegratorKind::Verlet: return "verlet";
    case IntegratorKind::SemiExplicitEuler2: return "semi-explicit-euler2";
    }
    return "";
}

const char* toString(StepControl c)
{
    return c == StepControl::Simbody ? "simbody" : "pi";
}

const char* toString(RowTiming r)
{
    return r == RowTiming::Exact ? "exact" : "interpolated";
}

const char* toString(ElementKind k)
{
    switch (k) {
    case ElementKind::Body: return "body";
    case ElementKind::Spring: return "spring";
    case ElementKind::Disc: return "disc";
    case ElementKind::Facet: return "facet";
    case ElementKind::Plane: return "plane";
    case ElementKind::Muscle: return "muscle";
    case ElementKind::LoadCell: return "load_cell";
    case ElementKind::Frame: return "frame";
    }
    return "";
}

const std::vector<std::string>& channelQuantities(ElementKind k)
{
    static const std::vector<std::string> body = {"position",    "velocity",         "acceleration",
                                                  "orientation", "angular_velocity", "angular_acceleration"};
    static const std::vector<std::string> spring = {"force", "length"};
    static const std::vector<std::string> disc = {"force", "moment", "rotation", "axial_strain",
                                                  "Fx",    "Fy",     "Fz",       "Mx", "My", "Mz"};
    static const std::vector<std::string> facet = {"volume", "pressure", "force"};
    static const std::vector<std::string> plane = {"position", "force", "penetration"};
    static const std::vector<std::string> muscle = {"stimulus", "stress", "activation", "strain", "strain_rate", "force", "length"};
    static const std::vector<std::string> cell = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
    switch (k) {
    case ElementKind::Body: return body;
    case ElementKind::Frame: return body;  // a frame is a (massless) mobilized body
    case ElementKind::Spring: return spring;
    case ElementKind::Disc: return disc;
    case ElementKind::Facet: return facet;
    case ElementKind::Plane: return plane;
    case ElementKind::Muscle: return muscle;
    case ElementKind::LoadCell: return cell;
    }
    return cell;
}

std::vector<std::string> channelComponents(ElementKind k, const std::string& q)
{
    if (k == ElementKind::Frame) k = ElementKind::Body;
    const bool vec = (k == ElementKind::Body && q != "orientation") ||
                     (k == ElementKind::Disc && (q == "force" || q == "moment" || q == "rotation")) ||
                     (k == ElementKind::Plane && q != "penetration");
    if (vec) return {"x", "y", "z"};
    if (k == ElementKind::Body) return {"yaw", "pitch", "roll"};
    return {};
}

std::optional<ElementKind> elementKindOf(const ModelSpec& m, const std::string& name)
{
    const auto has = [&](const auto& list) {
        for (const auto& e : list)
            if (e.name == name) return true;
        return false;
    };
    if (has(m.bodies)) return ElementKind::Body;
    if (has(m.springs)) return ElementKind::Spring;
    if (has(m.discs)) return ElementKind::Disc;
    if (has(m.facets)) return ElementKind::Facet;
    if (has(m.planes)) return ElementKind::Plane;
    if (has(m.muscles)) return ElementKind::Muscle;
    if (has(m.load_cells)) return ElementKind::LoadCell;
    if (has(m.frames)) return ElementKind::Frame;
    return std::nullopt;
}

}  // namespace hsm
