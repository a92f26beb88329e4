#include "hsm/output/SeriesDecimation.h"

#include <stdexcept>

namespace hsm {

DecimatedSeries decimateMinMax(const std::vector<double>& time, const std::vector<std::vector<double>>& values,
                               int maxPoints)
{
    if (maxPoints < 2) throw std::invalid_argument("decimateMinMax: maxPoints must be at least 2");
    for (const auto& v : values)
        if (v.size() != time.size()) throw std::invalid_argument("decimateMinMax: a series' length is not the time's");
    const std::size_t n = time.size();
    DecimatedSeries out;
    if (n <= static_cast<std::size_t>(maxPoints)) {
        out.time = time;
        out.values = values;
        return out;
    }
    out.decimated = true;
    const std::size_t buckets = static_cast<std::size_t>(maxPoints) / 2;
    out.values.assign(values.size(), {});
    for (auto& v : out.values) v.reserve(2 * buckets);
    out.time.reserve(2 * buckets);
    for (std::size_t b = 0; b < buckets; ++b) {
        const std::size_t i0 = b * n / buckets, i1 = (b + 1) * n / buckets;  // >= 2 rows: n > 2 buckets
        out.time.push_back(time[i0]);
        out.time.push_back(time[i1 - 1]);
        for (std::size_t s = 0; s < values.size(); ++s) {
            const std::vector<double>& v = values[s];
            std::size_t lo = i0, hi = i0;
            for (std::size_t i = i0 + 1; i < i1; ++i) {
                if (v[i] < v[lo]) lo = i;
                if (v[i] > v[hi]) hi = i;
            }
            out.values[s].push_back(v[lo <= hi ? lo : hi]);
            out.values[s].push_back(v[lo <= hi ? hi : lo]);
        }
    }
    return out;
}

}  // namespace hsm
