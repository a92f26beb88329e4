#pragma once
/// @file Spec: the plain data read from HSM XML files, before anything is built.
/// No Simbody types here, so a Spec can be read, validated, edited and written
/// by tools that never link the engine. Units are SI (kg, m, s, N, rad) except
/// where a member name says otherwise (e.g. `orientation_deg`). Every element
/// remembers the file and line it came from, for error messages.

#include "hsm/elements/SpringType.h"
#include "hsm/model/Diagnostics.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace hsm {

using Vec3d = std::array<double, 3>;

/// A secondary node: a point fixed in a body (spec 4.2.1).
struct NodeSpec {
    std::string name;
    Vec3d position{0, 0, 0};  ///< m, in the body frame, relative to the centre of mass
    SourceLoc loc;
};

/// A rigid body (spec 4.2.1): origin at the centre of mass, 6 degrees of freedom.
struct BodySpec {
    std::string name;
    double mass = 0;                  ///< kg
    Vec3d inertia{0, 0, 0};           ///< kg m^2, Ixx Iyy Izz about the centre of mass, body frame
    Vec3d products{0, 0, 0};          ///< kg m^2, Ixy Ixz Iyz (tensor entries, not negated)
    Vec3d position{0, 0, 0};          ///< m, centre of mass in the model frame
    Vec3d orientation_deg{0, 0, 0};   ///< deg, yaw (z), pitch (y), roll (x), body-fixed z-y-x
    Vec3d velocity{0, 0, 0};          ///< m/s, centre-of-mass velocity in the model frame
    Vec3d angular_velocity{0, 0, 0};  ///< rad/s, in the model frame
    std::vector<NodeSpec> nodes;
    std::string source;               ///< where the values come from
    SourceLoc loc;
};

/// A rigid mass fixed to a body (a helmet, a head-mounted device): it adds to the body's mass
/// properties and has no frame, nodes or state of its own (Builder.h, docs/file-format.md).
struct AttachedMassSpec {
    std::string name;
    std::string body;               ///< the body it is fixed to
    double mass = 0;                ///< kg (0: none)
    Vec3d com{0, 0, 0};             ///< m, its centre of mass relative to the body's, body frame
    Vec3d gyration{0, 0, 0};        ///< m, radii of gyration kx ky kz about its own centre of mass, body axes
    std::string source;
    SourceLoc loc;
};

/// A damped cubic spring between two nodes (spec 4.2.2).
struct SpringSpec {
    std::string name;
    SpringType type = SpringType::Dual;
    double k1 = 0;                               ///< N/m
    double k2 = 0;                               ///< N/m^3
    std::optional<double> damping_ratio;         ///< zeta, dimensionless
    std::optional<double> damping_coefficient;   ///< N s/m
    std::optional<double> slack_length;          ///< m
    std::optional<double> reference_strain;      ///< initial strain (L_init - L0)/L0
    std::optional<double> damping_ramp;          ///< m; one-sided springs only
    std::string from, to;                        ///< "Body/node" or "ground/node"
    bool in_environment = false;                 ///< declared in <environment>
    std::string source;
    SourceLoc loc;
};

enum class DiscType { Disc, Rib };

/// An intervertebral disc (beam) element between two endplate nodes (spec 4.2.5).
struct DiscSpec {
    std::string name;
    DiscType type = DiscType::Disc;
    std::string lower, upper;               ///< "Body/node"
    double axial = 0;                       ///< N/m at d_z = 0 (and along a side without its own stiffness)
    std::optional<double> axial_tension;    ///< N/m in distraction (d_z > 0); unset: axial
    std::optional<double> axial_blend;      ///< m, distraction over which the stiffness goes from axial to axial_tension
    std::optional<double> axial_compression;        ///< N/m in compression (d_z < 0), reached over axial_compression_blend; unset: axial
    std::optional<double> axial_compression_blend;  ///< m, compression over which the stiffness goes from axial to axial_compression
    std::optional<double> preload_factor;      ///< stiffening of bending, shear and torsion at and beyond preload_saturation; unset: none
    std::optional<double> preload_saturation;  ///< N, axial compressive force at which preload_factor is reached
    std::array<double, 2> bending{0, 0};    ///< N m/rad about disc x, y
    double torsion = 0;                     ///< N m/rad
    std::array<double, 2> shear{0, 0};      ///< Timoshenko shear factors for shear along x, y
    Vec3d rotation_cubic{0, 0, 0};          ///< N m/rad^3, cubic stiffening about disc x, y, z
    std::optional<Vec3d> rotation_stop_stiffness;  ///< N m/rad about disc x, y, z, reached past a stop; unset: no stops
    std::optional<Vec3d> rotation_stop_positive;   ///< rad (>= 0), where each axis's stop on the positive side begins
    std::optional<Vec3d> rotation_stop_negative;   ///< rad (>= 0), magnitude of where the negative side's stop begins
    std::optional<double> rotation_stop_blend;     ///< rad, rotation past a stop over which its stiffness is reached
    std::array<double, 2> damping{0, 0};    ///< damping ratios: axial, bending-and-torsion
    std::optional<double> shear_damping;    ///< damping ratio of shear; default the axial one
    std::string source;
    SourceLoc loc;
};

