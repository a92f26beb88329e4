// The run report's data (docs/report.md): the animation's poses and forces (SceneRecorder)
// against closed forms, min-max decimation keeping the peaks, RFC 4648 base64, corridors read
// from CSV with their errors, and the report JSON built from a run folder.

#include <hsm/hsm.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

constexpr double g0 = 9.80665;

/// The inverse of hsm::base64Encode, for reading the report's arrays back.
std::vector<unsigned char> base64Decode(const std::string& s)
{
    std::vector<unsigned char> out;
    unsigned v = 0;
    int bits = 0;
    for (char c : s) {
        int d;
        if (c >= 'A' && c <= 'Z') d = c - 'A';
        else if (c >= 'a' && c <= 'z') d = c - 'a' + 26;
        else if (c >= '0' && c <= '9') d = c - '0' + 52;
        else if (c == '+') d = 62;
        else if (c == '/') d = 63;
        else break;  // '='
        v = (v << 6) | d;
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(static_cast<unsigned char>((v >> bits) & 0xff));
        }
    }
    return out;
}

std::vector<double> typedArray(const Json& j)
{
    const auto bytes = base64Decode(j.at("b64").get<std::string>());
    std::vector<double> v;
    if (j.at("dtype") == "f64") {
        v.resize(bytes.size() / 8);
        std::memcpy(v.data(), bytes.data(), bytes.size());
    } else {
        std::vector<float> f(bytes.size() / 4);
        std::memcpy(f.data(), bytes.data(), bytes.size());
        v.assign(f.begin(), f.end());
    }
    return v;
}

fs::path scratch(const std::string& name)
{
    const fs::path d = fs::temp_directory_path() / ("hsm_test_run_report_" + name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A 2 kg ball hangs at rest from a fixed node on a spring (k = 1000 N/m, slack 0.1 m) stretched by
// m g / k; a second ball falls freely beside it. Rows every 10 ms for 1 s.
std::string hangingAndFalling(const std::string& simulationChildren = "")
{
    const double stretch = 2 * g0 / 1000;
    return R"(<hsm version="1">
  <model name="hang and fall">
    <body name="Hanging" mass="2" inertia="0.002 0.002 0.002" position="0 0 )" + hsm::formatNumber(0.1 + stretch, 17) + R"(">
      <node name="top" position="0 0 -0.01"/>
    </body>
    <body name="Falling" mass="1" inertia="0.001 0.001 0.001" position="0.5 0 0"/>
    <spring name="Hanger" type="dual" from="ground/hook" to="Hanging/top" k1="1000" slack_length="0.09"/>
  </model>
  <environment>
    <fixed_node name="hook" position="0 0 0"/>
  </environment>
  <simulation end="1" print_interval="0.01" accuracy="1e-10">)" + simulationChildren + R"(</simulation>
</hsm>)";
}

}  // namespace

TEST(Base64, Rfc4648TestVectors)
{
    for (const auto& [in, out] : std::vector<std::pair<std::string, std::string>>{
             {"", ""}, {"f", "Zg=="}, {"fo", "Zm8="}, {"foo", "Zm9v"}, {"foob", "Zm9vYg=="}, {"fooba", "Zm9vYmE="}, {"foobar", "Zm9vYmFy"}})
        EXPECT_EQ(hsm::base64Encode(in.data(), in.size()), out) << in;
    // Every byte value survives (the alphabet's last two characters included).
    std::string all;
    for (int b = 0; b < 256; ++b) all += static_cast<char>(b);
    const auto back = base64Decode(hsm::base64Encode(all.data(), all.size()));
    ASSERT_EQ(back.size(), 256u);
    for (int b = 0; b < 256; ++b) EXPECT_EQ(back[b], b);
}

