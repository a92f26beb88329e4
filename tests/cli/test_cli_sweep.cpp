// `hsm sweep` and `hsm sweep-merge` end to end on a spring pair of milliseconds per run: the
// variants are the runs `hsm run` makes of the same values, a diverging variant is reported while
// the others complete, shards merged are the whole sweep byte for byte, and a resumed sweep runs
// only what is missing.

#include "CliTestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;

namespace {

using hsm_test::hsmCli;
using hsm_test::slurp;

// A 'Head' of mass m hanging from a held body on a spring of k1 = 10 N/m (slack at the start),
// dropped under 1 g: an undamped oscillator whose lowest point is 2 m g / k1 below the start
// at t = pi sqrt(m / k1). k2 = 1e300 N/m^3 throws it to infinity at once.
std::string model(const std::string& mass, const std::string& k2)
{
    return R"(<hsm version="1">
  <model name="pair">
    <body name="Upper" mass="1" inertia="0.001 0.001 0.001" position="0 0 -0.1">
      <node name="bottom" position="0 0 0.05"/>
    </body>
    <body name="Head" mass=")" + mass + R"(" inertia="1e-4 1e-4 1e-4" position="0 0 0.05">
      <node name="top" position="0 0 -0.05"/>
    </body>
    <spring name="Link" type="dual" k1="10" k2=")" + k2 + R"(" from="Upper/bottom" to="Head/top"/>
  </model>
  <environment><constraint name="Hold" body="Upper" axes="x y z rx ry rz"/></environment>
</hsm>
)";
}

const char* kScenario = R"(<hsm version="1">
  <include file="model.xml"/>
  <simulation end="0.36" print_interval="0.0002" accuracy="1e-7" min_step="1e-6">
    <gravity g="1" direction="0 0 1"/>
    <output element="body" quantities="position acceleration" names="Head"/>
    <output element="spring" quantities="force"/>
  </simulation>
</hsm>
)";

const char* kSweep = R"(<sweep scenario="scenario.xml" design="full">
  <parameter element="body" name="Head" attribute="mass" values="0.1 0.2"/>
  <parameter element="spring" name="Link" attribute="k2" values="0 1e300 5"/>
</sweep>
)";

