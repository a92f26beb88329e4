#pragma once
/// @file ResultsRowWriter: results.csv rows formatted and written on a thread of their own,
/// while the simulation that produces them goes on.

#include "hsm/output/Recorder.h"
#include "hsm/output/Units.h"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <ostream>
#include <thread>
#include <vector>

namespace hsm {

/// Writes the rows of a run to `out` as the run records them. push() copies a row and returns;
/// a worker thread formats it (formatResultsRow: the bytes of writeResultsRow) and writes it.
/// Number formatting and file writes were a fifth of an HCSM run's wall time on one thread
/// (docs/performance.md); on a second core they overlap with the integration.
///
/// The worker is woken for every kBatch rows, or for the rows pushed when `flushEvery` of wall time
/// has passed since it was last woken, and it flushes `out` whenever `flushEvery` has passed since
/// its last flush, so a run that crashes leaves nearly all of its rows in the file. finish() writes every row
/// pushed, flushes and joins the worker; until it returns, only the worker touches `out`, so the
/// caller checks `out`'s state after it. `out` must not have exceptions enabled (a write error
/// is left in its state, as with a direct write). The destructor calls finish().
class ResultsRowWriter {
public:
    ResultsRowWriter(std::ostream& out, std::vector<Quantity> quantities, OutputUnits units,
                     std::chrono::milliseconds flushEvery = std::chrono::milliseconds(200));
    ~ResultsRowWriter();
    ResultsRowWriter(const ResultsRowWriter&) = delete;
    ResultsRowWriter& operator=(const ResultsRowWriter&) = delete;

    /// Queues the row (time in s, one SI value per quantity) for writing. Throws
    /// std::logic_error after finish().
    void push(double time, const std::vector<double>& values);
    /// Writes what is queued, flushes `out` and stops the worker. Idempotent.
    void finish();

    static constexpr std::size_t kBatch = 16;

private:
    struct Row {
        double time = 0;
        std::vector<double> values;
    };
    void work();

    std::ostream& out_;
    const std::vector<Quantity> quantities_;
    const OutputUnits units_;
    const std::chrono::milliseconds flushEvery_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::vector<Row> queued_;  // pushed, not yet taken by the worker
    std::vector<Row> spare_;   // rows the worker has written, for push() to reuse
    bool closing_ = false;
    std::chrono::steady_clock::time_point lastWake_;  // push() last woke the worker
    std::thread worker_;
};

}  // namespace hsm
