// ResultsRowWriter: results.csv rows written on a thread of their own must be the bytes that
// writeResultsCsv writes, flushed as promised, and refused after finish().

#include <hsm/hsm.h>

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

namespace {

// A 1 kg body falling from rest for 0.5 s, every channel recorded.
const char* kFalling = R"(<hsm version="1">
  <model><body name="Ball" mass="1" inertia="1e-3 1e-3 1e-3"/></model>
  <simulation end="0.5" print_interval="0.01"/>
</hsm>)";

// A stringbuf that counts the flushes (pubsync) it is asked for.
class CountingBuf : public std::stringbuf {
public:
    int syncs = 0;

protected:
    int sync() override
    {
        ++syncs;
        return std::stringbuf::sync();
    }
};

std::string viaWriter(const hsm::Recorder& rec, hsm::OutputUnits units, std::chrono::milliseconds every, int* syncs)
{
    CountingBuf buf;
    std::ostream out(&buf);
    hsm::writeResultsHeader(out, rec);
    {
        hsm::ResultsRowWriter w(out, hsm::channelQuantities(rec), units, every);
        for (int r = 0; r < rec.numRows(); ++r) w.push(rec.times()[r], rec.row(r));
        w.finish();
        if (syncs) *syncs = buf.syncs;
    }
    return buf.str();
}

}  // namespace

TEST(ResultsRowWriter, WritesTheBytesOfWriteResultsCsv)
{
    hsm::Simulation sim(hsm::loadScenarioString(kFalling));
    ASSERT_TRUE(sim.run().completed);
    const hsm::Recorder& rec = sim.recorder();
    ASSERT_EQ(rec.numRows(), 51);
    for (hsm::OutputUnits units : {hsm::OutputUnits::SI, hsm::OutputUnits::English}) {
        std::ostringstream expected;
        hsm::writeResultsCsv(expected, rec, units);
        EXPECT_EQ(viaWriter(rec, units, std::chrono::milliseconds(200), nullptr), expected.str());
    }
    // The last row's fall, 0.5 g t^2 = 1.2258 m at 0.5 s, is in the text (SI: m; English: ft).
    const std::string si = viaWriter(rec, hsm::OutputUnits::SI, std::chrono::milliseconds(200), nullptr);
    const int z = rec.indexOf("Ball.position.z");
    EXPECT_NEAR(rec.row(50)[z], 0.5 * 9.80665 * 0.25, 1e-9);
    EXPECT_NE(si.find(hsm::formatNumber(rec.row(50)[z], 12)), std::string::npos);
}

TEST(ResultsRowWriter, FlushesOnlyAtFinishWhenTheIntervalIsLong)
{
    hsm::Simulation sim(hsm::loadScenarioString(kFalling));
    ASSERT_TRUE(sim.run().completed);
    int syncs = -1;
    const std::string text = viaWriter(sim.recorder(), hsm::OutputUnits::SI, std::chrono::hours(1), &syncs);
    EXPECT_EQ(syncs, 1);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1 + 51);
}

TEST(ResultsRowWriter, RowsReachTheFileWithinTheFlushIntervalThoughNoBatchIsFull)
{
    // The worker is woken for every kBatch rows, or when flushEvery has passed: a slow run's
    // rows are not held back until a batch fills.
    struct Buf : std::stringbuf {
        std::atomic<int> syncs{0};
        int sync() override
        {
            ++syncs;
            return std::stringbuf::sync();
        }
    } buf;
    std::ostream out(&buf);
    hsm::ResultsRowWriter w(out, {hsm::Quantity::Length}, hsm::OutputUnits::SI, std::chrono::milliseconds(20));
    static_assert(hsm::ResultsRowWriter::kBatch > 2);
    w.push(0, {1.5});
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    w.push(1, {2.5});  // 50 ms after the last wake: wakes the worker, which writes both and flushes
    const auto start = std::chrono::steady_clock::now();
    while (buf.syncs == 0 && std::chrono::steady_clock::now() - start < std::chrono::seconds(5))
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    EXPECT_GE(buf.syncs.load(), 1) << "no flush before finish()";
    w.finish();
    EXPECT_EQ(buf.str(), "0,1.5\n1,2.5\n");
}

TEST(ResultsRowWriter, RefusesARowAfterFinish)
{
    std::ostringstream out;
    hsm::ResultsRowWriter w(out, {hsm::Quantity::Length}, hsm::OutputUnits::SI);
    w.push(0, {1.5});
    w.finish();
    EXPECT_EQ(out.str(), "0,1.5\n");
    try {
        w.push(1, {2.5});
        FAIL() << "no exception";
    } catch (const std::logic_error& e) {
        EXPECT_STREQ(e.what(), "ResultsRowWriter::push() after finish(): the row would not be written");
    }
    w.finish();  // again: nothing more happens
    EXPECT_EQ(out.str(), "0,1.5\n");
}
