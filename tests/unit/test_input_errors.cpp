// Input errors: every problem in an input file is found in one pass and reported as
// `file:line: error: <element>: <what is wrong>` (or `warning:`), each mistake once;
// the CLI exits non-zero and leaves no result files that could pass for output.
//
// Every XML text below starts with its first element on line 1 (R"(<hsm ...), so the
// line numbers in the expected messages can be read off the text.

#include "hsm/model/Diagnostics.h"
#include "hsm/model/Spec.h"
#include "hsm/model/Validator.h"
#include "hsm/model/XmlReader.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

/// Reads and validates `xml` as the file `name`; returns every diagnostic.
hsm::Diagnostics check(const std::string& xml, const std::string& name = "t.xml", const std::string& baseDir = ".")
{
    hsm::Diagnostics d;
    const hsm::Scenario sc = hsm::readScenarioString(xml, name, d, baseDir);
    hsm::validateScenario(sc, d);
    return d;
}

/// Reads and validates the file `path` (and what it includes).
hsm::Diagnostics checkFile(const std::string& path)
{
    hsm::Diagnostics d;
    const hsm::Scenario sc = hsm::readScenarioFile(path, d);
    hsm::validateScenario(sc, d);
    return d;
}

std::vector<std::string> formatted(const hsm::Diagnostics& d)
{
    std::vector<std::string> out;
    for (const auto& i : d.items()) out.push_back(i.format());
    return out;
}

/// The diagnostics are exactly `expected` (in any order): nothing missing, nothing extra, nothing twice.
void expectExactly(const hsm::Diagnostics& d, std::vector<std::string> expected)
{
    std::vector<std::string> got = formatted(d);
    std::sort(got.begin(), got.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(got, expected) << "all diagnostics:\n" << d.format();
}

/// The diagnostics at `file:line` of severity `sev` whose text contains `text`.
int countAt(const hsm::Diagnostics& d, const std::string& file, int line, hsm::Severity sev, const std::string& text)
{
    int n = 0;
    for (const auto& i : d.items())
        if (i.loc.file == file && i.loc.line == line && i.severity == sev && i.format().find(text) != std::string::npos)
            ++n;
    return n;
}

std::string readText(const fs::path& p)
{
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeText(const fs::path& p, const std::string& text)
{
    fs::create_directories(p.parent_path());
    std::ofstream out(p);
    out << text;
}

/// A fresh, empty folder under the system temp folder, removed at the end of the test.
class TempDir {
public:
    TempDir()
    {
        static std::atomic<int> counter{0};
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = fs::temp_directory_path() /
                ("hsm_input_errors_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" +
                 (info ? std::string(info->name()) : std::string("x")));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir()
    {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    const fs::path& path() const { return path_; }
    std::string str(const std::string& rel) const { return (path_ / rel).string(); }

private:
    fs::path path_;
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Malformed XML
// ---------------------------------------------------------------------------------------------

// An unclosed <body>: reported once, at the body's line, and nothing else is reported (in
// particular not a follow-on "the model has no bodies": the user made one mistake).
TEST(InputErrors, MalformedXmlIsReportedOnceAtItsLine)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1">
  </model>
</hsm>
)";
    const hsm::Diagnostics d = check(xml);
    ASSERT_EQ(d.items().size(), 1u) << d.format();
    const std::string msg = d.items()[0].format();
    EXPECT_EQ(msg.rfind("t.xml:3: error: malformed XML: ", 0), 0u) << msg;
}

// The malformed-XML message is meant for a user: no tinyxml2 internals (error enum names,
// numeric error IDs, a second copy of the line number), but the element concerned.
TEST(InputErrors, MalformedXmlMessageIsReadable)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1">
  </model>
</hsm>
)";
    const hsm::Diagnostics d = check(xml);
    ASSERT_FALSE(d.items().empty());
    const std::string msg = d.items()[0].format();
    EXPECT_EQ(msg.find("ErrorID"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("Error="), std::string::npos) << msg;
    EXPECT_EQ(msg.find("XML_ERROR"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("Line number="), std::string::npos) << msg;
    EXPECT_NE(msg.find("body"), std::string::npos) << msg;
}

// An attribute given twice is malformed XML (XML 1.0, 3.1 "Unique Att Spec").
TEST(InputErrors, DuplicateAttributeIsMalformedXml)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" mass="2" inertia="1 1 1"/>
  </model>
</hsm>
)";
    const hsm::Diagnostics d = check(xml);
    EXPECT_EQ(d.numErrors(), 1) << d.format();
    EXPECT_EQ(countAt(d, "t.xml", 3, hsm::Severity::Error, "t.xml:3: error: malformed XML: "), 1) << d.format();
}

// A document cut off in the middle.
TEST(InputErrors, TruncatedDocumentIsMalformedXml)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
)";
    const hsm::Diagnostics d = check(xml);
    EXPECT_EQ(d.numErrors(), 1) << d.format();
    ASSERT_FALSE(d.items().empty());
    EXPECT_EQ(d.items()[0].format().rfind("t.xml:", 0), 0u) << d.format();
    EXPECT_NE(d.items()[0].format().find(": error: malformed XML: "), std::string::npos) << d.format();
    EXPECT_GT(d.items()[0].loc.line, 0) << d.format();
}

// Malformed XML in an included file is reported with that file's name and line.
TEST(InputErrors, MalformedXmlInIncludedFileNamesThatFile)
{
    TempDir tmp;
    writeText(tmp.path() / "part.xml", R"(<hsm version="1">
  <model>
    <body name="B" mass="1" inertia="1 1 1" position="0 0 1">
  </model>
</hsm>
)");
    const char* xml = R"(<hsm version="1">
  <include file="part.xml"/>
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
  </model>
</hsm>
)";
    const hsm::Diagnostics d = check(xml, "main.xml", tmp.path().string());
    EXPECT_EQ(d.numErrors(), 1) << d.format();
    EXPECT_EQ(countAt(d, tmp.str("part.xml"), 3, hsm::Severity::Error,
                      tmp.str("part.xml") + ":3: error: malformed XML: "),
              1)
        << d.format();
}

