#pragma once
/// @file SceneRecorder: what a viewer needs to animate a run — the model's geometry in body
/// coordinates, once, and at sampled rows the pose of every body and moving frame and the force
/// of every element (written as `scene.json`; docs/report.md#scene).

#include "hsm/model/Builder.h"

#include <SimTKsimbody.h>

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace hsm {

/// A point fixed in a carrier: a model body, a moving frame, or "ground".
struct ScenePoint {
    std::string carrier;
    SimTK::Vec3 p{0};  ///< m, in the carrier's frame (a body's: origin at its centre of mass)
};

/// One drawn element: a line (spring, disc), a polyline (muscle), a pentahedron (facet:
/// lower I J K then upper L M N) or a point (load cell).
struct SceneElement {
    std::string name;
    std::string kind;  ///< "spring", "disc", "facet", "muscle", "load_cell"
    std::string role;  ///< springs: "ligament" (declared in <model>) or "restraint" (<environment>); else ""
    std::vector<ScenePoint> points;
};

struct ScenePlane {
    std::string name;
    std::string carrier;
    SimTK::Vec3 p1{0}, p2{0}, p3{0};  ///< m, corners in the carrier's frame (p1 + s (p2 - p1) + t (p3 - p1), s, t in [0, 1])
};

/**
 * Samples a run for animation. Every `stride`-th recorded row is kept, and always the
 * row `lastRow` (the run's final one), so that at most about numRows / stride frames
 * are stored whatever the print interval.
 *
 * Per frame: X_GB of every body and moving frame as the position of its origin and a unit
 * quaternion (w, x, y, z), ground frame; and one force per element, N, tension positive:
 * a spring's or muscle's tension, a disc's axial force on its upper endplate along the
 * lower endplate's z (negative in compression), minus a facet's resultant (facets only
 * push). Load cells get no force (they are measurements drawn as a point).
 */
class SceneRecorder {
public:
    /// `scenario` is the one `model` was built from (for the springs' roles and the bodies'
    /// mass and inertia). Both must outlive the recorder.
    SceneRecorder(const Scenario& scenario, const BuiltModel& model, int stride = 1, long lastRow = -1);

    /// Row `rowIndex` (0 at the start time) of the run; kept if it is a sampled one.
    void record(const SimTK::MultibodySystem& system, const SimTK::State& state, long rowIndex);

    /// The stride that keeps at most `maxFrames` of `numRows` rows (>= 1).
    static int strideFor(long numRows, int maxFrames);

    int numFrames() const { return static_cast<int>(times_.size()); }
    const std::vector<double>& times() const { return times_; }
    const std::vector<std::string>& carriers() const { return carrierNames_; }
    const std::vector<SceneElement>& elements() const { return elements_; }
    const std::vector<ScenePlane>& planes() const { return planes_; }
    /// Pose of carrier c at frame f: x y z qw qx qy qz.
    const double* pose(int c, int f) const { return &poses_[(static_cast<size_t>(f) * carrierNames_.size() + c) * 7]; }
    /// Force of element e at frame f, N (NaN for a load cell).
    double force(int e, int f) const { return forces_[static_cast<size_t>(f) * elements_.size() + e]; }

    /// scene.json: {"format": "hsm-scene/1", "bodies", "frames", "ground_nodes", "elements", "planes",
    /// "time", "poses", "forces"} (docs/report.md#scene).
    void writeJson(std::ostream& out) const;

private:
    std::string carrierOf(SimTK::MobilizedBodyIndex i);  // names it on first sight

    const Scenario& scenario_;
    const BuiltModel& model_;
    int stride_;
    long lastRow_;
    std::map<SimTK::MobilizedBodyIndex, std::string> names_;  // every carrier but ground
    std::vector<std::string> carrierNames_;                   // bodies, then frames, then others
    std::vector<SimTK::MobilizedBodyIndex> carrierIndex_;
    std::vector<SceneElement> elements_;
    std::vector<ScenePlane> planes_;
    std::vector<double> times_, poses_, forces_;
    // scratch, reused every frame
    std::vector<CubicSpringStatus> springs_;
    std::vector<DiscBeamStatus> discs_;
    std::vector<MuscleStatus> muscles_;
};

}  // namespace hsm