TEST(SeriesDecimation, FewRowsAreKeptAsTheyAre)
{
    const std::vector<double> t{0, 1, 2};
    const auto d = hsm::decimateMinMax(t, {{5, 6, 7}}, 4);
    EXPECT_FALSE(d.decimated);
    EXPECT_EQ(d.time, t);
    EXPECT_EQ(d.values[0], (std::vector<double>{5, 6, 7}));
    EXPECT_THROW(hsm::decimateMinMax(t, {{1, 2}}, 4), std::invalid_argument);
    EXPECT_THROW(hsm::decimateMinMax(t, {{1, 2, 3}}, 1), std::invalid_argument);
}

TEST(SeriesDecimation, MinMaxBucketsKeepEveryPeakAndTheEndsOfARamp)
{
    // 1000 rows into 100 points: 50 buckets of 20 rows. A 3-period sine with a spike at row 617.
    const int n = 1000;
    std::vector<double> t(n), s(n), ramp(n);
    for (int i = 0; i < n; ++i) {
        t[i] = 0.001 * i;
        s[i] = std::sin(2 * M_PI * 3 * t[i]);
        ramp[i] = 2.0 * i;
    }
    s[617] = 5;
    const auto d = hsm::decimateMinMax(t, {s, ramp}, 100);
    ASSERT_TRUE(d.decimated);
    ASSERT_EQ(d.time.size(), 100u);
    for (int b = 0; b < 50; ++b) {
        EXPECT_DOUBLE_EQ(d.time[2 * b], t[20 * b]);
        EXPECT_DOUBLE_EQ(d.time[2 * b + 1], t[20 * b + 19]);
        // A rising ramp's bucket minimum and maximum are its first and last rows.
        EXPECT_DOUBLE_EQ(d.values[1][2 * b], ramp[20 * b]);
        EXPECT_DOUBLE_EQ(d.values[1][2 * b + 1], ramp[20 * b + 19]);
    }
    EXPECT_EQ(*std::max_element(d.values[0].begin(), d.values[0].end()), 5.0);  // the spike
    EXPECT_EQ(*std::min_element(d.values[0].begin(), d.values[0].end()), *std::min_element(s.begin(), s.end()));
    // The spike's bucket (rows 600..619) gives the spike in its second point (the minimum, 600's
    // sin(3.6 pi) = -0.951, comes first), at the bucket's last time: < 1 bucket from the true 0.617 s.
    EXPECT_EQ(d.values[0][61], 5.0);
    EXPECT_NEAR(d.values[0][60], std::sin(2 * M_PI * 3 * 0.6), 1e-15);
}

TEST(SceneRecorder, PosesAndForcesFollowTheClosedForms)
{
    const hsm::Scenario sc = hsm::loadScenarioString(hangingAndFalling());
    hsm::Simulation sim(sc);
    // 101 rows kept at most 10 frames apart by a stride of 11: rows 0, 11, ..., 99 and the last, 100.
    const int stride = hsm::SceneRecorder::strideFor(101, 10);
    EXPECT_EQ(stride, 11);
    hsm::SceneRecorder scene(sc, sim.model(), stride, 100);
    long row = 0;
    sim.setRowObserver([&](const SimTK::State& s) { scene.record(sim.system(), s, row++); });
    ASSERT_TRUE(sim.run().completed);
    ASSERT_EQ(scene.numFrames(), 11);
    EXPECT_NEAR(scene.times()[1], 0.11, 1e-12);
    EXPECT_NEAR(scene.times().back(), 1.0, 1e-12);
    ASSERT_EQ(scene.carriers(), (std::vector<std::string>{"Hanging", "Falling"}));
    for (int f = 0; f < scene.numFrames(); ++f) {
        const double t = scene.times()[f];
        const double* hang = scene.pose(0, f);
        const double* fall = scene.pose(1, f);
        EXPECT_NEAR(hang[2], 0.1 + 2 * g0 / 1000, 1e-9) << "the hanging ball stays at rest, t = " << t;
        EXPECT_NEAR(fall[0], 0.5, 1e-12);
        EXPECT_NEAR(fall[2], 0.5 * g0 * t * t, 1e-9) << "free fall, z down, t = " << t;
        EXPECT_NEAR(fall[3], 1.0, 1e-12);  // w of the identity quaternion: no rotation
        EXPECT_NEAR(scene.force(0, f), 2 * g0, 1e-6) << "the hanger holds m g, t = " << t;
    }
    ASSERT_EQ(scene.elements().size(), 1u);
    const hsm::SceneElement& hanger = scene.elements()[0];
    EXPECT_EQ(hanger.kind, "spring");
    EXPECT_EQ(hanger.role, "ligament");  // declared in <model> (a restraint is declared in <environment>)
    EXPECT_EQ(hanger.points[0].carrier, "ground");
    EXPECT_EQ(hanger.points[1].carrier, "Hanging");
    EXPECT_NEAR(hanger.points[1].p[2], -0.01, 1e-15);  // the node, in the body frame
}