// ---------------------------------------------------------------------------------------------
// Unknown tags and attributes
// ---------------------------------------------------------------------------------------------

TEST(InputErrors, UnknownElement)
{
    const char* xml = R"(<hsm version="1">
  <model name="m">
    <body name="A" mass="1" inertia="1 1 1"/>
    <bodie name="B" mass="1" inertia="1 1 1"/>
  </model>
  <enviroment/>
</hsm>
)";
    expectExactly(check(xml),
                  {"t.xml:4: error: model 'm': unknown element <bodie> (allowed here: body, attached_mass, spring, disc, facet, muscle_material, muscle, load_cell, limit, plane)",
                   "t.xml:6: error: <hsm>: unknown element <enviroment> (allowed here: include, model, environment, "
                   "simulation)"});
}

TEST(InputErrors, UnknownElementInsideBodyAndSpring)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1">
      <nod name="n" position="0 0 1"/>
    </body>
    <body name="B" mass="1" inertia="1 1 1" position="0 0 1"/>
    <spring name="S" type="dual" k1="1" from="A/cm" to="B/cm">
      <k1 value="2"/>
    </spring>
  </model>
</hsm>
)";
    expectExactly(check(xml), {"t.xml:4: error: body 'A': unknown element <nod> (allowed here: node)",
                               "t.xml:8: error: spring 'S': unknown element <k1> (allowed here: none)"});
}

// Elements that take no children must say so when given one, like <spring> does; a child
// element is a mistake (e.g. the position written as an element) that must not pass silently.
TEST(InputErrors, UnknownElementInsideLeafElements)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1">
      <node name="n" position="0 0 1">
        <position value="0 0 2"/>
      </node>
    </body>
  </model>
  <environment>
    <fixed_node name="f" position="0 0 -1"><note/></fixed_node>
    <constraint name="C" body="A" axes="x"><axis name="y"/></constraint>
  </environment>
  <simulation end="1" print_interval="0.1">
    <gravity g="1"><direction value="0 0 1"/></gravity>
  </simulation>
</hsm>
)";
    const hsm::Diagnostics d = check(xml);
    EXPECT_EQ(d.numErrors(), 4) << d.format();
    EXPECT_EQ(countAt(d, "t.xml", 5, hsm::Severity::Error, "unknown element <position> (allowed here: none)"), 1)
        << d.format();
    EXPECT_EQ(countAt(d, "t.xml", 10, hsm::Severity::Error, "unknown element <note> (allowed here: none)"), 1)
        << d.format();
    EXPECT_EQ(countAt(d, "t.xml", 11, hsm::Severity::Error, "unknown element <axis> (allowed here: none)"), 1)
        << d.format();
    EXPECT_EQ(countAt(d, "t.xml", 14, hsm::Severity::Error, "unknown element <direction> (allowed here: none)"), 1)
        << d.format();
}

TEST(InputErrors, UnknownAttribute)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1" colour="red"/>
  </model>
  <environment units="SI"/>
</hsm>
)";
    expectExactly(check(xml),
                  {"t.xml:3: error: body 'A': unknown attribute 'colour' (known: name, mass, inertia, products, "
                   "position, orientation, velocity, angular_velocity, source)",
                   "t.xml:5: error: <environment>: unknown attribute 'units' (this element takes none)"});
}

// ---------------------------------------------------------------------------------------------
// Missing required values
// ---------------------------------------------------------------------------------------------

// A missing value is reported once: a body without inertia must not also get
// "inertia is not positive definite" for the zeros that stand in for it.
TEST(InputErrors, MissingRequiredAttribute)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" inertia="1 1 1"/>
    <body name="B" mass="1" position="0 0 1"/>
    <body mass="1" inertia="1 1 1" position="0 0 2"/>
    <spring name="S" from="A/cm" to="B/cm"/>
  </model>
  <environment>
    <constraint name="C" body="A"/>
  </environment>
</hsm>
)";
    expectExactly(check(xml), {"t.xml:3: error: body 'A': missing required attribute 'mass'",
                               "t.xml:4: error: body 'B': missing required attribute 'inertia'",
                               "t.xml:5: error: <body>: missing required attribute 'name'",
                               "t.xml:6: error: spring 'S': missing required attribute 'type'",
                               "t.xml:9: error: constraint 'C': missing required attribute 'axes'"});
}

// An empty value is as missing as an absent one: a body, fixed node or constraint with
// name="" or a constraint with body="" must not be accepted silently.
TEST(InputErrors, EmptyRequiredValueIsAnError)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
    <body name="" mass="1" inertia="1 1 1" position="0 0 1"/>
  </model>
  <environment>
    <fixed_node name="" position="0 0 -1"/>
    <constraint name="C" body="" axes="x"/>
  </environment>
</hsm>
)";
    const hsm::Diagnostics d = check(xml);
    EXPECT_EQ(d.numErrors(), 3) << d.format();
    EXPECT_EQ(countAt(d, "t.xml", 4, hsm::Severity::Error, "attribute 'name'"), 1) << d.format();
    EXPECT_EQ(countAt(d, "t.xml", 7, hsm::Severity::Error, "attribute 'name'"), 1) << d.format();
    EXPECT_EQ(countAt(d, "t.xml", 8, hsm::Severity::Error, "attribute 'body'"), 1) << d.format();
}

