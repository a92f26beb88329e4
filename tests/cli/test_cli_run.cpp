// `hsm run`, `hsm info` and `hsm check` end to end, against the library's own numbers.

#include <hsm/hsm.h>

#include "CliTestSupport.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

const std::string kScenario = std::string(HSM_SOURCE_DIR) + "/examples/scenarios/spring_pair_drop.xml";

using hsm_test::hsmCli;
using hsm_test::slurp;

std::vector<std::vector<std::string>> readCsv(const fs::path& p)
{
    std::vector<std::vector<std::string>> rows;
    std::istringstream in(slurp(p));
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::string cell;
        bool quoted = false;
        for (char c : line) {
            if (c == '"') quoted = !quoted;
            else if (c == ',' && !quoted) {
                cells.push_back(cell);
                cell.clear();
            } else cell += c;
        }
        cells.push_back(cell);
        rows.push_back(cells);
    }
    return rows;
}

class CliRun : public ::testing::Test {
protected:
    void SetUp() override
    {
        dir = fs::temp_directory_path() / ("hsm_cli_run_" + std::to_string(::getpid()));
        fs::remove_all(dir);
        fs::create_directories(dir);
    }
    void TearDown() override { fs::remove_all(dir); }
    fs::path dir;
};

TEST_F(CliRun, WritesNamedColumnsThatMatchTheLibrary)
{
    ASSERT_EQ(hsmCli("run " + kScenario + " -o " + (dir / "a").string(), dir / "stdout.txt"), 0) << slurp(dir / "stdout.txt");
    for (const char* f : {"results.csv", "channels.csv", "log.txt"}) EXPECT_TRUE(fs::exists(dir / "a" / f)) << f;
    EXPECT_FALSE(fs::exists(dir / "a" / "results.partial.csv"));

    const auto rows = readCsv(dir / "a" / "results.csv");
    const std::vector<std::string> header = {"time",
                                             "Lower.position.x",     "Lower.position.y",     "Lower.position.z",
                                             "Lower.velocity.x",     "Lower.velocity.y",     "Lower.velocity.z",
                                             "Lower.acceleration.x", "Lower.acceleration.y", "Lower.acceleration.z",
                                             "Link.force",           "Link.length"};
    EXPECT_EQ(rows.at(0), header);

    // The same scenario run in this process gives the same numbers.
    hsm::Simulation sim(hsm::loadScenario(kScenario));
    ASSERT_TRUE(sim.run().completed);
    const auto& rec = sim.recorder();
    ASSERT_EQ(static_cast<int>(rows.size()) - 1, rec.numRows());
    ASSERT_EQ(rec.numRows(), 126);  // 0 .. 1.25 s every 0.01 s
    for (int r = 0; r < rec.numRows(); ++r) {
        EXPECT_NEAR(std::stod(rows[r + 1][0]), 0.01 * r, 1e-12);
        for (int c = 0; c < static_cast<int>(rec.channels().size()); ++c)
            EXPECT_NEAR(std::stod(rows[r + 1][c + 1]), rec.row(r)[c], 1e-11 * (1 + std::abs(rec.row(r)[c])))
                << header[c + 1] << " row " << r;
    }
    // And they are physics: the spring carries k (z - z0) and the body accelerates at g - T/m.
    const int z = rec.indexOf("Lower.position.z"), f = rec.indexOf("Link.force"), a = rec.indexOf("Lower.acceleration.z");
    for (int r = 0; r < rec.numRows(); ++r) {
        EXPECT_NEAR(rec.row(r)[f], 10 * (rec.row(r)[z] - 0.05), 1e-12);
        EXPECT_NEAR(rec.row(r)[a], hsm::kStandardGravity - rec.row(r)[f] / 0.1, 1e-9);
    }

    const auto channels = readCsv(dir / "a" / "channels.csv");
    EXPECT_EQ(channels.at(0), (std::vector<std::string>{"name", "unit", "description"}));
    EXPECT_EQ(channels.at(1), (std::vector<std::string>{"time", "s", "simulation time"}));
    EXPECT_EQ(channels.at(4), (std::vector<std::string>{"Lower.position.z", "m", "Lower centre of mass position, ground frame, z"}));
    EXPECT_EQ(channels.at(11), (std::vector<std::string>{"Link.force", "N", "Link tension (positive pulls the ends together)"}));

    const std::string log = slurp(dir / "a" / "log.txt");
    EXPECT_NE(log.find("Status: HSM has successfully read the input files: 2 file(s)."), std::string::npos) << log;
    EXPECT_NE(log.find("Status: The simulation completed:"), std::string::npos) << log;
}