TEST(Corridor, BandIsReadScaledAndItsChannelRecorded)
{
    const fs::path dir = scratch("corridor");
    writeFile(dir / "band.csv", "# a test band, in g and ms\ntime_ms,mean,sd\n0,1,0.5\n10,2,0.25\n20,-1,1\n");
    const hsm::Scenario sc = hsm::loadScenarioString(hangingAndFalling(
        "<output element=\"body\" quantities=\"position\"/>"
        "<corridor element=\"Falling\" quantity=\"acceleration.z\" file=\"" + (dir / "band.csv").string() +
        "\" time_scale=\"0.001\" time_offset=\"0.5\" scale=\"-9.80665\" label=\"test band\" source=\"made up\"/>"));
    ASSERT_EQ(sc.simulation.corridors.size(), 1u);
    const hsm::CorridorSpec& c = sc.simulation.corridors[0];
    EXPECT_EQ(c.channel(), "Falling.acceleration.z");
    EXPECT_EQ(c.label, "test band");
    EXPECT_EQ(c.t, (std::vector<double>{0.5, 0.51, 0.52}));
    // scale < 0 swaps the bounds: lower = -g (mean + sd), upper = -g (mean - sd).
    EXPECT_NEAR(c.lower[0], -g0 * 1.5, 1e-12);
    EXPECT_NEAR(c.upper[0], -g0 * 0.5, 1e-12);
    EXPECT_NEAR(c.lower[2], 0.0, 1e-12);
    EXPECT_NEAR(c.upper[2], g0 * 2, 1e-12);
    EXPECT_NEAR(c.mean[1], -g0 * 2, 1e-12);
    // The <output> selection leaves accelerations out; the corridor's quantity is recorded anyway.
    hsm::Simulation sim(sc);
    EXPECT_GE(sim.recorder().indexOf("Falling.acceleration.z"), 0);
    EXPECT_LT(sim.recorder().indexOf("Falling.velocity.z"), 0);
}