// <include file=""> is reported at the include, not as a read error of the folder ".".
TEST(InputErrors, EmptyIncludeFileIsReportedAtTheInclude)
{
    const char* xml = R"(<hsm version="1">
  <include file=""/>
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
  </model>
</hsm>
)";
    const hsm::Diagnostics d = check(xml);
    EXPECT_EQ(d.numErrors(), 1) << d.format();
    EXPECT_EQ(countAt(d, "t.xml", 2, hsm::Severity::Error, "t.xml:2: error: <include>: "), 1) << d.format();
    EXPECT_FALSE(d.contains("malformed XML")) << d.format();
}

// ---------------------------------------------------------------------------------------------
// Malformed numbers
// ---------------------------------------------------------------------------------------------

// A malformed value is reported once: not also as "must be positive" (mass) or as
// "not positive definite" (inertia) for the value that could not be read.
TEST(InputErrors, MalformedNumber)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1kg" inertia="1 1 1"/>
    <body name="B" mass="1" inertia="1 1" position="0 0 1"/>
    <body name="C" mass="1" inertia="1 1 x" position="0 0 2"/>
    <body name="D" mass="1,5" inertia="1 1 1" position="0 0 3"/>
    <spring name="S" type="dual" k1="ten" from="A/cm" to="B/cm"/>
  </model>
  <simulation end="1.0.0" print_interval="0.1"/>
</hsm>
)";
    expectExactly(check(xml), {"t.xml:3: error: body 'A': attribute 'mass': '1kg' is not a number",
                               "t.xml:4: error: body 'B': attribute 'inertia': expected 3 numbers, got 2 ('1 1')",
                               "t.xml:5: error: body 'C': attribute 'inertia': 'x' is not a number",
                               "t.xml:6: error: body 'D': attribute 'mass': '1,5' is not a number",
                               "t.xml:7: error: spring 'S': attribute 'k1': 'ten' is not a number",
                               "t.xml:9: error: <simulation>: attribute 'end': '1.0.0' is not a number"});
}

// An optional attribute that could not be read is one mistake too: not also "not given" to the
// attribute it pairs with, nor "not below max".
TEST(InputErrors, MalformedOptionalNumberIsNotAlsoMissing)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
    <body name="B" mass="1" inertia="1 1 1" position="0 0 0.1"/>
    <disc name="D" lower="A/cm" upper="B/cm" axial="1e5" shear="1e5 1e5" bending="10 10" torsion="10"
          rotation_stop_stiffness="1 1 1" rotation_stop_positive="ten 0.1 0.1" preload_factor="2" preload_saturation="4OO"/>
    <muscle_material name="h" type="hill" max_isometric_force="1O0" optimal_fiber_length="0.1" tendon_slack_length="0.01"/>
    <muscle name="M" path="A/cm B/cm" area="1e-4" material="h"/>
    <spring name="S" type="tension" k1="100" from="A/cm" to="B/cm"/>
    <limit element="S" quantity="force" min="x"/>
    <limit element="S" quantity="length" min="0.01" max="y"/>
  </model>
  <simulation end="0.1" print_interval="0.01"/>
</hsm>
)";
    expectExactly(check(xml),
                  {"t.xml:5: error: disc 'D': attribute 'rotation_stop_positive': 'ten' is not a number",
                   "t.xml:5: error: disc 'D': attribute 'preload_saturation': '4OO' is not a number",
                   "t.xml:7: error: muscle_material 'h': attribute 'max_isometric_force': '1O0' is not a number",
                   "t.xml:10: error: <limit>: attribute 'min': 'x' is not a number",
                   "t.xml:11: error: <limit>: attribute 'max': 'y' is not a number"});
}

// ---------------------------------------------------------------------------------------------
// Duplicate names
// ---------------------------------------------------------------------------------------------

TEST(InputErrors, DuplicateNames)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1">
      <node name="n" position="0 0 1"/>
      <node name="n" position="0 0 2"/>
    </body>
    <body name="A" mass="1" inertia="1 1 1" position="0 0 5"/>
    <spring name="S" type="dual" k1="1" from="A/n" to="ground/f"/>
  </model>
  <environment>
    <fixed_node name="f" position="0 0 -1"/>
    <fixed_node name="f" position="0 0 -2"/>
    <spring name="S" type="dual" k1="1" from="A/cm" to="ground/f"/>
    <constraint name="C" body="A" axes="x"/>
    <constraint name="C" body="A" axes="y"/>
  </environment>
</hsm>
)";
    expectExactly(check(xml),
                  {"t.xml:7: error: body 'A': duplicate body name (first defined at t.xml:3)",
                   "t.xml:5: error: node 'A/n': duplicate node name in body (first defined at t.xml:4)",
                   "t.xml:12: error: fixed_node 'f': duplicate fixed node name (first defined at t.xml:11)",
                   "t.xml:13: error: spring 'S': duplicate spring name (first defined at t.xml:8)",
                   "t.xml:15: error: constraint 'C': duplicate constraint name (first defined at t.xml:14)"});
}

// ---------------------------------------------------------------------------------------------
// References to bodies and nodes
// ---------------------------------------------------------------------------------------------

// An unresolved end is reported once, and not also as a zero-length spring or similar.
TEST(InputErrors, UnknownBodyOrNodeInReference)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1">
      <node name="n" position="0 0 1"/>
    </body>
    <body name="B" mass="1" inertia="1 1 1" position="0 0 3"/>
    <spring name="S1" type="dual" k1="1" from="X/cm" to="B/cm"/>
    <spring name="S2" type="dual" k1="1" from="A/m" to="B/cm"/>
    <spring name="S3" type="dual" k1="1" from="A/n" to="B/top"/>
    <spring name="S4" type="dual" k1="1" from="A/n" to="B"/>
    <spring name="S5" type="dual" k1="1" from="X/cm" to="Y/n"/>
  </model>
