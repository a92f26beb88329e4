#include "hsm/model/Schema.h"

#include "hsm/elements/MuscleSet.h"

#include <cstdio>
#include <deque>

#include <sstream>

namespace hsm {
namespace {

constexpr bool REQ = true;
constexpr bool OPT = false;
using K = ValueKind;
using R = Range;

std::vector<AttributeDef> muscleMaterialAttributes(bool withDefaults)
{
    static std::vector<std::string> defaults;  // keeps the default texts alive
    std::vector<AttributeDef> out;
    const MuscleParams base;
    defaults.reserve(64);
    for (const auto& d : apterParameterTable()) {
        const char* def = nullptr;
        if (withDefaults) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%g", base.*(d.member));
            defaults.push_back(buf);
            def = defaults.back().c_str();
        }
        out.push_back({d.name, K::Real, d.unit, OPT, def, R::NonNegative, "", d.doc});
    }
    return out;
}

/// The Hill constants: on a muscle_material with their defaults (none for the
/// three a Hill muscle must be given), on a muscle without (overrides).
std::vector<AttributeDef> hillAttributes(bool withDefaults)
{
    static std::deque<std::string> defaults;  // keeps the texts alive (a deque never moves its elements)
    std::vector<AttributeDef> out;
    const HillMuscleParams base;
    for (const auto& d : hillParameterTable()) {
        const char* def = nullptr;
        if (withDefaults && !d.requiredForHill) {
            char buf[32];
            std::snprintf(buf, sizeof buf, "%g", base.*(d.member));
            defaults.push_back(buf);
            def = defaults.back().c_str();
        }
        std::string doc = std::string("Hill: ") + d.doc + (d.requiredForHill ? " Required for type `hill`." : "");
        defaults.push_back(doc);
        out.push_back({d.name, K::Real, d.unit, OPT, def, d.member == &HillMuscleParams::reflexGain ? R::Any : R::NonNegative,
                       "", defaults.back().c_str()});
    }
    return out;
}

std::vector<ElementDef> makeSchema()
{
    std::vector<AttributeDef> material = {
        {"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique material name."},
        {"source", K::Text, "", OPT, nullptr, R::Any, "", "Where the values come from."},
        {"type", K::Choice, "", OPT, "apter", R::Any, "apter|hill",
         "apter: the Apter-Graessley material (docs/theory.md §12); hill: the rigid-tendon Hill-type muscle of "
         "docs/hill-muscle.md, with excitation e = clamp(S + k2h x, 0, 1) from the stimulus S (dimensionless then)."}};
    for (const auto& a : muscleMaterialAttributes(true)) material.push_back(a);
    for (const auto& a : hillAttributes(true)) material.push_back(a);
    std::vector<AttributeDef> muscle = {
        {"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique muscle name."},
        {"path", K::Words, "", REQ, nullptr, R::Any, "",
         "Origin, sliding nodes and insertion, `Body/node` separated by spaces, or by `;` when a body or node name "
         "contains a space (`Head/left mastoid; C2/spinous process`)."},
        {"area", K::Real, "m^2", REQ, nullptr, R::Positive, "", "Effective cross-sectional area A: force = max(0, stress) A."},
        {"material", K::Text, "", OPT, "default", R::Any, "",
         "A <muscle_material>; `default` is the documented set of docs/theory.md §12.5."},
        {"stimulus", K::Real, "1/s", OPT, "0", R::Any, "", "Constant stimulus S of the activator equation (or a <forcing> inside: S(t) of any shape)."},
        {"stimulus_table", K::Text, "", OPT, nullptr, R::Any, "",
         "S(t) as `t S; t S; ...` (s, 1/s), linear between, held outside; excludes `stimulus`."},
        {"passive", K::Choice, "", OPT, "false", R::Any, "true|false", "true: c is held at 0 (a 'cadaver' muscle)."},
        {"control", K::Choice, "", OPT, "reflex", R::Any, "reflex|postural",
         "What drives c besides the stimulus: `reflex`, HSM-PC's stretch reflex k2 eps; `postural`, k2 (l - l_ref) / l_ref "
         "with l_ref the control length (the initial one, then the settled one) (docs/theory.md §12.8)."},
        {"latency", K::Real, "s", OPT, nullptr, R::NonNegative, "",
         "Time constant of the lag through which the reflex senses its signal; default 0 for `reflex` (HSM-PC), "
         "0.025 for `postural`."},
        {"source", K::Text, "", OPT, nullptr, R::Any, "", "Where the values come from."}};
    for (const auto& a : muscleMaterialAttributes(false)) muscle.push_back(a);
    for (const auto& a : hillAttributes(false)) muscle.push_back(a);
    return {
        {"hsm", "", "The root element of every file.",
         {{"version", K::Text, "", REQ, nullptr, R::Any, "", "Format version; must be \"1\"."}}},
        {"include", "hsm", "Reads the model and environment of another file, as if written here.",
         {{"file", K::Text, "", REQ, nullptr, R::Any, "", "Path, relative to the including file."}}},
        {"model", "hsm", "The anatomy: bodies with their nodes, and the elements between them.",
         {{"name", K::Text, "", OPT, nullptr, R::Any, "", "Name of the model."},
          {"source", K::Text, "", OPT, nullptr, R::Any, "", "Where the model comes from."}}},
        {"body", "model",
         "A rigid body (spec 4.2.1). Its frame has its origin at the centre of mass; with orientation "
         "0 0 0 its axes are those of the model frame (x forward, y right, z down). Six degrees of freedom.",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique body name; `ground` is reserved."},
          {"mass", K::Real, "kg", REQ, nullptr, R::Positive, "", "Mass."},
          {"inertia", K::Vec3, "kg m^2", REQ, nullptr, R::Any, "",
           "Moments of inertia Ixx Iyy Izz about the centre of mass, in the body frame."},
          {"products", K::Vec3, "kg m^2", OPT, "0 0 0", R::Any, "",
           "Products of inertia Ixy Ixz Iyz (the off-diagonal entries of the inertia tensor)."},
          {"position", K::Vec3, "m", OPT, "0 0 0", R::Any, "", "Initial centre of mass in the model frame."},
          {"orientation", K::Vec3, "deg", OPT, "0 0 0", R::Any, "",
           "Initial yaw, pitch, roll: rotations about the body's z, then y, then x axis (aerospace z-y-x)."},
          {"velocity", K::Vec3, "m/s", OPT, "0 0 0", R::Any, "", "Initial centre-of-mass velocity, model frame."},
          {"angular_velocity", K::Vec3, "rad/s", OPT, "0 0 0", R::Any, "", "Initial angular velocity, model frame."},
          {"source", K::Text, "", OPT, nullptr, R::Any, "", "Where the values come from."}}},
        {"node", "body|frame|plane",
         "A secondary node: a point fixed in its body. Every body also has the node `cm` at its centre of mass.",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Name, unique within the body."},
          {"position", K::Vec3, "m", REQ, nullptr, R::Any, "", "Position relative to the centre of mass, body frame."},
          {"source", K::Text, "", OPT, nullptr, R::Any, "", "Where the value comes from."}}},
        {"attached_mass", "model",
         "A rigid mass fixed to a body: a helmet, a head-mounted display, a sensor (beyond HSM-PC). Its mass and "
         "inertia are added to the body's: the body stays one rigid body, its frame keeps its origin at the body's "
         "own centre of mass, so its nodes, channels and accelerations are those of the body without the mass "
         "(docs/file-format.md#attached-masses). It has no nodes and no state of its own.",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique name among the attached masses."},
          {"body", K::Text, "", REQ, nullptr, R::Any, "", "The body it is fixed to."},
          {"mass", K::Real, "kg", REQ, nullptr, R::NonNegative, "", "Mass (0: none, e.g. a study's bare-head point)."},
          {"com", K::Vec3, "m", OPT, "0 0 0", R::Any, "", "Its centre of mass relative to the body's centre of mass, body frame."},
          {"gyration", K::Vec3, "m", OPT, "0 0 0", R::NonNegative, "",
           "Radii of gyration kx ky kz about its own centre of mass, body axes: its inertia is mass diag(kx^2, ky^2, kz^2) "
           "(0 0 0: a point mass; a thin spherical shell of radius r: all sqrt(2/3) r)."},
          {"source", K::Text, "", OPT, nullptr, R::Any, "", "Where the values come from."}}},
        {"spring", "model|environment",
         "A damped cubic spring between two nodes (spec 4.2.2): tension T = k1 d + k2 d^3 + c dd/dt, "
         "d = L - L0 (docs/theory.md).",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique spring name."},
          {"type", K::Choice, "", REQ, nullptr, R::Any, "tension|compression|dual",
           "tension: acts only when stretched (ligaments); compression: only when shortened; dual: both."},
          {"from", K::NodeRef, "", REQ, nullptr, R::Any, "", "First end, `Body/node` or `ground/node`."},
          {"to", K::NodeRef, "", REQ, nullptr, R::Any, "", "Second end, `Body/node` or `ground/node`."},
          {"k1", K::Real, "N/m", OPT, "0", R::NonNegative, "", "Linear stiffness."},
          {"k2", K::Real, "N/m^3", OPT, "0", R::NonNegative, "", "Cubic stiffness."},
          {"damping", K::Real, "", OPT, nullptr, R::NonNegative, "",
           "Damping ratio zeta: c = 2 zeta sqrt(k1 m), m the reduced mass of the two bodies."},
          {"damping_coefficient", K::Real, "N s/m", OPT, nullptr, R::NonNegative, "",
           "Damping coefficient c itself; excludes `damping`."},
          {"slack_length", K::Real, "m", OPT, nullptr, R::Positive, "",
           "Unstretched length L0. Default: the initial distance between the ends."},
          {"reference_strain", K::Real, "", OPT, nullptr, R::Any, "",
           "Initial strain e0, giving L0 = L_initial / (1 + e0); excludes `slack_length`."},
          {"damping_ramp", K::Real, "m", OPT, nullptr, R::Positive, "",
           "One-sided springs: deflection over which damping rises from 0 to c, so that force is "
           "continuous at the slack length. Default 1% of L0."},
          {"source", K::Text, "", OPT, nullptr, R::Any, "", "Where the values come from."}}},
        {"disc", "model",
         "An intervertebral disc or rib joint as a Timoshenko beam between two endplate nodes (spec 4.2.5): "
         "axial, shear, bending and torsion, neutral at the initial pose (docs/theory.md §8).",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique disc name."},
          {"lower", K::NodeRef, "", REQ, nullptr, R::Any, "", "Endplate node on the lower body (I), `Body/node`."},
          {"upper", K::NodeRef, "", REQ, nullptr, R::Any, "", "Endplate node on the upper body (J), `Body/node`."},
          {"type", K::Choice, "", OPT, "disc", R::Any, "disc|rib", "disc: with shear; rib: no shear force (spec 4.2.5)."},
          {"axial", K::Real, "N/m", REQ, nullptr, R::NonNegative, "",
           "Axial stiffness ka at the neutral length (along all of a side, distraction or compression, whose own "
           "stiffness `axial_tension` / `axial_compression` is not given)."},
          {"axial_tension", K::Real, "N/m", OPT, nullptr, R::NonNegative, "",
           "Axial stiffness in distraction (the upper endplate moving away from the lower one); with it, `axial` "
           "holds in compression only (docs/theory.md §8.2). Default: `axial`."},
          {"axial_blend", K::Real, "m", OPT, nullptr, R::NonNegative, "",
           "Distraction over which the axial stiffness rises linearly from `axial` to `axial_tension`, so that the "
           "axial force is continuously differentiable; needs `axial_tension`. Default 0 (the stiffness steps at d_z = 0)."},
          {"axial_compression", K::Real, "N/m", OPT, nullptr, R::NonNegative, "",
           "Axial stiffness in compression (the upper endplate moving towards the lower one), reached over "
           "`axial_compression_blend`: a disc's toe region followed by its stiff linear region (docs/theory.md §8.2). "
           "Default: `axial`."},
          {"axial_compression_blend", K::Real, "m", OPT, nullptr, R::NonNegative, "",
           "Compression over which the axial stiffness goes linearly from `axial` to `axial_compression`; needs "
           "`axial_compression`. Default 0 (the stiffness steps at d_z = 0)."},
          {"preload_factor", K::Real, "", OPT, nullptr, R::Positive, "",
           "Stiffening of the bending, shear and torsion stiffness (and their damping by its square root) under an "
           "axial compressive preload P: the factor g = 1 + (preload_factor - 1) u (2 - u), u = min(P / "
           "`preload_saturation`, 1), so 1 unloaded and `preload_factor` at and beyond the saturation load "
           "(docs/theory.md §8.6). At least 1; needs `preload_saturation`. Default: no stiffening."},
          {"preload_saturation", K::Real, "N", OPT, nullptr, R::Positive, "",
           "Axial compressive force (the axial law's elastic force) at which `preload_factor` is reached; needs "
           "`preload_factor`."},
          {"bending", K::Vec2, "N m/rad", REQ, nullptr, R::NonNegative, "",
           "Bending stiffness about the disc x and y axes, kbx kby (= EI / l0: moment per rotation under pure bending)."},
          {"torsion", K::Real, "N m/rad", REQ, nullptr, R::NonNegative, "", "Torsional stiffness kt about the disc axis."},
          {"shear", K::Vec2, "", OPT, "0 0", R::NonNegative, "",
           "Timoshenko shear factors phix phiy for shear along x and y (12 EI / (kappa G A l0^2)); 0 0 is an Euler-Bernoulli beam."},
          {"rotation_cubic", K::Vec3, "N m/rad^3", OPT, "0 0 0", R::NonNegative, "",
           "Cubic stiffening k3 of the rotations about the disc x, y, z axes: adds -k3 theta^3 to the moment, "
           "for segments whose moment-rotation curves stiffen."},
          {"rotation_stop_stiffness", K::Vec3, "N m/rad", OPT, nullptr, R::NonNegative, "",
           "End-of-range stops of the rotations about the disc x, y, z axes: past `rotation_stop_positive` or "
           "`rotation_stop_negative` the stiffness of that rotation rises linearly over `rotation_stop_blend` to this "
           "value, on top of the rest of the law and not scaled by the preload factor; damped with the bending "
           "damping ratio (docs/theory.md §8.5). 0 on an axis: no stop there. Needs `rotation_stop_positive`, "
           "`rotation_stop_negative` or both; a side whose attribute is not given has no stops."},
          {"rotation_stop_positive", K::Vec3, "rad", OPT, nullptr, R::NonNegative, "",
           "Rotation about the disc x, y, z axes at which each positive-side stop begins (for a disc whose x axis "
           "points forward and z up the spine, y points left and positive y is flexion; docs/theory.md §8.5)."},
          {"rotation_stop_negative", K::Vec3, "rad", OPT, nullptr, R::NonNegative, "",
           "Magnitude of the rotation about the disc x, y, z axes at which each negative-side stop begins."},
          {"rotation_stop_blend", K::Real, "rad", OPT, nullptr, R::NonNegative, "",
           "Rotation past a stop over which its stiffness rises from 0 to `rotation_stop_stiffness`, so that the "
           "moment is continuously differentiable. Default 0 (the stiffness steps at the stop)."},
          {"damping", K::Vec2, "", OPT, "0 0", R::NonNegative, "",
           "Damping ratios: axial, and bending-and-torsion (HSM-PC's two values; docs/theory.md §8.3)."},
          {"shear_damping", K::Real, "", OPT, nullptr, R::NonNegative, "",
           "Damping ratio of the shear motion (added by HSM-PC). Default: the axial ratio."},
          {"source", K::Text, "", OPT, nullptr, R::Any, "", "Where the values come from."}}},
        {"facet", "model",
         "A hydrodynamic facet (spec 4.2.4): a fluid-filled pentahedron between a triangle of nodes on the lower "
         "body and the matching triangle on the upper body, pushing them apart when compressed (docs/theory.md §9).",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique facet name."},
          {"lower", K::NodeRefList, "", REQ, nullptr, R::Any, "",
           "Nodes I J K of the lower endplate, e.g. `C4/f1 C4/f2 C4/f3`, separated by spaces, or by `;` when a body or "
           "node name contains a space."},
          {"upper", K::NodeRefList, "", REQ, nullptr, R::Any, "", "Nodes L M N of the upper endplate, L over I, M over J, N over K."},
          {"bulk_modulus", K::Real, "Pa", REQ, nullptr, R::NonNegative, "", "Bulk modulus B of the fluid."},
          {"damping", K::Real, "s", OPT, "0", R::NonNegative, "",
           "alpha: the damping pressure is alpha times the law's tangent stiffness times the volume rate (linear: "
           "-alpha B dDelta/dt)."},
          {"force_model", K::Choice, "", OPT, "virtual-work", R::Any, "virtual-work|centroid-line",
           "virtual-work: the pressure acts on all five faces (conservative); centroid-line: HSM-PC's force along the "
           "line between the plate centroids (not conservative)."},
          {"pressure_law", K::Choice, "", OPT, "linear", R::Any, "linear|hyperbolic",
           "linear: the spec's p = -B Delta, Delta = (V - V0)/V0, which a load of B times the plate area crushes flat; "
           "hyperbolic: p = B (V0/V - 1), the same for small Delta and unbounded as the volume is squeezed out "
           "(docs/theory.md §9)."},
          {"instantaneous_modulus", K::Real, "Pa", OPT, nullptr, R::NonNegative, "",
           "B_i >= bulk_modulus: adds a relaxing branch of modulus B_i - B (a standard linear solid, with the "
           "consolidation strain as a state), so that loads much faster than relaxation_time meet B_i and slow ones "
           "B (docs/theory.md §9). Needs relaxation_time."},
          {"relaxation_time", K::Real, "s", OPT, nullptr, R::Positive, "", "tau of the relaxing branch."},
          {"source", K::Text, "", OPT, nullptr, R::Any, "", "Where the values come from."}}},
        {"muscle_material", "model",
         "Constants of the Apter-Graessley muscle (spec 4.2.3), shared by the muscles that name it (docs/theory.md §12), "
         "or, with type `hill`, of the Hill-type muscle (docs/hill-muscle.md).",
         material},
        {"muscle", "model",
         "An Apter-Graessley muscle (spec 4.2.3) along a path of nodes, with its stress and activator concentration as "
         "states (or, with a muscle_material of type `hill`, a Hill-type muscle with its activation as state). Any material "
         "constant may be given here to override the material's.",
         muscle},
        {"load_cell", "model",
         "A virtual load cell (docs/injury.md#load-cells): the force and moment that the model's own elements (springs "
         "declared in <model>, discs, facets, muscles) apply to `bodies`, the part above a cut, reduced to the node `at` "
         "and given in a frame on that node's body. Gravity, inertia and the environment (planes, loads, restraint "
         "springs) are not part of it. With `bodies` the head and the frame the head's (x forward, y right, z down) the "
         "channels are SAE J211's upper-neck loads: Fz > 0 tension, My > 0 flexion.",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique load-cell name; its channels are `name.Fx` ... `name.Mz`."},
          {"bodies", K::Words, "", REQ, nullptr, R::Any, "", "The bodies above the cut, separated by spaces."},
          {"at", K::NodeRef, "", REQ, nullptr, R::Any, "",
           "`Body/node`: the point the moment is taken about (e.g. the occipital condyles); the cell frame is fixed in that body."},
          {"orientation", K::Vec3, "deg", OPT, "0 0 0", R::Any, "",
           "Yaw, pitch, roll (body-fixed z-y-x) of the cell frame in the body's frame."},
          {"source", K::Text, "", OPT, nullptr, R::Any, "", "Where the placement comes from."}}},
        {"limit", "model",
         "A tolerance limit on one output channel, `element.quantity` (spec 7.2's failure event; docs/injury.md#limits): "
         "a run reports in its log and summary.json when the channel leaves [min, max], with the time, and goes on. The "
         "channel is recorded even if the <output> selection leaves it out. Values in SI, angles in degrees, as the channels.",
         {{"element", K::Text, "", REQ, nullptr, R::Any, "", "Name of a body, spring, disc, facet, plane, muscle or load cell."},
          {"quantity", K::Text, "", REQ, nullptr, R::Any, "",
           "Its quantity, with the component where it has several: e.g. `Fz`, `force`, `rotation.y`, `position.z`."},
          {"min", K::Real, "SI", OPT, nullptr, R::Any, "", "Lowest tolerated value."},
          {"max", K::Real, "SI", OPT, nullptr, R::Any, "", "Highest tolerated value."},
          {"source", K::Text, "", OPT, nullptr, R::Any, "", "Where the limit comes from."}}},
        {"environment", "hsm", "What surrounds the model: fixed nodes, restraint springs, DOF constraints.", {}},
        {"fixed_node", "environment", "A point fixed in the model frame, referred to as `ground/<name>`.",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique name among fixed nodes."},
          {"position", K::Vec3, "m", REQ, nullptr, R::Any, "", "Position in the model frame."}}},
        {"frame", "environment",
         "A massless reference frame (a sled, a seat, a driven T1): planes and nodes can move with it. It starts at "
         "the model origin, its axes those of the model frame. It moves in a straight line along `direction` as the "
         "<forcing> inside says (or at constant `velocity`), or along up to three directions, one <translation> each; "
         "a <rotation> turns it on top.",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique frame name; refer to its nodes as `<frame>/<node>`."},
          {"direction", K::Vec3, "", OPT, "1 0 0", R::Any, "", "Direction of motion in the model frame (not with <translation>s)."},
          {"velocity", K::Real, "m/s", OPT, "0", R::Any, "",
           "Constant speed along `direction`, or the initial speed of an acceleration forcing (not with <translation>s)."}}},
        {"translation", "frame",
         "One of up to three translations of its frame, each an independent prescribed coordinate along a fixed "
         "direction of the model frame: as the <forcing> inside says, or at constant `velocity` without one. The "
         "frame's displacement is the sum of its translations (docs/theory.md §11). Directions need not be orthogonal "
         "but must be linearly independent. A frame with <translation>s has no `direction`, `velocity` or <forcing> "
         "of its own.",
         {{"direction", K::Vec3, "", REQ, nullptr, R::Any, "", "Direction of this translation in the model frame."},
          {"velocity", K::Real, "m/s", OPT, "0", R::Any, "",
           "Constant speed along `direction`, or the initial speed of an acceleration forcing."}}},
        {"rotation", "frame",
         "Turns its frame about a fixed axis as the <forcing> inside says (f in rad, rad/s or rad/s^2), on top of "
         "the frame's translations; the axis moves with them.",
         {{"axis", K::Vec3, "", OPT, "0 1 0", R::Any, "", "Axis of rotation, frame coordinates (the model frame's at the start)."},
          {"center", K::Vec3, "m", OPT, "0 0 0", R::Any, "", "A point on the axis, frame coordinates."}}},
        {"forcing", "frame|translation|node_motion|load|rotation|plane|muscle",
         "The motion of its frame (or translation) along its direction (spec 4.3.2, Table 4-1): f(t) = offset + amplitude s(t), "
         "s a unit pulse on [begin, end] or a user table; the other two of position, velocity, acceleration follow "
         "exactly (docs/theory.md §11). The frame starts at rest at the model origin unless `velocity` is given. "
         "In a <load>, f is the force or moment; in a <muscle>, f is the stimulus S (1/s) of model time.",
         {{"shape", K::Choice, "", REQ, nullptr, R::Any, "rectangular|triangular|haversine|sine|user", "Pulse shape."},
          {"type", K::Choice, "", OPT, nullptr, R::Any, "position|velocity|acceleration",
           "What f(t) is; required for motions (frame, translation, rotation, node_motion), not given for a <load> or a <muscle> (f is the load or the stimulus)."},
          {"begin", K::Real, "s", OPT, "0", R::Any, "", "Start of the pulse (standard shapes)."},
          {"end", K::Real, "s", OPT, nullptr, R::Any, "", "End of the pulse (standard shapes)."},
          {"peak", K::Real, "s", OPT, nullptr, R::Any, "", "Time of the apex (triangular)."},
          {"offset", K::Real, "", OPT, "0", R::Any, "", "Baseline added at all times, in f's unit (m, m/s or m/s^2)."},
          {"amplitude", K::Real, "", OPT, "1", R::Any, "", "Height of the pulse, in f's unit (for `user`: scale of the table)."},
          {"table", K::Text, "", OPT, nullptr, R::Any, "",
           "User shape: `t v; t v; ...` (s, f's unit), at least three pairs, times increasing."},
          {"file", K::Text, "", OPT, nullptr, R::Any, "", "User shape: a two-column CSV file (t, value), relative to this file."},
          {"extrapolation", K::Choice, "", OPT, "zero", R::Any, "zero|hold", "User shape outside its table: 0, or the end values."},
          {"cfc", K::Real, "Hz", OPT, nullptr, R::Positive, "",
           "SAE J211 channel frequency class filter applied to a uniformly sampled user table (e.g. 60, 180)."}}},
        {"plane", "model|environment",
         "A bounded contact plane (spec 4.3.1): the parallelogram p1, p2, p2 + p3 - p1, p3 pushes every body node "
         "that penetrates it along its normal n = (p2 - p1) x (p3 - p1) (docs/theory.md §10). In <model> it is "
         "part of the anatomy and is fixed in a body (`body`), e.g. the chest against the chin.",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique plane name."},
          {"frame", K::Text, "", OPT, "ground", R::Any, "",
           "The frame the plane moves with: `ground` or a <frame>. A plane with its own <forcing> or <node>s moves "
           "with a frame of its own name instead."},
          {"body", K::Text, "", OPT, nullptr, R::Any, "",
           "The body the plane is fixed in, instead of a frame (required in <model>); the corners are still given "
           "in the model frame at the start. The body's own nodes do not touch it, and the node's push acts back "
           "on the body."},
          {"direction", K::Vec3, "", OPT, nullptr, R::Any, "",
           "With a <forcing> inside: the direction of motion, model frame (spec: planes move in a straight line). "
           "Default: the plane's normal."},
          {"p1", K::Vec3, "m", REQ, nullptr, R::Any, "", "First corner, model frame at the start."},
          {"p2", K::Vec3, "m", REQ, nullptr, R::Any, "", "Second corner."},
          {"p3", K::Vec3, "m", REQ, nullptr, R::Any, "", "Third corner; n points to the side where nodes may be."},
          {"stiffness", K::Real, "N/m", REQ, nullptr, R::NonNegative, "", "k: force per penetration depth."},
          {"damping", K::Real, "N s/m", OPT, "0", R::NonNegative, "", "c: force per penetration rate."},
          {"onset", K::Real, "1/m", OPT, "0", R::NonNegative, "",
           "alpha of the smooth onset k (1 - exp(-alpha x)) (spec 4.3.1); 0: none."},
          {"friction", K::Real, "", OPT, "0", R::NonNegative, "",
           "Coulomb friction coefficient mu (beyond HSM-PC); 0: frictionless."},
          {"slip_velocity", K::Real, "m/s", OPT, "0.001", R::Positive, "",
           "Regularisation of stick-slip: below about this sliding speed friction fades in."},
          {"source", K::Text, "", OPT, nullptr, R::Any, "", "Where the values come from."}}},
        {"node_motion", "environment",
         "Prescribes the motion of one body node along a direction (spec Appendix D NODE forcing): the node's "
         "coordinate along `direction` follows its <forcing>; the body stays free in every other way.",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique name."},
          {"node", K::NodeRef, "", REQ, nullptr, R::Any, "", "The node, `Body/node` (`Body/cm` for the primary node)."},
          {"direction", K::Vec3, "", OPT, "1 0 0", R::Any, "", "Direction of the prescribed motion, model frame."},
          {"velocity", K::Real, "m/s", OPT, "0", R::Any, "", "Initial speed along `direction` for an acceleration forcing."}}},
        {"load", "environment",
         "A force at a body node, or a moment on its body, following a <forcing> (beyond HSM-PC): f(t) d, d fixed in the model frame.",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique load name."},
          {"node", K::NodeRef, "", REQ, nullptr, R::Any, "", "The node, `Body/node`."},
          {"direction", K::Vec3, "", OPT, "1 0 0", R::Any, "", "Direction in the model frame."},
          {"kind", K::Choice, "", OPT, "force", R::Any, "force|moment", "force: f in N at the node; moment: f in N m on the body."}}},
        {"weld", "environment",
         "Fixes a body to a frame in its initial pose relative to it (a pelvis on a seat, T1 on a sled). The body moves with the frame as a weld mobilizer, with no state of its own; its `velocity` and `angular_velocity` are ignored (a warning says so). A body can have one weld.",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique weld name."},
          {"body", K::Text, "", REQ, nullptr, R::Any, "", "The body."},
          {"frame", K::Text, "", REQ, nullptr, R::Any, "", "The frame it moves with."}}},
        {"constraint", "environment",
         "Holds degrees of freedom of a body fixed in the model frame (spec 4.3): translation of the centre "
         "of mass along, and angular velocity about, the named model axes.",
         {{"name", K::Text, "", REQ, nullptr, R::Any, "", "Unique constraint name."},
          {"body", K::Text, "", REQ, nullptr, R::Any, "", "The constrained body."},
          {"axes", K::Words, "", REQ, nullptr, R::Any, "x|y|z|rx|ry|rz", "The axes held fixed, e.g. `y rx rz`."}}},
        {"simulation", "hsm", "Times, integrator, gravity and output of a run.",
         {{"start", K::Real, "s", OPT, "0", R::Any, "", "Start time."},
          {"end", K::Real, "s", REQ, nullptr, R::Any, "", "End time."},
          {"print_interval", K::Real, "s", REQ, nullptr, R::Positive, "", "Interval between output rows."},
          {"accuracy", K::Real, "", OPT, "1e-4", R::Positive, "", "Relative error tolerance of the integrator."},
          {"integrator", K::Choice, "", OPT, "rk-merson", R::Any,
           "rk-merson|rk-merson-simbody|rk-feldberg|rk3|cpodes-bdf|verlet|semi-explicit-euler2",
           "Integration method. rk-merson is Simbody's Runge-Kutta-Merson method run by hsm's own stepper (less "
           "overhead, and the step control of `step_control`; Simbody's integrator when the system has events), rk-merson-simbody "
           "Simbody's RungeKuttaMersonIntegrator itself; cpodes-bdf is the variable-order BDF method closest "
           "to HSM-PC's DASSL."},
          {"step_control", K::Choice, "", OPT, "pi", R::Any, "pi|simbody",
           "How rk-merson chooses its step sizes (docs/theory.md §15): pi, a proportional-integral controller "
           "that rejects fewer steps where a stiff mode limits the step (6-10 % fewer evaluations on the HCSM "
           "scenarios, docs/performance.md); simbody, Simbody's own rule, with which rk-merson takes exactly the "
           "steps of rk-merson-simbody. Only with integrator rk-merson."},
          {"rows", K::Choice, "", OPT, "exact", R::Any, "exact|interpolated",
           "How the output rows are made (docs/theory.md §15, Interpolated rows). exact: a step ends at every print time, so each "
           "row carries only the integrator's error. interpolated: rk-merson takes the steps its accuracy "
           "allows and each row is the state at the print time interpolated between two steps (cubic "
           "Hermite, then prescribed, projected and realised): faster when the print interval is shorter "
           "than the steps (the NBDL run: 9 % fewer evaluations), with an interpolation error of its own "
           "(there 2-3 times the exact rows' error). Only with integrator rk-merson; with rk-merson and a "
           "system with events the rows are exact."},
          {"max_step", K::Real, "s", OPT, nullptr, R::Positive, "", "Largest step the integrator may take."},
          {"min_step", K::Real, "s", OPT, "1e-12", R::Positive, "",
           "Smallest step the integrator may take: a run that would need smaller steps to meet `accuracy` "
           "stops there with partial results and the reason, instead of crawling on (with rk-merson; Simbody's "
           "integrators accept the step at min_step and go on). At most max_step."},
          {"units", K::Choice, "", OPT, "SI", R::Any, "SI|English",
           "Units of the output files: SI (kg m s N) or English (slug ft s lbf). Input is always SI."},
          {"initial_state", K::Text, "", OPT, nullptr, R::Any, "",
           "A state file written by `hsm settle` (relative to this file) to start from; it is refused if it was "
           "made for another model, environment or gravity. `hsm run --initial-state` overrides it."}}},
        {"settle", "simulation",
         "How `hsm settle` brings the model to rest under gravity, its environment held at its start pose and "
         "reflex muscles passive (spec 4.2.3, 5.2; docs/theory.md §13).",
         {{"method", K::Choice, "", OPT, "dynamic", R::Any, "dynamic|static",
           "dynamic: integrate until the motion has died out; static: Newton on the equilibrium equations, "
           "falling back to damped dynamics."},
          {"max_time", K::Real, "s", OPT, "10", R::Positive, "", "Longest settling (dynamic) before giving up."},
          {"kinetic_energy", K::Real, "J", OPT, "1e-6", R::Positive, "",
           "Settled when the model's kinetic energy stays below this..."},
          {"speed", K::Real, "m/s", OPT, "1e-3", R::Positive, "",
           "...and every body's speed below this (angular speed below this per 0.1 m, i.e. 10x in rad/s)..."},
          {"hold", K::Real, "s", OPT, "0.1", R::Positive, "", "...over this long."}}},
        {"gravity", "simulation", "Uniform gravity on every body.",
         {{"g", K::Real, "g", OPT, "1", R::NonNegative, "", "Magnitude in multiples of 9.80665 m/s^2."},
          {"direction", K::Vec3, "", OPT, "0 0 1", R::Any, "", "Direction in the model frame (+z is down)."}}},
        {"output", "simulation",
         "Channels to record for one element type. Without any <output>, everything is recorded.",
         {{"element", K::Choice, "", REQ, nullptr, R::Any, "body|spring|disc|facet|plane|muscle|load_cell|frame", "Element type."},
          {"quantities", K::Words, "", OPT, nullptr, R::Any, "",
           "body (and frame: its origin): position velocity acceleration orientation angular_velocity angular_acceleration; "
           "spring: force length; disc: force moment rotation axial_strain Fx Fy Fz Mx My Mz; facet: volume pressure force; plane: position force penetration; muscle: stimulus stress activation strain strain_rate force length; load_cell: Fx Fy Fz Mx My Mz. Default: all."},
          {"names", K::Text, "", OPT, "*", R::Any, "",
           "Element names separated by `;`, or `*` for all of that type."}}},
        {"corridor", "simulation",
         "A reference band for one output channel, e.g. volunteers' mean +- 1 SD, drawn over that channel's plot in "
         "the run report (docs/report.md#corridors). The channel is recorded even if the <output> selection leaves it out. "
         "The CSV file ('#' comment lines allowed) has the time in its first column and the band as the columns "
         "`lower` and `upper`, or `mean` and `sd` (band mean +- sd); a `mean` column is drawn as the centre line.",
         {{"element", K::Text, "", REQ, nullptr, R::Any, "", "Name of a body, frame, spring, disc, facet, plane, muscle or load cell."},
          {"quantity", K::Text, "", REQ, nullptr, R::Any, "",
           "Its quantity, with the component where it has several: e.g. `acceleration.x`, `Fz`."},
          {"file", K::Text, "", REQ, nullptr, R::Any, "", "The CSV file, relative to this file."},
          {"label", K::Text, "", OPT, nullptr, R::Any, "", "Legend text (default: the file's name)."},
          {"time_scale", K::Real, "", OPT, "1", R::Positive, "", "Time in s = time_scale x the first column (0.001 for ms)."},
          {"time_offset", K::Real, "s", OPT, "0", R::Any, "", "... + time_offset."},
          {"scale", K::Real, "", OPT, "1", R::Any, "",
           "Channel value = scale x the file's values (e.g. 9.80665 for g, -1 for an opposite sign convention); a "
           "negative scale swaps lower and upper."},
          {"baseline", K::Choice, "", OPT, "zero", R::Any, "zero|start",
           "zero: the band is in the channel's own values; start: it is a change from the channel's value at the "
           "start time (e.g. a rotation measured from the initial posture)."},
          {"source", K::Text, "", OPT, nullptr, R::Any, "", "Where the data come from."}}},
        {"sweep", "",
         "The root element of a sweep file (docs/sweeps.md): a base scenario and the parameters varied over it. "
         "`hsm sweep` runs one variant per point of the design.",
         {{"scenario", K::Text, "", REQ, nullptr, R::Any, "",
           "The base scenario file (XML with a <simulation>), relative to the sweep file."},
          {"design", K::Choice, "", OPT, "full", R::Any, "full|oat|lhs",
           "full: every combination of the parameters' values; oat: the base point, then each parameter through its "
           "values alone; lhs: a Latin hypercube sample of the parameters' distributions."},
          {"samples", K::Real, "", OPT, nullptr, R::Positive, "", "lhs: the number of variants N (a whole number)."},
          {"seed", K::Text, "", OPT, "1", R::Any, "",
           "lhs: seed of the std::mt19937_64 that draws the sample (a whole number 0 .. 2^64-1)."},
          {"settle", K::Choice, "", OPT, "no", R::Any, "no|each",
           "no: every variant starts as the scenario says (its `initial_state`, if any); each: every variant first "
           "settles its own model under gravity as the scenario's <settle> says (as `hsm settle`; any `initial_state` is "
           "not used) and runs from there, its state written to settled-state.xml in its folder. Use `each` when the "
           "parameters change the model's masses, geometry or elements: a state settled for another model is refused."}}},
        {"parameter", "sweep",
         "One value of the base scenario to vary: the attribute `attribute` of the element `<element name=...>`, in "
         "whichever file of the scenario holds it. Give its values as a list (`values`), a range (`from`, `to`, "
         "`steps`) or, for design lhs, a distribution.",
         {{"element", K::Text, "", REQ, nullptr, R::Any, "", "The element's tag, e.g. `body`, `spring`, `forcing`."},
          {"name", K::Text, "", OPT, nullptr, R::Any, "",
           "Its `name`, or `Parent/name` (a node: `Head/nose`); for an element without a name (a <forcing>), the name "
           "of the nearest named element around it; empty for one that has none (<simulation>)."},
          {"attribute", K::Text, "", REQ, nullptr, R::Any, "",
           "The attribute to set, one the element's table lists; `name[i]` sets only its i-th number (0-based: "
           "`com[0]` is the x of a `com`), the others keep the file's values."},
          {"values", K::Text, "", OPT, nullptr, R::Any, "",
           "The values: separated by spaces for a number or a word, by `;` for other kinds (`0 0 0.1; 0 0 0.2`)."},
          {"from", K::Real, "", OPT, nullptr, R::Any, "", "Range: first value (the attribute's unit)."},
          {"to", K::Real, "", OPT, nullptr, R::Any, "", "Range: last value."},
          {"steps", K::Real, "", OPT, nullptr, R::Positive, "", "Range: number of values, >= 2, evenly spaced."},
          {"base", K::Text, "", OPT, nullptr, R::Any, "", "oat: the base value (default: the middle of the values)."},
          {"distribution", K::Choice, "", OPT, nullptr, R::Any, "uniform|normal", "lhs: the parameter's distribution."},
          {"low", K::Real, "", OPT, nullptr, R::Any, "", "uniform: lower end."},
          {"high", K::Real, "", OPT, nullptr, R::Any, "", "uniform: upper end (> low)."},
          {"mean", K::Real, "", OPT, nullptr, R::Any, "", "normal: mean."},
          {"sd", K::Real, "", OPT, nullptr, R::Positive, "", "normal: standard deviation."}}},
    };
}