TEST(Corridor, BadCorridorsAreRefusedWithFileAndLine)
{
    const fs::path dir = scratch("bad_corridor");
    writeFile(dir / "cols.csv", "t,avg,spread\n0,1,2\n");
    writeFile(dir / "order.csv", "t,lower,upper\n0,1,2\n0.2,1,2\n0.1,1,2\n");
    writeFile(dir / "crossed.csv", "t,lower,upper\n0,1,2\n0.1,3,2\n");
    const auto corridor = [&](const std::string& attrs) { return "\n    <corridor " + attrs + "/>"; };
    const std::string xml = hangingAndFalling(
        corridor("element=\"Nose\" quantity=\"position.x\" file=\"" + (dir / "cols.csv").string() + "\"") +
        corridor("element=\"Falling\" quantity=\"position\" file=\"" + (dir / "cols.csv").string() + "\"") +
        corridor("element=\"Falling\" quantity=\"position.x\" file=\"" + (dir / "cols.csv").string() + "\"") +
        corridor("element=\"Falling\" quantity=\"position.y\" file=\"" + (dir / "order.csv").string() + "\"") +
        corridor("element=\"Falling\" quantity=\"position.z\" file=\"" + (dir / "crossed.csv").string() + "\"") +
        corridor("element=\"Hanger\" quantity=\"force\" file=\"" + (dir / "missing.csv").string() + "\"") +
        corridor("element=\"Hanging\" quantity=\"position.z\" file=\"" + (dir / "crossed.csv").string() + "\" baseline=\"end\""));
    try {
        hsm::loadScenarioString(xml);
        FAIL() << "no error";
    } catch (const hsm::InputError& e) {
        const std::string m = e.what();
        const std::string d = dir.string();
        for (const std::string& want : std::vector<std::string>{
                 "<string>:13: error: <corridor Nose.position.x>: no element named 'Nose'",
                 "<string>:14: error: <corridor Falling.position>: quantity 'position' has components: give position.x, "
                 "position.y or position.z",
                 "<string>:15: error: <corridor Falling.position.x>: attribute 'file': " + d +
                     "/cols.csv has no columns 'lower' and 'upper', nor 'mean' and 'sd' (it has: t, avg, spread)",
                 "<string>:16: error: <corridor Falling.position.y>: attribute 'file': " + d +
                     "/order.csv: the times are not increasing at data row 3 (0.2, then 0.1)",
                 "<string>:17: error: <corridor Falling.position.z>: attribute 'file': " + d +
                     "/crossed.csv: data row 2 has its upper bound below its lower bound",
                 "<string>:18: error: <corridor Hanger.force>: attribute 'file': " + d + "/missing.csv: cannot read the file",
                 "<string>:19: error: <corridor>: attribute 'baseline': 'end' is not one of zero|start"})
            EXPECT_NE(m.find(want), std::string::npos) << "missing: " << want << "\nin:\n" << m;
    }
}