</hsm>
)";
    expectExactly(check(xml),
                  {"t.xml:7: error: spring 'S1': attribute 'from': unknown body 'X'",
                   "t.xml:8: error: spring 'S2': attribute 'from': body 'A' has no node 'm'",
                   "t.xml:9: error: spring 'S3': attribute 'to': body 'B' has no node 'top'",
                   "t.xml:10: error: spring 'S4': attribute 'to': 'B' is not a node reference of the form Body/node",
                   "t.xml:11: error: spring 'S5': attribute 'from': unknown body 'X'",
                   "t.xml:11: error: spring 'S5': attribute 'to': unknown body 'Y'"});
}

TEST(InputErrors, GroundReferenceToUndeclaredFixedNode)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
  </model>
  <environment>
    <fixed_node name="anchor" position="0 0 -1"/>
    <spring name="R1" type="tension" k1="1" from="ground/anchor" to="A/cm"/>
    <spring name="R2" type="tension" k1="1" from="ground/ancor" to="A/cm"/>
  </environment>
</hsm>
)";
    expectExactly(check(xml), {"t.xml:8: error: spring 'R2': attribute 'from': there is no fixed node 'ancor' "
                               "(declare it as <fixed_node> in <environment>)"});
}

// Without any <environment> at all.
TEST(InputErrors, GroundReferenceWithoutEnvironment)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
    <spring name="R" type="dual" k1="1" from="A/cm" to="ground/seat"/>
  </model>
</hsm>
)";
    expectExactly(check(xml), {"t.xml:4: error: spring 'R': attribute 'to': there is no fixed node 'seat' "
                               "(declare it as <fixed_node> in <environment>)"});
}

// ---------------------------------------------------------------------------------------------
// Physically impossible bodies
// ---------------------------------------------------------------------------------------------

TEST(InputErrors, NonPositiveMass)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="0" inertia="1 1 1"/>
    <body name="B" mass="-2.5" inertia="1 1 1" position="0 0 1"/>
    <body name="C" mass="1" inertia="1 1 1" position="0 0 2"/>
  </model>
</hsm>
)";
    expectExactly(check(xml), {"t.xml:3: error: body 'A': attribute 'mass' must be positive, got 0",
                               "t.xml:4: error: body 'B': attribute 'mass' must be positive, got -2.5"});
}

TEST(InputErrors, InertiaNotPositiveDefinite)
{
    // C: the diagonal 1 1 1 is fine, but with Ixy = 2 the tensor [[1,2,0],[2,1,0],[0,0,1]]
    // has the eigenvalues 1 - 2 = -1, 1 and 1 + 2 = 3.
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="-1 2 2"/>
    <body name="B" mass="1" inertia="0 1 1" position="0 0 1"/>
    <body name="C" mass="1" inertia="1 1 1" products="2 0 0" position="0 0 2"/>
  </model>
</hsm>
)";
    expectExactly(check(xml),
                  {"t.xml:3: error: body 'A': inertia is not positive definite (principal moments -1 2 2 kg m^2)",
                   "t.xml:4: error: body 'B': inertia is not positive definite (principal moments 0 1 1 kg m^2)",
                   "t.xml:5: error: body 'C': inertia is not positive definite (principal moments -1 1 3 kg m^2)"});
}

TEST(InputErrors, InertiaViolatesTriangleInequality)
{
    // A: 3 > 1 + 1. B: a thin plate, Izz = Ixx + Iyy exactly, is possible. C: 4 > 1 + 2.
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 3"/>
    <body name="B" mass="1" inertia="1 1 2" position="0 0 1"/>
    <body name="C" mass="1" inertia="4 2 1" position="0 0 2"/>
  </model>
</hsm>
)";
    expectExactly(check(xml), {"t.xml:3: error: body 'A': inertia violates the triangle inequality: principal "
                               "moments 1 1 3 kg m^2, and 3 > 1 + 1",
                               "t.xml:5: error: body 'C': inertia violates the triangle inequality: principal "
                               "moments 1 2 4 kg m^2, and 4 > 1 + 2"});
}

// The diagonal 2 2 2 satisfies the triangle inequality, but with the product Ixy = 1.5 the
// tensor [[2,1.5,0],[1.5,2,0],[0,0,2]] has the principal moments 2 - 1.5 = 0.5, 2 and
// 2 + 1.5 = 3.5 (eigenvectors (1,-1,0), (0,0,1), (1,1,0)), and 3.5 > 0.5 + 2. The same with
// Iyz = 1.5 (the y-z block), and with Ixz = -1.5 (the sign does not matter).
TEST(InputErrors, InertiaWithProductsViolatesTriangleInequality)
{
    const hsm::Vec3d p = hsm::principalMoments({2, 2, 2}, {1.5, 0, 0});
    EXPECT_NEAR(p[0], 0.5, 1e-12);
    EXPECT_NEAR(p[1], 2.0, 1e-12);
    EXPECT_NEAR(p[2], 3.5, 1e-12);

    const char* xml = R"(<hsm version="1">
  <model>
    <body name="Diag" mass="1" inertia="2 2 2"/>
    <body name="Ixy" mass="1" inertia="2 2 2" products="1.5 0 0" position="0 0 1"/>
    <body name="Iyz" mass="1" inertia="2 2 2" products="0 0 1.5" position="0 0 2"/>
    <body name="Ixz" mass="1" inertia="2 2 2" products="0 -1.5 0" position="0 0 3"/>
  </model>
</hsm>
)";
    expectExactly(check(xml), {"t.xml:4: error: body 'Ixy': inertia violates the triangle inequality: principal "
                               "moments 0.5 2 3.5 kg m^2, and 3.5 > 0.5 + 2",
                               "t.xml:5: error: body 'Iyz': inertia violates the triangle inequality: principal "
                               "moments 0.5 2 3.5 kg m^2, and 3.5 > 0.5 + 2",
                               "t.xml:6: error: body 'Ixz': inertia violates the triangle inequality: principal "
                               "moments 0.5 2 3.5 kg m^2, and 3.5 > 0.5 + 2"});
}

// ---------------------------------------------------------------------------------------------
// Springs and constraints
// ---------------------------------------------------------------------------------------------

