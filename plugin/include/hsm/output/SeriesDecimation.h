#pragma once
/// @file SeriesDecimation: fewer points of many time histories for display, without losing
/// their peaks.

#include <vector>

namespace hsm {

/// Min-max decimation to at most `maxPoints` (>= 2) points on one time base shared by every
/// series. The rows are cut into B = floor(maxPoints / 2) buckets of consecutive rows (sizes
/// differ by at most one); bucket [i0, i1) gives two points, at the times of its first and last
/// rows, and there each series takes its bucket minimum and maximum, in the order they occur.
/// So every series' global extremes are kept exactly, their times move by less than one bucket,
/// and a signal that is monotonic within each bucket is drawn through its true end values.
/// With no more rows than maxPoints everything is returned as it is.
struct DecimatedSeries {
    std::vector<double> time;
    std::vector<std::vector<double>> values;  ///< values[s][point]
    bool decimated = false;
};

DecimatedSeries decimateMinMax(const std::vector<double>& time, const std::vector<std::vector<double>>& values,
                               int maxPoints);

}  // namespace hsm
