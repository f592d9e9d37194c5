#include "line_stream.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace aoplan::cli {

namespace {

// A pipe's buffer is 64 KiB by default: the writer and the reader then take turns every 64 KiB.
// Asks for a buffer of one chunk (Linux; an unprivileged process may have up to
// /proc/sys/fs/pipe-max-size, 1 MiB by default); if refused, the pipe stays as it is.
void widen_pipe(int fd, std::size_t bytes) {
#ifdef F_SETPIPE_SZ
    struct stat s {};
    if (::fstat(fd, &s) == 0 && S_ISFIFO(s.st_mode)) (void)::fcntl(fd, F_SETPIPE_SZ, static_cast<int>(bytes));
#else
    (void)fd;
    (void)bytes;
#endif
}

}  // namespace

LineStream::LineStream(std::ostream& out) : out_(out), every_line_(::isatty(STDOUT_FILENO) != 0) {
    buffer_.reserve(chunk_bytes + (chunk_bytes >> 2));
    widen_pipe(STDOUT_FILENO, chunk_bytes);
    if (!every_line_) flusher_ = std::jthread([this](std::stop_token stop) { flush_periodically(stop); });
}

LineStream::~LineStream() {
    if (flusher_.joinable()) {
        flusher_.request_stop();
        flusher_.join();
    }
    flush();
}

void LineStream::flush() {
    const Hold hold(*this);
    write_out();
}

void LineStream::write_out() {
    if (!buffer_.empty()) out_.write(buffer_.data(), static_cast<std::streamsize>(buffer_.size()));
    out_.flush();
    buffer_.clear();
    if (!out_) failed_.store(true, std::memory_order_relaxed);
}

void LineStream::flush_periodically(const std::stop_token& stop) {
    // While the other thread holds the buffer (it is adding a line, or writing a full buffer),
    // this one tries again a little later instead of waiting for it.
    constexpr std::chrono::milliseconds retry{1};
    std::unique_lock lock(mutex_);
    while (!stop.stop_requested()) {
        wake_.wait_for(lock, stop, max_delay, [] { return false; });
        bool held = false;
        while (!stop.stop_requested() && !(held = !busy_.exchange(true, std::memory_order_acquire)))
            wake_.wait_for(lock, stop, retry, [] { return false; });
        if (!held) break;
        if (!buffer_.empty()) write_out();
        busy_.store(false, std::memory_order_release);
        busy_.notify_one();
    }
}

}  // namespace aoplan::cli