TEST(InputErrors, ZeroLengthSpring)
{
    // S1: A/n = (0,0,0) + (0,0,1) and B/m = (0,0,2) + (0,0,-1) coincide.
    // S2: ground/seat and A/cm are both at the origin.
    // S3: C is at (-1,0,0), yawed by 90 deg: its node (0,-1,0) is at (-1,0,0) + (1,0,0) = A/cm.
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1">
      <node name="n" position="0 0 1"/>
    </body>
    <body name="B" mass="1" inertia="1 1 1" position="0 0 2">
      <node name="m" position="0 0 -1"/>
    </body>
    <body name="C" mass="1" inertia="1 1 1" position="-1 0 0" orientation="90 0 0">
      <node name="k" position="0 -1 0"/>
    </body>
    <spring name="S1" type="dual" k1="1" from="A/n" to="B/m"/>
    <spring name="S3" type="dual" k1="1" from="A/cm" to="C/k"/>
    <spring name="OK" type="dual" k1="1" from="A/cm" to="B/cm"/>
  </model>
  <environment>
    <fixed_node name="seat" position="0 0 0"/>
    <spring name="S2" type="tension" k1="1" from="ground/seat" to="A/cm"/>
  </environment>
</hsm>
)";
    expectExactly(check(xml),
                  {"t.xml:12: error: spring 'S1': zero-length spring: its ends A/n and B/m coincide in the initial "
                   "pose, so its line of action is undefined",
                   "t.xml:13: error: spring 'S3': zero-length spring: its ends A/cm and C/k coincide in the initial "
                   "pose, so its line of action is undefined",
                   "t.xml:18: error: spring 'S2': zero-length spring: its ends ground/seat and A/cm coincide in the "
                   "initial pose, so its line of action is undefined"});
}

TEST(InputErrors, ConstraintOnMissingBody)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="Torso" mass="1" inertia="1 1 1"/>
  </model>
  <environment>
    <constraint name="Hold" body="Head" axes="x y z"/>
    <constraint name="Hold torso" body="Torso" axes="x"/>
    <constraint name="Hold ground" body="ground" axes="rx"/>
  </environment>
</hsm>
)";
    expectExactly(check(xml), {"t.xml:6: error: constraint 'Hold': constrains body 'Head', which does not exist",
                               "t.xml:8: error: constraint 'Hold ground': constrains body 'ground', which does not "
                               "exist"});
}

// ---------------------------------------------------------------------------------------------
// Includes
// ---------------------------------------------------------------------------------------------

TEST(InputErrors, IncludeOfMissingFile)
{
    TempDir tmp;
    const char* xml = R"(<hsm version="1">
  <include file="parts/missing.xml"/>
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
  </model>
</hsm>
)";
    const std::string missing = (tmp.path() / "parts" / "missing.xml").lexically_normal().string();
    expectExactly(check(xml, "main.xml", tmp.path().string()),
                  {"main.xml:2: error: <include>: cannot open file '" + missing + "'"});
}

// A scenario whose model is all in the missing file (as examples/scenarios/*.xml are): the
// one mistake is the missing file. "the model has no bodies" is its consequence, not a
// second mistake, and must not be reported as one.
TEST(InputErrors, IncludeOfMissingFileIsReportedOnce)
{
    TempDir tmp;
    writeText(tmp.path() / "scenarios" / "scenario.xml", R"(<hsm version="1">
  <include file="../models/spring_pair.xml"/>
  <simulation end="1" print_interval="0.01"/>
</hsm>
)");
    const std::string scenario = tmp.str("scenarios/scenario.xml");
    const hsm::Diagnostics d = checkFile(scenario);
    const std::string missing = (tmp.path() / "models" / "spring_pair.xml").string();
    expectExactly(d, {scenario + ":2: error: <include>: cannot open file '" + missing + "'"});
}

// a.xml includes b.xml, which includes a.xml: reported once, at the include that closes the
// cycle; the bodies of a.xml are read once (no duplicate-name errors).
TEST(InputErrors, IncludeCycle)
{
    TempDir tmp;
    writeText(tmp.path() / "a.xml", R"(<hsm version="1">
  <include file="b.xml"/>
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
  </model>
</hsm>
)");
    writeText(tmp.path() / "b.xml", R"(<hsm version="1">
  <model>
    <body name="B" mass="1" inertia="1 1 1" position="0 0 1"/>
  </model>
  <include file="a.xml"/>
</hsm>
)");
    const hsm::Diagnostics d = checkFile(tmp.str("a.xml"));
    expectExactly(d, {tmp.str("b.xml") + ":5: error: <include>: file '" + tmp.str("a.xml") +
                      "' includes itself (directly or indirectly)"});
}

TEST(InputErrors, IncludeOfItself)
{
    TempDir tmp;
    writeText(tmp.path() / "self.xml", R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
  </model>
  <include file="self.xml"/>
</hsm>
)");
    const hsm::Diagnostics d = checkFile(tmp.str("self.xml"));
    expectExactly(d, {tmp.str("self.xml") + ":5: error: <include>: file '" + tmp.str("self.xml") +
                      "' includes itself (directly or indirectly)"});
}

// ---------------------------------------------------------------------------------------------
// Everything in one pass, each mistake once
// ---------------------------------------------------------------------------------------------