/// A hydrodynamic facet between three nodes on a lower body and three on an upper one (spec 4.2.4).
struct FacetSpec {
    std::string name;
    std::array<std::string, 3> lower, upper;  ///< "Body/node", I J K and L M N
    double bulk_modulus = 0;                  ///< Pa
    double damping = 0;                       ///< s
    bool centroid_line = false;               ///< HSM-PC's force model instead of virtual work
    bool hyperbolic = false;                  ///< pressure_law="hyperbolic" instead of the spec's linear law
    std::optional<double> instantaneous_modulus;  ///< Pa, B_i of the relaxing branch
    std::optional<double> relaxation_time;        ///< s, its tau
    std::string source;
    SourceLoc loc;
};

/// A point fixed in the model frame (ground), for restraints and anchors.
struct FixedNodeSpec {
    std::string name;
    Vec3d position{0, 0, 0};  ///< m, in the model frame
    SourceLoc loc;
};

/// Named constants of the Apter-Graessley muscle; keys are the XML attribute names.
struct MuscleMaterialSpec {
    std::string name;
    std::vector<std::pair<std::string, double>> values;
    bool hill = false;  ///< type="hill"
    std::vector<std::pair<std::string, double>> hill_values;  ///< the Hill constants given or defaulted (hillParameterTable names)
    std::string source;
    SourceLoc loc;
};

/// A forcing function (spec 4.3.2) as read; the table is already loaded and filtered.
struct ForcingSpec {
    std::string shape, type;                          ///< as in the file
    double begin = 0, end = 0, peak = 0;              ///< s
    bool hasEnd = false, hasPeak = false;
    double offset = 0, amplitude = 1;                 ///< f's unit
    std::vector<std::pair<double, double>> table;     ///< (s, f's unit)
    bool hold = false;                                ///< user table extrapolation
    SourceLoc loc;
};

/// A virtual load cell: the load the model's own elements apply to a group of
/// bodies (the part above a cut), reduced to a node, in a frame on that node's body.
struct LoadCellSpec {
    std::string name;
    std::vector<std::string> bodies;  ///< the bodies above the cut
    std::string at;                   ///< "Body/node": the reference point; its body carries the cell frame
    Vec3d orientation_deg{0, 0, 0};   ///< yaw pitch roll of the cell frame in that body's frame
    std::string source;
    SourceLoc loc;
};

/// A tolerance limit on one output channel (spec 7.2's "failure event"): a run reports when
/// the channel leaves [min, max], and goes on.
struct LimitSpec {
    std::string element;               ///< element name (any type)
    std::string quantity;              ///< channel quantity, e.g. "Fz", "force", "rotation.y"
    std::optional<double> min, max;    ///< SI (angles in degrees, as the channels)
    std::string source;
    SourceLoc loc;
    /// The channel's name: element.quantity.
    std::string channel() const { return element + "." + quantity; }
};

/// A muscle (spec 4.2.3), of the Apter-Graessley or the Hill-type material.
struct MuscleSpec {
    std::string name;
    std::vector<std::string> path;   ///< "Body/node", origin first
    double area = 0;                 ///< m^2
    std::string material = "default";
    double stimulus = 0;             ///< 1/s
    std::vector<std::pair<double, double>> stimulus_table;  ///< (s, 1/s)
    std::optional<ForcingSpec> stimulus_forcing;           ///< S(t) as a forcing-function shape (no `type`)
    bool passive = false;
    bool postural = false;           ///< control="postural"
    std::optional<double> latency;   ///< s
    std::vector<std::pair<std::string, double>> overrides;  ///< material constants given on the muscle
    std::vector<std::pair<std::string, double>> hill_overrides;  ///< Hill constants given on the muscle
    std::string source;
    SourceLoc loc;
};