const char* kindText(ValueKind k)
{
    switch (k) {
    case K::Text: return "text";
    case K::Real: return "number";
    case K::Vec2: return "2 numbers";
    case K::Vec3: return "3 numbers";
    case K::Choice: return "one of";
    case K::Words: return "words";
    case K::NodeRef: return "node reference";
    case K::NodeRefList: return "3 node references";
    }
    return "";
}

}  // namespace

const AttributeDef* ElementDef::find(const std::string& attr) const
{
    for (const auto& a : attributes)
        if (attr == a.name) return &a;
    return nullptr;
}

const std::vector<ElementDef>& schema()
{
    static const std::vector<ElementDef> s = makeSchema();
    return s;
}

const ElementDef* findElementDef(const std::string& tag)
{
    for (const auto& e : schema())
        if (tag == e.tag) return &e;
    return nullptr;
}

std::string allowedChildren(const std::string& parentTag)
{
    std::string out;
    for (const auto& e : schema()) {
        const std::string parents = std::string("|") + e.parents + "|";
        if (parents.find("|" + parentTag + "|") != std::string::npos) out += (out.empty() ? "" : ", ") + std::string(e.tag);
    }
    return out.empty() ? "none" : out;
}

std::string schemaReferenceMarkdown()
{
    std::ostringstream md;
    for (const auto& e : schema()) {
        md << "### `<" << e.tag << ">`\n\n" << e.doc << "\n\n";
        if (*e.parents) md << "Inside: `" << e.parents << "`.\n\n";
        if (e.attributes.empty()) {
            md << "No attributes.\n\n";
            continue;
        }
        md << "| attribute | value | unit | required / default | meaning |\n|---|---|---|---|---|\n";
        for (const auto& a : e.attributes) {
            std::string value = kindText(a.kind);
            if (*a.choices) {
                std::string c = a.choices;
                for (size_t i = c.find('|'); i != std::string::npos; i = c.find('|', i + 2)) c.replace(i, 1, "\\|");
                value += " `" + c + "`";
            }
            if (a.range == R::Positive) value += ", > 0";
            if (a.range == R::NonNegative) value += ", >= 0";
            std::string req = a.required ? "required" : (a.default_text ? std::string("`") + a.default_text + "`" : "optional");
            md << "| `" << a.name << "` | " << value << " | " << (*a.unit ? a.unit : "-") << " | " << req << " | "
               << a.doc << " |\n";
        }
        md << "\n";
    }
    return md.str();
}

}  // namespace hsm