TEST(InputErrors, SeveralMistakesAreAllReportedInOnePassEachOnce)
{
    const char* xml = R"(<hsm version="1">
  <model name="m">
    <body name="Head" mass="4.5" inertia="0.02 0.02 0.02" colour="red"/>
    <body name="Neck" mass="abc" inertia="0.01 0.01 0.01" position="0 0 0.1"/>
    <body name="Torso" mass="-3" inertia="0.2 0.2 0.2" position="0 0 0.4"/>
    <body name="Arm" mass="2" inertia="0.1 0.1 0.3" position="0 0 0.8"/>
    <body name="Leg" mass="2" inertia="0.1 0.1" position="0 0 1.2"/>
    <body name="Head" mass="1" inertia="0.01 0.01 0.01" position="0 0 1.6"/>
    <body name="Foot" mass="1" position="0 0 2.0"/>
    <joint name="J"/>
    <spring name="S1" type="dual" k1="1" from="Head/cm" to="Nose/tip"/>
    <spring name="S2" type="dual" k1="1" from="Head/cm" to="Neck/top"/>
    <spring name="S3" type="dual" k1="1" from="Head/cm" to="Head/cm"/>
    <spring name="S4" type="sideways" k1="1" from="Head/cm" to="Neck/cm"/>
  </model>
  <environment>
    <spring name="R" type="tension" k1="1" from="ground/seat" to="Torso/cm"/>
    <constraint name="Hold" body="Pelvis" axes="x y z"/>
  </environment>
  <simulation print_interval="0.01"/>
</hsm>
)";
    const hsm::Diagnostics d = check(xml);
    // 3 unknown attribute; 4 malformed mass (and not also "must be positive"); 5 mass <= 0;
    // 6 triangle inequality; 7 malformed inertia (and not also "not positive definite");
    // 8 duplicate name; 9 missing inertia (once); 10 unknown element; 11 unknown body;
    // 12 unknown node; 13 zero-length (and a warning: both ends on one body); 14 bad choice;
    // 17 undeclared fixed node; 18 constraint on a missing body; 20 missing end time (and not
    // also "end time 0 s is not after start time 0 s").
    expectExactly(
        d, {"t.xml:3: error: body 'Head': unknown attribute 'colour' (known: name, mass, inertia, products, "
            "position, orientation, velocity, angular_velocity, source)",
            "t.xml:4: error: body 'Neck': attribute 'mass': 'abc' is not a number",
            "t.xml:5: error: body 'Torso': attribute 'mass' must be positive, got -3",
            "t.xml:6: error: body 'Arm': inertia violates the triangle inequality: principal moments 0.1 0.1 0.3 "
            "kg m^2, and 0.3 > 0.1 + 0.1",
            "t.xml:7: error: body 'Leg': attribute 'inertia': expected 3 numbers, got 2 ('0.1 0.1')",
            "t.xml:8: error: body 'Head': duplicate body name (first defined at t.xml:3)",
            "t.xml:9: error: body 'Foot': missing required attribute 'inertia'",
            "t.xml:10: error: model 'm': unknown element <joint> (allowed here: body, attached_mass, spring, disc, facet, muscle_material, muscle, load_cell, limit, plane)",
            "t.xml:11: error: spring 'S1': attribute 'to': unknown body 'Nose'",
            "t.xml:12: error: spring 'S2': attribute 'to': body 'Neck' has no node 'top'",
            "t.xml:13: warning: spring 'S3': both ends are on body 'Head': the spring has no effect",
            "t.xml:13: error: spring 'S3': zero-length spring: its ends Head/cm and Head/cm coincide in the initial "
            "pose, so its line of action is undefined",
            "t.xml:14: error: spring 'S4': attribute 'type': 'sideways' is not one of tension|compression|dual",
            "t.xml:17: error: spring 'R': attribute 'from': there is no fixed node 'seat' (declare it as "
            "<fixed_node> in <environment>)",
            "t.xml:18: error: constraint 'Hold': constrains body 'Pelvis', which does not exist",
            "t.xml:20: error: <simulation>: missing required attribute 'end'"});
    EXPECT_EQ(d.numErrors(), 15);
    EXPECT_EQ(d.numWarnings(), 1);

    // The loader reports the same, all at once, in the exception.
    try {
        hsm::loadScenarioString(xml, "t.xml");
        ADD_FAILURE() << "loadScenarioString accepted a file with errors";
    } catch (const hsm::InputError& e) {
        EXPECT_EQ(formatted(e.diagnostics()), formatted(d));
        EXPECT_EQ(std::string(e.what()), d.format());
    }
}

// Two different mistakes in one element are two problems: a typo in one attribute must not
// hide an impossible inertia (or an impossible time range) in the same element.
TEST(InputErrors, TwoMistakesInOneElementAreBothReported)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
    <body name="B" mass="1" inertia="1 1 3" colour="red" position="0 0 1"/>
    <body name="A" mass="1" inertia="1 1 3" position="0 0 2"/>
  </model>
  <simulation end="0" print_interval="0.1" accuracy="1e-6" step="0.01"/>
</hsm>
)";
    expectExactly(check(xml),
                  {"t.xml:4: error: body 'B': unknown attribute 'colour' (known: name, mass, inertia, products, "
                   "position, orientation, velocity, angular_velocity, source)",
                   "t.xml:4: error: body 'B': inertia violates the triangle inequality: principal moments 1 1 3 kg "
                   "m^2, and 3 > 1 + 1",
                   "t.xml:5: error: body 'A': duplicate body name (first defined at t.xml:3)",
                   "t.xml:5: error: body 'A': inertia violates the triangle inequality: principal moments 1 1 3 kg "
                   "m^2, and 3 > 1 + 1",
                   "t.xml:7: error: <simulation>: unknown attribute 'step' (known: start, end, print_interval, "
                   "accuracy, integrator, step_control, rows, max_step, min_step, units, initial_state)",
                   "t.xml:7: error: <simulation>: end time 0 s is not after start time 0 s"});
}

TEST(InputErrors, MinimumStepAboveTheMaximumIsAnError)
{
    const char* xml = R"(<hsm version="1">
  <model><body name="A" mass="1" inertia="1 1 1"/></model>
  <simulation end="0.1" print_interval="0.01" min_step="1e-3" max_step="1e-4"/>
</hsm>
)";
    expectExactly(check(xml), {"t.xml:3: error: <simulation>: min_step 0.001 s is larger than max_step 0.0001 s"});
}