TEST(ReportData, RunFolderBecomesTheReportJson)
{
    // A run folder as `hsm run` writes it, made here through the library.
    const fs::path dir = scratch("folder");
    writeFile(dir / "band.csv", "t,mean,sd\n0,0,0.01\n1,0,0.01\n");
    const std::string xml = hangingAndFalling("<corridor element=\"Hanging\" quantity=\"position.z\" file=\"" +
                                              (dir / "band.csv").string() + "\" baseline=\"start\"/>");
    writeFile(dir / "scenario.xml", xml);
    hsm::Diagnostics diags;
    hsm::Scenario sc = hsm::readScenarioFile((dir / "scenario.xml").string(), diags);
    hsm::validateScenario(sc, diags);
    ASSERT_FALSE(diags.hasErrors()) << diags.format();
    hsm::Simulation sim(sc);
    hsm::SceneRecorder scene(sc, sim.model(), 1, 100);
    long row = 0;
    sim.setRowObserver([&](const SimTK::State& s) { scene.record(sim.system(), s, row++); });
    const hsm::RunResult r = sim.run();
    ASSERT_TRUE(r.completed);
    {
        std::ofstream res(dir / "results.csv"), ch(dir / "channels.csv"), sj(dir / "scene.json"), rj(dir / "run.json");
        hsm::writeResultsHeader(res, sim.recorder());
        for (int k = 0; k < sim.recorder().numRows(); ++k) hsm::writeResultsRow(res, sim.recorder(), k, hsm::OutputUnits::SI);
        hsm::writeChannelsCsv(ch, sim.recorder(), hsm::OutputUnits::SI);
        scene.writeJson(sj);
        hsm::writeRunDescription(rj, sc, {r.completed, r.endTime, r.failure}, "test");
    }
    const Json d = Json::parse(hsm::reportDataJson(dir.string()));
    EXPECT_EQ(d.at("format"), "hsm-report/1");
    EXPECT_EQ(d.at("title"), "hang and fall");
    EXPECT_EQ(d.at("status").at("completed"), true);
    EXPECT_EQ(d.at("criteria"), nullptr);  // no summary.json in this folder
    ASSERT_EQ(d.at("texts").size(), 1u);
    EXPECT_EQ(d.at("texts")[0].at("text"), xml);  // the scenario as it was read

    // Channels: the time column is the series' time; the others name their element and its type.
    const Json& ch = d.at("channels");
    const hsm::Recorder& rec = sim.recorder();
    ASSERT_EQ(ch.size(), rec.channels().size());  // the recorder has no "time" channel; the CSV's first column is time
    int fallZ = -1;
    for (size_t i = 0; i < ch.size(); ++i)
        if (ch[i].at("name") == "Falling.position.z") fallZ = static_cast<int>(i);
    ASSERT_GE(fallZ, 0);
    EXPECT_EQ(ch[fallZ].at("kind"), "body");
    EXPECT_EQ(ch[fallZ].at("element"), "Falling");
    EXPECT_EQ(ch[fallZ].at("unit"), "m");
    for (const Json& c : ch)
        if (c.at("name") == "Hanger.force") EXPECT_EQ(c.at("kind"), "spring");

    // The series: every row (101 <= 4000), float32 of the free fall's closed form.
    EXPECT_EQ(d.at("series").at("decimated"), false);
    const auto t = typedArray(d.at("series").at("time"));
    const auto z = typedArray(d.at("series").at("values")[fallZ]);
    ASSERT_EQ(t.size(), 101u);
    for (size_t k = 0; k < t.size(); ++k) {
        EXPECT_NEAR(t[k], 0.01 * k, 1e-12);
        EXPECT_NEAR(z[k], 0.5 * g0 * t[k] * t[k], 1e-6);
    }
    // The scene: poses of both bodies, the hanger's force m g.
    const auto hangPose = typedArray(d.at("scene").at("poses").at("Hanging"));
    ASSERT_EQ(hangPose.size(), 7u * 101);
    EXPECT_NEAR(hangPose[2], 0.1 + 2 * g0 / 1000, 1e-7);
    EXPECT_NEAR(typedArray(d.at("scene").at("forces").at("Hanger"))[50], 2 * g0, 1e-5);
    // The corridor: a change from the start, so the start value is added: z0 +- 0.01 m.
    ASSERT_EQ(d.at("corridors").size(), 1u);
    const Json& c = d.at("corridors")[0];
    EXPECT_EQ(c.at("channel"), "Hanging.position.z");
    EXPECT_NEAR(typedArray(c.at("lower"))[0], 0.1 + 2 * g0 / 1000 - 0.01, 1e-7);
    EXPECT_NEAR(typedArray(c.at("upper"))[1], 0.1 + 2 * g0 / 1000 + 0.01, 1e-7);
    EXPECT_NEAR(typedArray(c.at("mean"))[1], 0.1 + 2 * g0 / 1000, 1e-7);

    // A run that stopped early leaves results.partial.csv: the report says partial even if run.json does not.
    fs::rename(dir / "results.csv", dir / "results.partial.csv");
    EXPECT_EQ(Json::parse(hsm::reportDataJson(dir.string())).at("status").at("completed"), false);
    // A folder without run.json is not a run folder.
    fs::remove(dir / "run.json");
    try {
        hsm::reportDataJson(dir.string());
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), (dir / "run.json").string() + ": missing; '" + dir.string() +
                                             "' is not the output folder of an 'hsm run' (or one made before reports "
                                             "existed: run it again)");
    }
}

TEST(ReportData, TemplateGetsTheDataWithEveryLessThanSignEscaped)
{
    const std::string html = "<script type=\"application/json\" id=\"hsm-data\">__HSM_REPORT_DATA_JSON__</script>";
    EXPECT_EQ(hsm::fillReportTemplate(html, R"({"text":"</script><b>"})"),
              R"(<script type="application/json" id="hsm-data">{"text":"\u003c/script>\u003cb>"}</script>)");
    EXPECT_EQ(Json::parse(std::string(R"({"text":"\u003c/script>"})")).at("text"), "</script>");  // JSON reads it back
    try {
        hsm::fillReportTemplate(html + html, "{}");
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_STREQ(e.what(), "the report template must hold the placeholder __HSM_REPORT_DATA_JSON__ exactly once");
    }
    EXPECT_THROW(hsm::fillReportTemplate("<html></html>", "{}"), std::runtime_error);
}
