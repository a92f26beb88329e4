#include "hsm/output/RunDescription.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

namespace hsm {

namespace {

nlohmann::json elementKinds(const ModelSpec& m)
{
    nlohmann::json j = nlohmann::json::object();
    const auto add = [&j](const auto& list, ElementKind k) {
        for (const auto& e : list) j[e.name] = toString(k);
    };
    // A plane that moves with a frame of its own name records as the plane (the recorder leaves
    // that frame out): frames first, so that the plane's entry wins.
    add(m.frames, ElementKind::Frame);
    add(m.bodies, ElementKind::Body);
    add(m.springs, ElementKind::Spring);
    add(m.discs, ElementKind::Disc);
    add(m.facets, ElementKind::Facet);
    add(m.planes, ElementKind::Plane);
    add(m.muscles, ElementKind::Muscle);
    add(m.load_cells, ElementKind::LoadCell);
    return j;
}

}  // namespace

void writeRunDescription(std::ostream& out, const Scenario& sc, const RunStatus& status, const std::string& hsmVersion)
{
    nlohmann::json j;
    j["format"] = "hsm-run/1";
    const std::string top = sc.files.empty() ? "" : sc.files.front();
    j["title"] = sc.model.name.empty() ? std::filesystem::path(top).stem().string() : sc.model.name;
    j["hsm_version"] = hsmVersion;
    j["scenario"] = top;
    j["status"] = {{"completed", status.completed}, {"end_time", status.endTime}, {"failure", status.failure}};
    j["element_kinds"] = elementKinds(sc.model);
    j["inputs"] = nlohmann::json::array();
    for (const std::string& f : sc.files) {
        std::ifstream in(f, std::ios::binary);
        std::ostringstream text;
        if (in) text << in.rdbuf();
        j["inputs"].push_back({{"path", f}, {"text", in ? nlohmann::json(text.str()) : nlohmann::json(nullptr)}});
    }
    j["corridors"] = nlohmann::json::array();
    for (const CorridorSpec& c : sc.simulation.corridors)
        j["corridors"].push_back({{"channel", c.channel()}, {"label", c.label}, {"source", c.source}, {"file", c.file},
                                  {"baseline", c.fromStart ? "start" : "zero"}, {"time", c.t}, {"lower", c.lower},
                                  {"upper", c.upper}, {"mean", c.mean}});
    // Input texts may hold any byte: replace what is not UTF-8 rather than fail.
    out << j.dump(1, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
}

}  // namespace hsm