// Simbody's integrators have their own step control: step_control there would be silently ignored.
TEST(InputErrors, StepControlIsOnlyForRkMerson)
{
    const char* xml = R"(<hsm version="1">
  <model><body name="A" mass="1" inertia="1 1 1"/></model>
  <simulation end="0.1" print_interval="0.01" integrator="rk-merson-simbody" step_control="pi"/>
</hsm>
)";
    expectExactly(check(xml), {"t.xml:3: error: <simulation>: step_control applies only to integrator rk-merson, not rk-merson-simbody"});
    const char* unknown = R"(<hsm version="1">
  <model><body name="A" mass="1" inertia="1 1 1"/></model>
  <simulation end="0.1" print_interval="0.01" step_control="fast"/>
</hsm>
)";
    expectExactly(check(unknown), {"t.xml:3: error: <simulation>: attribute 'step_control': 'fast' is not one of pi|simbody"});
}

// Only hsm's own rk-merson stepper interpolates rows; Simbody's integrators would stop at every
// row whatever the attribute said.
TEST(InputErrors, InterpolatedRowsAreOnlyForRkMerson)
{
    const char* xml = R"(<hsm version="1">
  <model><body name="A" mass="1" inertia="1 1 1"/></model>
  <simulation end="0.1" print_interval="0.01" integrator="cpodes-bdf" rows="interpolated"/>
</hsm>
)";
    expectExactly(check(xml), {"t.xml:3: error: <simulation>: rows=\"interpolated\" needs integrator rk-merson, not "
                               "cpodes-bdf (whose rows are exact stops)"});
    const char* exact = R"(<hsm version="1">
  <model><body name="A" mass="1" inertia="1 1 1"/></model>
  <simulation end="0.1" print_interval="0.01" integrator="cpodes-bdf" rows="exact"/>
</hsm>
)";
    expectExactly(check(exact), {});
    const char* unknown = R"(<hsm version="1">
  <model><body name="A" mass="1" inertia="1 1 1"/></model>
  <simulation end="0.1" print_interval="0.01" rows="dense"/>
</hsm>
)";
    expectExactly(check(unknown), {"t.xml:3: error: <simulation>: attribute 'rows': 'dense' is not one of exact|interpolated"});
}

// Line numbers are not identities: an error in one element must not hide the errors of
// another element that happens to start on the same line.
TEST(InputErrors, ErrorInOneElementDoesNotHideErrorsOfAnotherOnTheSameLine)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="x" inertia="1 1 1"/><body name="B" mass="1" inertia="1 1 3" position="0 0 1"/>
  </model>
</hsm>
)";
    expectExactly(check(xml), {"t.xml:3: error: body 'A': attribute 'mass': 'x' is not a number",
                               "t.xml:3: error: body 'B': inertia violates the triangle inequality: principal "
                               "moments 1 1 3 kg m^2, and 3 > 1 + 1"});
}

// A position that could not be read is one mistake. The zeros standing in for it must not
// make a spring attached there look zero-length (a second, false, error on another line).
TEST(InputErrors, UnreadablePositionDoesNotYieldZeroLengthSpring)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
    <body name="B" mass="1" inertia="1 1 1" position="0 0 x"/>
    <body name="C" mass="1" inertia="1 1 1" position="0 0 2">
      <node name="n" position="0 0 -2 0"/>
    </body>
    <spring name="S1" type="dual" k1="1" from="A/cm" to="B/cm"/>
    <spring name="S2" type="dual" k1="1" from="A/cm" to="C/n"/>
    <spring name="S3" type="tension" k1="1" from="ground/f" to="A/cm"/>
  </model>
  <environment>
    <fixed_node name="f"/>
  </environment>
</hsm>
)";
    expectExactly(check(xml),
                  {"t.xml:4: error: body 'B': attribute 'position': 'x' is not a number",
                   "t.xml:6: error: node 'n': attribute 'position': expected 3 numbers, got 4 ('0 0 -2 0')",
                   "t.xml:13: error: fixed_node 'f': missing required attribute 'position'"});
}

// ---------------------------------------------------------------------------------------------
// Warnings
// ---------------------------------------------------------------------------------------------

TEST(InputErrors, WarningFormat)
{
    const char* xml = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
    <body name="B" mass="1" inertia="1 1 1" position="0 0 1"/>
    <spring name="S" type="dual" k1="10" damping_ramp="0.001" from="A/cm" to="B/cm"/>
  </model>
  <environment>
    <constraint name="C1" body="A" axes="x y z"/>
    <constraint name="C2" body="A" axes="x"/>
  </environment>
</hsm>
)";
    const std::vector<std::string> expected = {
        "t.xml:5: warning: spring 'S': 'damping_ramp' has no effect on a dual spring",
        "t.xml:9: warning: constraint 'C2': axis x of body 'A' is already constrained"};
    const hsm::Diagnostics d = check(xml);
    expectExactly(d, expected);
    EXPECT_FALSE(d.hasErrors());
    EXPECT_EQ(d.numWarnings(), 2);

    // Warnings do not stop the loader; they are handed back.
    hsm::Diagnostics warnings;
    hsm::Scenario sc;
    ASSERT_NO_THROW(sc = hsm::loadScenarioString(xml, "t.xml", &warnings));
    expectExactly(warnings, expected);
    for (const auto& w : warnings.items()) EXPECT_EQ(w.severity, hsm::Severity::Warning);
    EXPECT_EQ(sc.model.bodies.size(), 2u);
}

// ---------------------------------------------------------------------------------------------
// The command line
// ---------------------------------------------------------------------------------------------

