#include "hsm/output/ResultsRowWriter.h"

#include "hsm/output/CsvWriter.h"

#include <stdexcept>
#include <utility>

namespace hsm {

ResultsRowWriter::ResultsRowWriter(std::ostream& out, std::vector<Quantity> quantities, OutputUnits units,
                                   std::chrono::milliseconds flushEvery)
    : out_(out), quantities_(std::move(quantities)), units_(units), flushEvery_(flushEvery),
      lastWake_(std::chrono::steady_clock::now())
{
    worker_ = std::thread([this] { work(); });
}

ResultsRowWriter::~ResultsRowWriter() { finish(); }

void ResultsRowWriter::push(double time, const std::vector<double>& values)
{
    std::lock_guard<std::mutex> lock(mutex_);
    if (closing_) throw std::logic_error("ResultsRowWriter::push() after finish(): the row would not be written");
    Row row;
    if (!spare_.empty()) {  // reuse a written row's storage: no allocation per row
        row = std::move(spare_.back());
        spare_.pop_back();
    }
    row.time = time;
    row.values.assign(values.begin(), values.end());
    queued_.push_back(std::move(row));
    // Woken for a batch, not for each row: a wake-up is a system call on this thread (2.5 % of an
    // HCSM run with a row every 0.5 ms), and the worker formats a batch as fast as a row. A slow
    // run's rows still reach the file within flushEvery.
    const auto now = std::chrono::steady_clock::now();
    if (queued_.size() >= kBatch || now - lastWake_ >= flushEvery_) {
        lastWake_ = now;
        wake_.notify_one();
    }
}

void ResultsRowWriter::finish()
{
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (closing_ && !worker_.joinable()) return;
        closing_ = true;
        wake_.notify_one();
    }
    if (worker_.joinable()) worker_.join();
}

void ResultsRowWriter::work()
{
    std::vector<Row> batch;
    std::vector<char> text;
    auto lastFlush = std::chrono::steady_clock::now();
    for (;;) {
        bool last;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [this] { return closing_ || !queued_.empty(); });
            for (Row& r : batch) spare_.push_back(std::move(r));
            batch.clear();
            batch.swap(queued_);
            last = closing_;
        }
        for (const Row& r : batch) {
            const std::size_t n = formatResultsRow(text, r.time, r.values, quantities_, units_);
            out_.write(text.data(), static_cast<std::streamsize>(n));
        }
        const auto now = std::chrono::steady_clock::now();
        if (last || now - lastFlush > flushEvery_) {
            out_.flush();
            lastFlush = now;
        }
        if (last) return;  // push() refuses rows once closing_ is set, so none is left behind
    }
}

}  // namespace hsm
