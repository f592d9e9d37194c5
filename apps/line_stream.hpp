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
        const Hold hold(*this);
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
    // Asked before every line, so it reads an atomic flag instead of taking the buffer.
    [[nodiscard]] bool good() const { return !failed_.load(std::memory_order_relaxed); }

private:
    // The buffer is held by one thread at a time: the one that adds lines, or now and then the
    // background thread. Taken with one atomic exchange and given back with a plain store by
    // the thread that adds lines (a mutex, locked and unlocked for every line, was 7% of a
    // stream of short plans); the background thread only takes it when it is free, and wakes
    // the other thread if that one waited meanwhile.
    class Hold {
    public:
        explicit Hold(LineStream& s) : s_(s) {
            while (s_.busy_.exchange(true, std::memory_order_acquire)) s_.busy_.wait(true, std::memory_order_relaxed);
        }
        ~Hold() { s_.busy_.store(false, std::memory_order_release); }
        Hold(const Hold&) = delete;
        Hold& operator=(const Hold&) = delete;

    private:
        LineStream& s_;
    };
    void write_out();  // with the buffer held
    void flush_periodically(const std::stop_token& stop);

    std::ostream& out_;
    bool every_line_;
    std::atomic<bool> busy_ = false;  // the buffer is held
    std::mutex mutex_;                // for the background thread's timed waits alone
    std::condition_variable_any wake_;
    std::string buffer_;
    std::atomic<bool> failed_ = false;  // written with the buffer held
    std::jthread flusher_;  // last: started when the rest is ready
};

}  // namespace aoplan::cli