TEST_F(CliRun, SecondRunGivesByteIdenticalResults)
{
    ASSERT_EQ(hsmCli("run -q " + kScenario + " -o " + (dir / "a").string(), dir / "o1.txt"), 0);
    ASSERT_EQ(hsmCli("run -q " + kScenario + " -o " + (dir / "b").string(), dir / "o2.txt"), 0);
    const std::string a = slurp(dir / "a" / "results.csv"), b = slurp(dir / "b" / "results.csv");
    EXPECT_GT(a.size(), 10000u);
    EXPECT_EQ(a, b);
}

TEST_F(CliRun, EnglishUnitsConvertOnlyAtTheWriter)
{
    const fs::path sim = dir / "english.xml";
    std::ofstream(sim) << "<hsm version=\"1\">\n  <include file=\"" << HSM_SOURCE_DIR
                       << "/models/verification/spring_pair.xml\"/>\n"
                          "  <simulation end=\"0.3\" print_interval=\"0.1\" accuracy=\"1e-8\" units=\"English\">\n"
                          "    <output element=\"body\" quantities=\"position\" names=\"Lower\"/>\n"
                          "    <output element=\"spring\" quantities=\"force\"/>\n  </simulation>\n</hsm>\n";
    ASSERT_EQ(hsmCli("run -q " + sim.string() + " -o " + (dir / "e").string(), dir / "o.txt"), 0) << slurp(dir / "o.txt");
    const auto rows = readCsv(dir / "e" / "results.csv");
    const auto units = readCsv(dir / "e" / "channels.csv");
    EXPECT_EQ(units.at(4)[1], "ft");
    EXPECT_EQ(units.at(5)[1], "lbf");
    // At t = 0 the body is at z = 0.05 m = 0.164042 ft and the spring is unstretched.
    EXPECT_NEAR(std::stod(rows.at(1)[3]), 0.05 / 0.3048, 1e-12);
    EXPECT_NEAR(std::stod(rows.at(1)[4]), 0.0, 1e-15);
    // Force and length stay consistent in the new units: T [lbf] = k (z - z0) / 4.44822 with z in m.
    for (int r = 1; r < static_cast<int>(rows.size()); ++r) {
        const double zm = std::stod(rows[r][3]) * 0.3048;
        EXPECT_NEAR(std::stod(rows[r][4]), 10 * (zm - 0.05) / 4.4482216152605, 1e-9);
    }
}

TEST_F(CliRun, RunWithoutASimulationElementIsAnInputError)
{
    const std::string model = std::string(HSM_SOURCE_DIR) + "/models/verification/spring_pair.xml";
    EXPECT_EQ(hsmCli("run " + model + " -o " + (dir / "m").string(), dir / "o.txt"), 1);
    EXPECT_NE(slurp(dir / "o.txt").find(model + ": error: no <simulation> element: 'hsm run' needs one (times, print interval)"),
              std::string::npos)
        << slurp(dir / "o.txt");
    EXPECT_FALSE(fs::exists(dir / "m" / "results.csv"));
    EXPECT_FALSE(fs::exists(dir / "m" / "results.partial.csv"));
    EXPECT_FALSE(fs::exists(dir / "m" / "channels.csv"));
    EXPECT_NE(slurp(dir / "m" / "log.txt").find("Error: The input has 1 error(s); nothing was simulated."), std::string::npos);
}

