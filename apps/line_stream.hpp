#pragma once
// Standard output for streams of lines (`--jsonl`): lines are gathered in a buffer and written
// in large chunks, so that a pipe takes hundreds of thousands of plans a second, yet a reader
// still sees each line promptly: the buffer is written when it is full, when a line has waited
// about 100 ms (a background thread sees to that while the search is busy), after every line
// when standard output is a terminal, and when the stream ends, also when an error unwinds it,
// so that partial output comes before the error message.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <ostream>
#include <stop_token>
#include <string>
#include <thread>

namespace aoplan::cli {

class LineStream {
public:
    static constexpr std::size_t chunk_bytes = std::size_t{1} << 20;
    static constexpr std::chrono::milliseconds max_delay{100};

    // `out`: standard output (whether it is a terminal is asked of file descriptor 1).
    explicit LineStream(std::ostream& out);
    ~LineStream();
    LineStream(const LineStream&) = delete;
    LineStream& operator=(const LineStream&) = delete;

    // Appends one or more whole lines: `write(buffer)` appends them to the buffer. If it throws,
    // what it appended is taken back.
    template <class Write>
    void add(Write&& write) {
        std::lock_guard lock(mutex_);
        const std::size_t before = buffer_.size();
        try {
            write(buffer_);
        } catch (...) {
            buffer_.resize(before);
            throw;
        }
        if (every_line_ || buffer_.size() >= chunk_bytes) write_out();
    }

    // Writes what is buffered now.
    void flush();

    // False once a write failed (a full disk, a reader that is gone): what follows is lost.
    // Asked before every line, so it reads an atomic flag instead of taking the lock.
    [[nodiscard]] bool good() const { return !failed_.load(std::memory_order_relaxed); }

private:
    void write_out();  // with mutex_ held
    void flush_periodically(const std::stop_token& stop);

    std::ostream& out_;
    bool every_line_;
    std::mutex mutex_;
    std::condition_variable_any wake_;
    std::string buffer_;
    std::atomic<bool> failed_ = false;  // written with mutex_ held
    std::jthread flusher_;  // last: started when the rest is ready
};

}  // namespace aoplan::cli
