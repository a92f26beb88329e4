// Sensitivity of a sweep's outputs to its parameters (hsm/sweep/Sensitivity.h): normalised slopes
// of a one-at-a-time table and standardised regression coefficients of any other, against hand
// calculations on outputs that are known linear functions of the parameters.

#include <hsm/hsm.h>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace {

hsm::SweepRow row(int index, std::vector<std::string> values, std::map<std::string, std::string> results,
                  std::string status = "ok")
{
    return {index, std::move(values), std::move(status), std::move(results)};
}

std::string num(double x) { return hsm::formatNumber(x, 17); }

const hsm::SensitivityEntry& find(const std::vector<hsm::SensitivityEntry>& es, const std::string& o, const std::string& p)
{
    for (const auto& e : es)
        if (e.output == o && e.parameter == p) return e;
    throw std::runtime_error("no entry " + o + " / " + p);
}

}  // namespace

TEST(SweepSensitivity, OneAtATimeGivesNormalisedSlopesAroundTheBase)
{
    // y = 4 x1 + 2 x2 + 1 about the base (2, 3): y0 = 15, so S1 = 4 * 2 / 15 and S2 = 2 * 3 / 15.
    // "zero" is 0 at the base: no normalised slope. A failed row is left out.
    hsm::SweepTable t;
    t.parameterColumns = {"body:A.mass", "body:B.mass"};
    const auto y = [](double x1, double x2) { return num(4 * x1 + 2 * x2 + 1); };
    const auto z = [](double x1, double) { return num(x1 - 2); };
    t.rows = {row(0, {"2", "3"}, {{"y", y(2, 3)}, {"zero", z(2, 3)}}),
              row(1, {"1", "3"}, {{"y", y(1, 3)}, {"zero", z(1, 3)}}),
              row(2, {"3", "3"}, {{"y", y(3, 3)}, {"zero", z(3, 3)}}),
              row(3, {"2", "2"}, {{"y", y(2, 2)}, {"zero", z(2, 2)}}),
              row(4, {"2", "4"}, {{"y", "999"}, {"zero", "999"}}, "failed: diverged"),
              row(5, {"2", "5"}, {{"y", y(2, 5)}, {"zero", z(2, 5)}})};
    const auto es = hsm::sweepSensitivity(t);
    ASSERT_EQ(es.size(), 4u);
    const auto& s1 = find(es, "y", "body:A.mass");
    EXPECT_EQ(s1.method, "normalised slope");
    EXPECT_NEAR(*s1.value, 8.0 / 15, 1e-12);
    EXPECT_EQ(s1.rows, 3);
    EXPECT_NEAR(*find(es, "y", "body:B.mass").value, 6.0 / 15, 1e-12);
    EXPECT_EQ(find(es, "y", "body:B.mass").rows, 3);  // base, row 3, row 5 (row 4 failed)
    EXPECT_FALSE(find(es, "zero", "body:A.mass").value.has_value());
}

TEST(SweepSensitivity, AFullGridGivesStandardisedRegressionCoefficients)
{
    // y = 2 x1 + 0.1 x2 on the 3 x 3 grid x1 in {1, 2, 3}, x2 in {10, 20, 30}: var(x1) = 0.75,
    // var(x2) = 75, and on a full grid the two are uncorrelated, so var(y) = 4 * 0.75 + 0.01 * 75
    // = 3.75 and SRC1 = 2 sqrt(0.75 / 3.75) = 0.894427, SRC2 = 0.1 sqrt(75 / 3.75) = 0.447214;
    // the fit is exact: R^2 = 1, and SRC1^2 + SRC2^2 = 1. "text" is not a number: left out.
    hsm::SweepTable t;
    t.parameterColumns = {"x1", "x2"};
    int k = 0;
    for (double x1 : {1.0, 2.0, 3.0})
        for (double x2 : {10.0, 20.0, 30.0})
            t.rows.push_back(row(k++, {num(x1), num(x2)}, {{"y", num(2 * x1 + 0.1 * x2)}, {"text", "n/a"}}));
    const auto es = hsm::sweepSensitivity(t);
    ASSERT_EQ(es.size(), 2u);
    EXPECT_EQ(es[0].method, "SRC");
    EXPECT_NEAR(*find(es, "y", "x1").value, 2 * std::sqrt(0.75 / 3.75), 1e-12);
    EXPECT_NEAR(*find(es, "y", "x2").value, 0.1 * std::sqrt(75 / 3.75), 1e-12);
    EXPECT_NEAR(*es[0].r2, 1.0, 1e-12);
    EXPECT_EQ(es[0].rows, 9);

    std::ostringstream csv;
    hsm::writeSensitivityCsv(csv, es);
    EXPECT_EQ(csv.str(), "output,parameter,method,value,r2,rows\ny,x1,SRC,0.894427,1,9\ny,x2,SRC,0.447214,1,9\n");
}

TEST(SweepSensitivity, TooFewRowsForTheFitGiveNoValue)
{
    // Two parameters need at least 4 rows for a fit with an intercept and a residual.
    hsm::SweepTable t;
    t.parameterColumns = {"x1", "x2"};
    t.rows = {row(0, {"1", "1"}, {{"y", "1"}}), row(1, {"2", "3"}, {{"y", "2"}}), row(2, {"3", "2"}, {{"y", "4"}})};
    const auto es = hsm::sweepSensitivity(t);
    ASSERT_EQ(es.size(), 2u);
    EXPECT_FALSE(es[0].value.has_value());
    EXPECT_FALSE(es[1].value.has_value());
}