TEST_F(CliRun, EveryShippedModelAndScenarioChecksClean)
{
    int files = 0;
    for (const char* folder : {"/models", "/examples/scenarios"})
        for (const auto& e : fs::recursive_directory_iterator(std::string(HSM_SOURCE_DIR) + folder)) {
            if (e.path().extension() != ".xml") continue;
            // settled-state files (<hsm_state>) are data for scenarios, not scenarios; tests/unit/test_hcsm_nbdl.cpp checks them
            if (slurp(e.path()).find("<hsm_state") != std::string::npos) continue;
            ++files;
            EXPECT_EQ(hsmCli("check " + e.path().string(), dir / "c.txt"), 0) << slurp(dir / "c.txt");
            EXPECT_NE(slurp(dir / "c.txt").find(": ok (0 warning(s))"), std::string::npos) << slurp(dir / "c.txt");
        }
    EXPECT_GE(files, 6);
}

TEST_F(CliRun, InfoCountsElementsDegreesOfFreedomAndEquations)
{
    ASSERT_EQ(hsmCli("info " + kScenario, dir / "info.txt"), 0);
    const std::string out = slurp(dir / "info.txt");
    EXPECT_NE(out.find("rigid bodies: 2\n"), std::string::npos) << out;
    EXPECT_NE(out.find("springs: 1 (model), 0 (environment)\n"), std::string::npos) << out;
    EXPECT_NE(out.find("constraints: 1 (6 axes)\n"), std::string::npos) << out;
    EXPECT_NE(out.find("degrees of freedom: 6\n"), std::string::npos) << out;
    EXPECT_NE(out.find("first-order equations: 24 (12 per rigid body + 0 element states)\n"), std::string::npos) << out;
    EXPECT_NE(out.find("total mass: 1.1 kg\n"), std::string::npos) << out;
    EXPECT_NE(out.find("load cells: 0, limits: 0\n"), std::string::npos) << out;
    // The HCSM: the upper and lower neck cells, and the limits its generator writes (docs/models.md#limits):
    // six discs, 6 levels x 6 lower-cervical ligaments, the two alar ligaments and the transverse one,
    // and the chest's penetration (docs/models.md#chin-chest); its one plane.
    ASSERT_EQ(hsmCli(std::string("info ") + HSM_SOURCE_DIR + "/examples/scenarios/nbdl-frontal-15g.xml", dir / "i2.txt"), 0);
    EXPECT_NE(slurp(dir / "i2.txt").find("load cells: 2, limits: 46\n"), std::string::npos) << slurp(dir / "i2.txt");
    EXPECT_NE(slurp(dir / "i2.txt").find("facets: 14\n"), std::string::npos) << slurp(dir / "i2.txt");
    EXPECT_NE(slurp(dir / "i2.txt").find("frames: 1, planes: 1\n"), std::string::npos) << slurp(dir / "i2.txt");
}

TEST_F(CliRun, CheckAcceptsTheShippedFilesAndHelpDescribesEveryCommand)
{
    EXPECT_EQ(hsmCli("check " + kScenario + " " + HSM_SOURCE_DIR + "/models/verification/spring_pair.xml", dir / "c.txt"), 0);
    EXPECT_NE(slurp(dir / "c.txt").find("spring_pair.xml: ok (0 warning(s))"), std::string::npos) << slurp(dir / "c.txt");
    ASSERT_EQ(hsmCli("--help", dir / "h.txt"), 0);
    const std::string help = slurp(dir / "h.txt");
    for (const char* cmd : {"run", "check", "info", "schema"}) EXPECT_NE(help.find(cmd), std::string::npos) << cmd;
    ASSERT_EQ(hsmCli("run --help", dir / "rh.txt"), 0);
    EXPECT_NE(slurp(dir / "rh.txt").find("--output"), std::string::npos);
}

}  // namespace

TEST_F(CliRun, PrintIntervalOptionOverridesTheScenarios)
{
    // spring_pair_drop runs 1.2566 s: with rows every 0.1 s, t = 0, 0.1, ..., 1.2 (13 rows).
    ASSERT_EQ(hsmCli("run " + kScenario + " --print-interval 0.1 -o " + (dir / "p").string(), dir / "stdout.txt"), 0)
        << slurp(dir / "stdout.txt");
    const auto csv = readCsv(dir / "p" / "results.csv");
    ASSERT_EQ(csv.size(), 1u + 13u);  // header and rows
    EXPECT_NEAR(std::stod(csv.back()[0]), 1.2, 1e-12);
    EXPECT_NE(slurp(dir / "p" / "log.txt").find("Print interval 0.1 s (--print-interval)."), std::string::npos);
    // Longer than the run: refused, nothing written but the log.
    EXPECT_EQ(hsmCli("run " + kScenario + " --print-interval 5 -o " + (dir / "q").string(), dir / "err.txt"), 1);
    EXPECT_EQ(slurp(dir / "err.txt"), "hsm: error: --print-interval 5 s is longer than the run (1.2566 s)\n");
    EXPECT_FALSE(fs::exists(dir / "q" / "results.csv"));
    EXPECT_FALSE(fs::exists(dir / "q" / "summary.json"));
}