class CliSweep : public ::testing::Test {
protected:
    static void SetUpTestSuite()
    {
        dir_ = fs::temp_directory_path() / ("hsm_cli_sweep_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        std::ofstream(dir_ / "model.xml") << model("0.1", "0");
        std::ofstream(dir_ / "scenario.xml") << kScenario;
        std::ofstream(dir_ / "sweep.xml") << kSweep;
        wholeRc_ = hsmCli("sweep " + (dir_ / "sweep.xml").string() + " -o " + (dir_ / "whole").string() + " -j 2",
                          dir_ / "whole.txt");
    }
    static void TearDownTestSuite() { fs::remove_all(dir_); }

    static std::vector<std::string> lines(const std::string& text)
    {
        std::vector<std::string> out;
        std::istringstream in(text);
        for (std::string l; std::getline(in, l);) out.push_back(l);
        return out;
    }
    static int count(const std::string& text, const std::string& what)
    {
        int n = 0;
        for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
        return n;
    }

    static fs::path dir_;
    static int wholeRc_;
};

fs::path CliSweep::dir_;
int CliSweep::wholeRc_ = -1;

TEST_F(CliSweep, EveryVariantHasARowAndTheDivergingOnesFailAlone)
{
    EXPECT_EQ(wholeRc_, 3) << slurp(dir_ / "whole.txt");  // some variants failed
    const auto rows = lines(slurp(dir_ / "whole" / "summary.csv"));
    ASSERT_EQ(rows.size(), 7u) << slurp(dir_ / "whole.txt");
    EXPECT_EQ(rows[0], "index,body:Head.mass,spring:Link.k2,status,HIC15,HIC36,NIC,Nij_50th_male,Nij_5th_female,DRI");
    const std::vector<std::pair<std::string, bool>> expected = {{"0,0.1,0,", true},  {"1,0.1,1e300,", false}, {"2,0.1,5,", true},
                                                                {"3,0.2,0,", true},  {"4,0.2,1e300,", false}, {"5,0.2,5,", true}};
    for (size_t k = 0; k < expected.size(); ++k) {
        const std::string& r = rows[k + 1];
        EXPECT_EQ(r.rfind(expected[k].first, 0), 0u) << r;
        const std::string status = r.substr(expected[k].first.size());
        if (expected[k].second) {
            EXPECT_EQ(status.rfind("ok,", 0), 0u) << r;
            EXPECT_TRUE(fs::exists(dir_ / "whole" / ("variant-000" + std::to_string(k)) / "results.csv"));
        } else {
            EXPECT_EQ(status.rfind("\"failed: the simulation failed: ", 0), 0u) << r;
            EXPECT_TRUE(fs::exists(dir_ / "whole" / ("variant-000" + std::to_string(k)) / "results.partial.csv"));
        }
    }
    EXPECT_EQ(count(slurp(dir_ / "whole.txt"), "hsm sweep: ran variant-"), 6);
}

TEST_F(CliSweep, VariantsAreTheRunsOfHsmRunWithTheSameValues)
{
    for (const auto& [k, mass, k2] : std::vector<std::tuple<int, std::string, std::string>>{{0, "0.1", "0"}, {5, "0.2", "5"}}) {
        const fs::path d = dir_ / ("single-" + std::to_string(k));
        fs::create_directories(d);
        std::ofstream(d / "model.xml") << model(mass, k2);
        std::ofstream(d / "scenario.xml") << kScenario;
        ASSERT_EQ(hsmCli("run " + (d / "scenario.xml").string() + " -o " + (d / "out").string() + " -q", d / "run.txt"), 0)
            << slurp(d / "run.txt");
        const fs::path v = dir_ / "whole" / ("variant-000" + std::to_string(k));
        EXPECT_EQ(slurp(v / "results.csv"), slurp(d / "out" / "results.csv")) << k;
        EXPECT_EQ(slurp(v / "channels.csv"), slurp(d / "out" / "channels.csv")) << k;
        // summary.csv carries the run's HIC15 (9 significant digits).
        const auto js = nlohmann::json::parse(slurp(d / "out" / "summary.json"));
        std::string hic;
        for (const auto& r : lines(slurp(dir_ / "whole" / "summary.csv")))
            if (r.rfind(std::to_string(k) + ",", 0) == 0) hic = r.substr(r.find(",ok,") + 4, r.find(',', r.find(",ok,") + 4) - r.find(",ok,") - 4);
        ASSERT_FALSE(hic.empty());
        const double hic15 = js["criteria"]["HIC15"]["value"].get<double>();
        EXPECT_NEAR(std::stod(hic), hic15, 1e-8 * hic15) << k;
    }
    // Physics of the linear variant (k2 = 0, m = 0.1 kg): the lowest point 2 m g / k1 below the start.
    std::istringstream in(slurp(dir_ / "whole" / "variant-0000" / "results.csv"));
    std::string header;
    std::getline(in, header);
    int col = 0;
    {
        std::istringstream h(header);
        std::string c;
        for (int i = 0; std::getline(h, c, ','); ++i)
            if (c.rfind("Head.position.z", 0) == 0) col = i;
    }
    double zMax = -1;
    for (std::string l; std::getline(in, l);) {
        std::istringstream r(l);
        std::string c;
        for (int i = 0; std::getline(r, c, ','); ++i)
            if (i == col) zMax = std::max(zMax, std::stod(c));
    }
    EXPECT_NEAR(zMax - 0.05, 2 * 0.1 * 9.80665 / 10, 1e-4 * 0.196);
}

TEST_F(CliSweep, ThreeShardsMergedAreTheWholeSweep)
{
    std::string dirs;
    for (int k = 1; k <= 3; ++k) {
        const fs::path o = dir_ / ("shard" + std::to_string(k));
        const int rc = hsmCli("sweep " + (dir_ / "sweep.xml").string() + " -o " + o.string() + " --shard " + std::to_string(k) + "/3",
                              dir_ / ("shard" + std::to_string(k) + ".txt"));
        // k2 = 1e300 (variants 1 and 4) fails, in shard 2 only.
        EXPECT_EQ(rc, k == 2 ? 3 : 0) << slurp(dir_ / ("shard" + std::to_string(k) + ".txt"));
        dirs += " " + o.string();
        EXPECT_EQ(lines(slurp(o / "summary.csv")).size(), 3u);  // header and variants k-1, k+2
        EXPECT_FALSE(fs::exists(o / "sensitivity.csv"));           // a shard is part of the design
    }
    ASSERT_EQ(hsmCli("sweep-merge" + dirs + " -o " + (dir_ / "merged").string(), dir_ / "merge.txt"), 0) << slurp(dir_ / "merge.txt");
    EXPECT_EQ(slurp(dir_ / "merged" / "summary.csv"), slurp(dir_ / "whole" / "summary.csv"));
    // The merge computes the sensitivity the whole sweep does, from the same rows.
    ASSERT_TRUE(fs::exists(dir_ / "whole" / "sensitivity.csv"));
    EXPECT_EQ(slurp(dir_ / "merged" / "sensitivity.csv"), slurp(dir_ / "whole" / "sensitivity.csv"));
    EXPECT_EQ(lines(slurp(dir_ / "whole" / "sensitivity.csv")).front(), "output,parameter,method,value,r2,rows");
    // Two shards are not the design: the merge names what is missing and writes nothing.
    EXPECT_EQ(hsmCli("sweep-merge " + (dir_ / "shard1").string() + " " + (dir_ / "shard2").string() + " -o " +
                         (dir_ / "merged2").string(), dir_ / "merge2.txt"), 1);
    EXPECT_EQ(slurp(dir_ / "merge2.txt"),
              "hsm: error: 2 variant(s) of the design are in none of the folders (2, 5); run the missing shards first\n");
    EXPECT_FALSE(fs::exists(dir_ / "merged2" / "summary.csv"));
}

TEST_F(CliSweep, AResumedSweepRunsOnlyWhatIsMissing)
{
    // A copy of the whole sweep with variant 3 lost (e.g. a killed job), the marker of variant 2 too.
    const fs::path r = dir_ / "resume";
    fs::copy(dir_ / "whole", r, fs::copy_options::recursive);
    fs::remove_all(r / "variant-0003");
    fs::remove(r / "variant-0002" / "row.csv");
    const auto before = fs::last_write_time(r / "variant-0000" / "results.csv");
    EXPECT_EQ(hsmCli("sweep " + (dir_ / "sweep.xml").string() + " -o " + r.string(), dir_ / "resume.txt"), 3);
    const std::string out = slurp(dir_ / "resume.txt");
    EXPECT_NE(out.find("4 already complete, running 2 on 1 thread(s)"), std::string::npos) << out;
    EXPECT_EQ(count(out, "hsm sweep: ran variant-"), 2) << out;
    EXPECT_NE(out.find("ran variant-0002: ok"), std::string::npos) << out;
    EXPECT_NE(out.find("ran variant-0003: ok"), std::string::npos) << out;
    EXPECT_EQ(fs::last_write_time(r / "variant-0000" / "results.csv"), before);
    EXPECT_EQ(slurp(r / "summary.csv"), slurp(dir_ / "whole" / "summary.csv"));
}

TEST_F(CliSweep, AParameterThatNamesNothingStopsTheSweepBeforeAnyRun)
{
    std::ofstream(dir_ / "bad.xml") << R"(<sweep scenario="scenario.xml">
  <parameter element="body" name="Head" attribute="mass" values="0.1"/>
  <parameter element="body" name="Hed" attribute="mass" values="0.1 0.2"/>
</sweep>
)";
    EXPECT_EQ(hsmCli("sweep " + (dir_ / "bad.xml").string() + " -o " + (dir_ / "bad").string(), dir_ / "bad.txt"), 1);
    EXPECT_EQ(slurp(dir_ / "bad.txt"), (dir_ / "bad.xml").string() + ":3: error: <parameter>: <body name=\"Hed\"> attribute 'mass': "
                                       "no such element in the scenario (files read: " + (dir_ / "scenario.xml").string() + ", " +
                                       (dir_ / "model.xml").string() + ")\n");
    EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

}  // namespace