namespace {

int runShell(const std::string& cmd)
{
    const int rc = std::system(cmd.c_str());
    if (rc == -1 || !WIFEXITED(rc)) return -1;
    return WEXITSTATUS(rc);
}

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

const char* kBadScenario = R"(<hsm version="1">
  <model>
    <body name="A" mass="1" inertia="1 1 1"/>
    <body name="B" mass="0" inertia="1 1 1" position="0 0 1"/>
    <spring name="S" type="dual" k1="10" from="A/cm" to="B/top"/>
  </model>
  <simulation end="0.1" print_interval="0.01"/>
</hsm>
)";

}  // namespace

// `hsm run` on a bad file: exit code non-zero, every message on stderr, and no result files in
// the output folder -- also none left over from an earlier, successful run in that folder.
TEST(InputErrors, CliRunOnBadFileFailsAndLeavesNoResults)
{
    TempDir tmp;
    const fs::path bad = tmp.path() / "bad.xml";
    writeText(bad, kBadScenario);
    const fs::path out = tmp.path() / "out";
    fs::create_directories(out);
    for (const char* f : {"results.csv", "channels.csv", "results.partial.csv"})
        writeText(out / f, "time,stale\n0,1\n");

    const fs::path err = tmp.path() / "stderr.txt";
    const int rc = runShell(std::string(HSM_CLI) + " run " + q(bad) + " -o " + q(out) + " > " +
                            q(tmp.path() / "stdout.txt") + " 2> " + q(err));
    EXPECT_NE(rc, 0);
    EXPECT_NE(rc, -1) << "the program did not exit normally";
    const std::string stderrText = readText(err);
    EXPECT_NE(stderrText.find(bad.string() + ":4: error: body 'B': attribute 'mass' must be positive, got 0"),
              std::string::npos)
        << stderrText;
    EXPECT_NE(stderrText.find(bad.string() + ":5: error: spring 'S': attribute 'to': body 'B' has no node 'top'"),
              std::string::npos)
        << stderrText;
    for (const char* f : {"results.csv", "channels.csv", "results.partial.csv"})
        EXPECT_FALSE(fs::exists(out / f)) << f << " is in the output folder of a run that failed";
}

// The same with an output folder that does not exist yet.
TEST(InputErrors, CliRunOnBadFileWithFreshOutputFolder)
{
    TempDir tmp;
    const fs::path bad = tmp.path() / "bad.xml";
    writeText(bad, kBadScenario);
    const fs::path out = tmp.path() / "fresh" / "out";
    const fs::path err = tmp.path() / "stderr.txt";
    const int rc = runShell(std::string(HSM_CLI) + " run " + q(bad) + " -o " + q(out) + " > " +
                            q(tmp.path() / "stdout.txt") + " 2> " + q(err));
    EXPECT_NE(rc, 0);
    EXPECT_NE(rc, -1);
    EXPECT_NE(readText(err).find(bad.string() + ":4: error: body 'B': attribute 'mass' must be positive, got 0"),
              std::string::npos)
        << readText(err);
    for (const char* f : {"results.csv", "channels.csv", "results.partial.csv"})
        EXPECT_FALSE(fs::exists(out / f)) << f;
}

// `hsm check` reports the same and exits non-zero too.
TEST(InputErrors, CliCheckOnBadFileFails)
{
    TempDir tmp;
    const fs::path bad = tmp.path() / "bad.xml";
    writeText(bad, kBadScenario);
    const fs::path err = tmp.path() / "stderr.txt";
    const int rc =
        runShell(std::string(HSM_CLI) + " check " + q(bad) + " > " + q(tmp.path() / "stdout.txt") + " 2> " + q(err));
    EXPECT_NE(rc, 0);
    EXPECT_NE(rc, -1);
    const std::string stderrText = readText(err);
    EXPECT_NE(stderrText.find(bad.string() + ":4: error: body 'B': attribute 'mass' must be positive, got 0"),
              std::string::npos)
        << stderrText;
    EXPECT_NE(stderrText.find(bad.string() + ":5: error: spring 'S': attribute 'to': body 'B' has no node 'top'"),
              std::string::npos)
        << stderrText;
}

// A disc's axial_blend blends 'axial' into 'axial_tension': without the latter it means nothing.
TEST(InputErrors, DiscAxialBlendWithoutAxialTensionIsAnError)
{
    const char* xml = R"(<hsm version="1">
  <model name="m">
    <body name="Upper" mass="1" inertia="0.001 0.001 0.001" position="0 0 -0.05"/>
    <body name="Lower" mass="0.1" inertia="1e-4 1.2e-4 0.8e-4" position="0 0 0"/>
    <disc name="d" lower="Lower/cm" upper="Upper/cm" axial="10" axial_blend="0.001" bending="50 50" torsion="50"/>
  </model>
</hsm>
)";
    const hsm::Diagnostics d = check(xml);
    ASSERT_EQ(d.items().size(), 1u) << d.format();
    EXPECT_EQ(d.items()[0].format(),
              "t.xml:5: error: disc 'd': attribute 'axial_blend': it blends 'axial' into 'axial_tension', which is not given");
}

// The same for the compression side: axial_compression_blend means nothing without axial_compression.
TEST(InputErrors, DiscAxialCompressionBlendWithoutAxialCompressionIsAnError)
{
    const char* xml = R"(<hsm version="1">
  <model name="m">
    <body name="Upper" mass="1" inertia="0.001 0.001 0.001" position="0 0 -0.05"/>
    <body name="Lower" mass="0.1" inertia="1e-4 1.2e-4 0.8e-4" position="0 0 0"/>
    <disc name="d" lower="Lower/cm" upper="Upper/cm" axial="10" axial_compression_blend="0.001" bending="50 50" torsion="50"/>
  </model>
</hsm>
)";
    const hsm::Diagnostics d = check(xml);
    ASSERT_EQ(d.items().size(), 1u) << d.format();
    EXPECT_EQ(d.items()[0].format(),
              "t.xml:5: error: disc 'd': attribute 'axial_compression_blend': it blends 'axial' into "
              "'axial_compression', which is not given");
}