TEST_F(CliRun, RowsOptionOverridesTheScenarios)
{
    // spring_pair_drop: 1.2566 s with rows every 0.01 s (126 rows); its steps at accuracy 1e-6 are
    // longer than that, so interpolated rows let them be.
    ASSERT_EQ(hsmCli("run " + kScenario + " -q -o " + (dir / "e").string(), dir / "e.txt"), 0) << slurp(dir / "e.txt");
    ASSERT_EQ(hsmCli("run " + kScenario + " --rows interpolated -q -o " + (dir / "i").string(), dir / "i.txt"), 0)
        << slurp(dir / "i.txt");
    const std::string log = slurp(dir / "i" / "log.txt");
    EXPECT_NE(log.find("Rows interpolated (--rows)."), std::string::npos) << log;
    const auto steps = [](const std::string& text) {
        const auto at = text.find("The simulation completed: ");
        return at == std::string::npos ? -1 : std::stoi(text.substr(at + 26));
    };
    const int exactSteps = steps(slurp(dir / "e" / "log.txt")), interpolatedSteps = steps(log);
    EXPECT_GE(exactSteps, 125);  // at least one per row
    EXPECT_GT(interpolatedSteps, 0);
    EXPECT_LT(interpolatedSteps, exactSteps / 2);
    const auto exact = readCsv(dir / "e" / "results.csv"), interpolated = readCsv(dir / "i" / "results.csv");
    ASSERT_EQ(exact.size(), 1u + 126u);
    ASSERT_EQ(interpolated.size(), exact.size());
    for (size_t r = 1; r < exact.size(); ++r) EXPECT_EQ(interpolated[r][0], exact[r][0]) << "row " << r;  // the same times
    // Only rk-merson interpolates: refused for another integrator, nothing written but the log.
    std::string other = slurp(kScenario);
    other.replace(other.find("<simulation "), 12, "<simulation integrator=\"cpodes-bdf\" ");
    other.replace(other.find("../../models/"), 13, std::string(HSM_SOURCE_DIR) + "/models/");
    std::ofstream(dir / "bdf.xml") << other;
    EXPECT_EQ(hsmCli("run " + (dir / "bdf.xml").string() + " --rows interpolated -o " + (dir / "b").string(), dir / "b.txt"), 1);
    EXPECT_EQ(slurp(dir / "b.txt"),
              "hsm: error: --rows interpolated needs integrator rk-merson, not cpodes-bdf (whose rows are exact stops)\n");
    EXPECT_FALSE(fs::exists(dir / "b" / "results.csv"));
}

TEST_F(CliRun, CommandLineMistakesAreInputErrors)
{
    // Exit 1, as for a mistake in a file, and a message that names the option.
    EXPECT_EQ(hsmCli("run " + kScenario + " --print-interval -1 -o " + (dir / "n").string(), dir / "n.txt"), 1);
    EXPECT_EQ(slurp(dir / "n.txt"),
              "hsm: error: --print-interval: must be a positive number, not -1\nRun with --help for more information.\n");
    EXPECT_EQ(hsmCli("run " + kScenario + " --rows dense -o " + (dir / "d").string(), dir / "d.txt"), 1);
    EXPECT_EQ(slurp(dir / "d.txt"), "hsm: error: --rows: dense not in {exact,interpolated}\nRun with --help for more information.\n");
    EXPECT_EQ(hsmCli("run", dir / "m.txt"), 1);
    EXPECT_EQ(slurp(dir / "m.txt"), "hsm: error: SIM.xml is required\nRun with --help for more information.\n");
    EXPECT_FALSE(fs::exists(dir / "n"));
    EXPECT_FALSE(fs::exists(dir / "d"));
}