/// One <translation> of a frame: along a fixed model-frame direction, at constant speed or as its forcing says.
struct TranslationSpec {
    Vec3d direction{1, 0, 0};
    double velocity = 0;  ///< m/s: constant speed, or the initial speed under an acceleration forcing
    std::optional<ForcingSpec> forcing;
    SourceLoc loc;
};

/// A massless frame (a sled, a seat, T1's drive): translating at constant speed or as forcing functions
/// say, along one direction (direction, velocity, forcing) or up to three (translations), optionally turning.
struct FrameSpec {
    std::string name;
    Vec3d direction{1, 0, 0};
    double velocity = 0;  ///< m/s: constant speed, or the initial speed under an acceleration forcing
    std::optional<ForcingSpec> forcing;
    std::vector<TranslationSpec> translations;  ///< if given, these instead of direction, velocity, forcing
    std::optional<ForcingSpec> rotation;   ///< angle about rotation_axis through rotation_center
    Vec3d rotation_axis{0, 1, 0};
    Vec3d rotation_center{0, 0, 0};
    SourceLoc rotation_loc;
    std::vector<NodeSpec> nodes;  ///< points fixed in the frame, model frame at the start
    SourceLoc loc;
};

/// The motion of one body node along a direction, prescribed by a forcing function.
struct NodeMotionSpec {
    std::string node;    ///< "Body/node"
    FrameSpec drive;     ///< name, direction, initial speed and forcing, as for a frame
    SourceLoc loc;
};

/// A force or moment on a body node following a forcing function.
struct LoadSpec {
    std::string name, node;
    Vec3d direction{1, 0, 0};
    bool moment = false;
    std::optional<ForcingSpec> forcing;
    SourceLoc loc;
};

/// A body fixed to a frame in its initial relative pose.
struct WeldSpec {
    std::string name, body, frame;
    SourceLoc loc;
};

/// A bounded contact plane (spec 4.3.1).
struct PlaneSpec {
    std::string name;
    std::string frame = "ground";
    std::string body;       ///< non-empty: the plane is fixed in this body (and `frame` is unused)
    bool in_model = false;  ///< declared in <model> (part of the anatomy) rather than in <environment>
    Vec3d p1{0, 0, 0}, p2{0, 0, 0}, p3{0, 0, 0};  ///< m, model frame at the start
    double stiffness = 0;  ///< N/m
    double damping = 0;    ///< N s/m
    double onset = 0;      ///< 1/m
    double friction = 0;   ///< 1
    double slip_velocity = 1e-3;  ///< m/s
    std::string source;           ///< where the values come from
    SourceLoc loc;
};

/// Degrees of freedom of one body held fixed in the model frame (spec 4.3).
/// Order: x, y, z translation, then rotation about x, y, z.
struct ConstraintSpec {
    std::string name;
    std::string body;
    std::array<bool, 6> axes{false, false, false, false, false, false};
    SourceLoc loc;
};

/// The anatomy (bodies, nodes, springs) plus its environment (fixed nodes,
/// restraint springs, DOF constraints). Later element types join here.
struct ModelSpec {
    std::string name;
    std::vector<BodySpec> bodies;
    std::vector<AttachedMassSpec> attached_masses;
    std::vector<SpringSpec> springs;
    std::vector<DiscSpec> discs;
    std::vector<FacetSpec> facets;
    std::vector<MuscleMaterialSpec> muscle_materials;
    std::vector<MuscleSpec> muscles;
    std::vector<LoadCellSpec> load_cells;
    std::vector<LimitSpec> limits;
    std::vector<FixedNodeSpec> fixed_nodes;
    std::vector<ConstraintSpec> constraints;
    std::vector<FrameSpec> frames;
    std::vector<PlaneSpec> planes;
    std::vector<WeldSpec> welds;
    std::vector<NodeMotionSpec> node_motions;
    std::vector<LoadSpec> loads;
    SourceLoc loc;
};

enum class IntegratorKind { RungeKuttaMerson, RungeKuttaMersonSimbody, RungeKuttaFeldberg, RungeKutta3, CPodesBDF, Verlet, SemiExplicitEuler2 };
/// rk-merson's step-size rule (hsm/sim/MersonStepper.h): a PI controller, or Simbody's own rule.
enum class StepControl { PI, Simbody };
/// How the rows' states are made: rk-merson's dense output between its own steps, or a step ending at each row.
enum class RowTiming { Interpolated, Exact };
enum class OutputUnits { SI, English };
enum class ElementKind { Body, Spring, Disc, Facet, Plane, Muscle, LoadCell, Frame };

/// Which channels to record for one element type.
struct OutputRequest {
    ElementKind kind = ElementKind::Body;
    std::vector<std::string> quantities;  ///< e.g. "position"; empty = every quantity
    std::vector<std::string> names;       ///< element names; empty = every element
    SourceLoc loc;
};

enum class SettleMethod { Dynamic, Static };

/// A reference band for one output channel (e.g. volunteers' mean +- SD), read from a CSV file:
/// the run report draws it over the channel's plot (docs/report.md#corridors).
struct CorridorSpec {
    std::string element;     ///< element name (any type)
    std::string quantity;    ///< channel quantity, e.g. "acceleration.x"
    std::string file;        ///< the CSV file, resolved
    std::string label;       ///< legend text
    std::string source;
    bool fromStart = false;  ///< baseline="start": the band is a change from the channel's value at the start time
    std::vector<double> t;       ///< s, strictly increasing
    std::vector<double> lower, upper;  ///< the band, in the channel's unit (SI, angles in degrees)
    std::vector<double> mean;    ///< the band's centre line, if the file gives one (else empty)
    SourceLoc loc;
    std::string channel() const { return element + "." + quantity; }
};

/// How a model settles under gravity before a run (hsm settle).
struct SettleSpec {
    SettleMethod method = SettleMethod::Dynamic;
    double max_time = 10;          ///< s
    double kinetic_energy = 1e-6;  ///< J
    double speed = 1e-3;           ///< m/s (and 10x this in rad/s)
    double hold = 0.1;             ///< s the thresholds must hold for
};

struct SimulationSpec {
    bool present = false;
    double start = 0;                 ///< s
    double end = 0;                   ///< s
    double print_interval = 0;        ///< s
    double accuracy = 1e-4;           ///< relative error tolerance of the integrator
    std::optional<double> max_step;   ///< s
    std::optional<double> min_step;   ///< s
    IntegratorKind integrator = IntegratorKind::RungeKuttaMerson;
    std::optional<StepControl> step_control;  ///< rk-merson only; not given: PI
    std::optional<RowTiming> rows;            ///< Interpolated: rk-merson only; not given: Exact
    double gravity_g = 1.0;           ///< multiples of standard gravity 9.80665 m/s^2
    Vec3d gravity_direction{0, 0, 1}; ///< model frame; +z is down
    OutputUnits units = OutputUnits::SI;
    std::vector<OutputRequest> outputs;  ///< empty = everything
    std::vector<CorridorSpec> corridors; ///< reference bands for the report (their channels are always recorded)
    std::string initial_state;        ///< path of a state file to start from (resolved), or ""
    SettleSpec settle;
    SourceLoc loc;
};

/// Everything one run needs: the model with its environment, and the simulation.
struct Scenario {
    ModelSpec model;
    SimulationSpec simulation;
    std::vector<std::string> files;  ///< every file read, the top one first
    bool incomplete = false;         ///< a file could not be opened or parsed: parts of the input are missing
    /// What the settled state depends on, canonically written (model, environment
    /// and gravity; not forcing histories, stimuli, sources or the run's times).
    std::string settledStateBasis;
};

const char* toString(SpringType t);
const char* toString(IntegratorKind i);
const char* toString(StepControl c);
const char* toString(RowTiming r);
const char* toString(ElementKind k);
/// The quantities an element type records (the names <output quantities> and <limit quantity> use).
const std::vector<std::string>& channelQuantities(ElementKind k);
/// The type of the element called `name` (bodies first, then springs, discs, facets, planes,
/// muscles, load cells), or none.
std::optional<ElementKind> elementKindOf(const ModelSpec& model, const std::string& name);
/// The components of one of those quantities ("x y z", "yaw pitch roll"), empty for a scalar.
std::vector<std::string> channelComponents(ElementKind k, const std::string& quantity);

}  // namespace hsm
