#pragma once
// The threads of the dense counting pass (src/search/dense_counter.cpp). Internal to the
// library.

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace aoplan::detail {

// A fixed team of threads, started when the team is made and kept until it is destroyed: the
// calling thread is thread 0, and run(job) runs job(t) on each thread t and returns when all
// have. The dense pass makes its team first and runs both its sweeps on it: a thread started
// for each sweep began up to 2.7 ms after the sweep under load, the calling thread alone until
// then (docs/PERFORMANCE.md, "Threads"). The depth-first pass (parallel_counter.cpp) runs one
// job and starts its threads for it: so its two threads ran side by side (CPU time at least
// 1.8 times the wall clock) in more counts of random60 than with a team's helper woken for the
// job, which the scheduler may put on the core of the thread that woke it (82, 47 and 61 of 200
// counts against 70, 18 and 56, in turn, under load).
//
// Where a helper cannot be started (no thread to be had), the team has fewer threads: the
// pass gives the same counts on any number. The first exception of a job, on any thread, is
// rethrown by run() once every thread has returned from it.
class ThreadTeam {
public:
    explicit ThreadTeam(std::size_t threads) {
        // Room first: once a helper runs, only the start of another may fail, and is caught (a
        // constructor that threw would leave the helpers started waiting for ever).
        helpers_.reserve(threads > 0 ? threads - 1 : 0);
        for (std::size_t t = 1; t < threads; ++t) {
            try {
                helpers_.emplace_back([this, t] { serve(t); });
            } catch (...) {  // std::system_error, or no memory for its state
                break;
            }
        }
    }
    ThreadTeam(const ThreadTeam&) = delete;
    ThreadTeam& operator=(const ThreadTeam&) = delete;
    ~ThreadTeam() {
        {
            const std::lock_guard lock(mutex_);
            ending_ = true;
        }
        wake_.notify_all();
        // The jthreads join here.
    }

    [[nodiscard]] std::size_t threads() const { return helpers_.size() + 1; }

    template <class Job>
    void run(const Job& job) {
        {
            const std::lock_guard lock(mutex_);
            job_ = &job;
            call_ = [](const void* j, std::size_t t) { (*static_cast<const Job*>(j))(t); };
            running_ = helpers_.size();
            error_ = nullptr;
            ++generation_;
        }
        wake_.notify_all();
        try {
            job(0);
        } catch (...) {
            keep(std::current_exception());
        }
        std::unique_lock lock(mutex_);
        done_.wait(lock, [&] { return running_ == 0; });
        job_ = nullptr;
        if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    }

private:
    void serve(std::size_t thread) {
        std::size_t seen = 0;
        std::unique_lock lock(mutex_);
        for (;;) {
            wake_.wait(lock, [&] { return ending_ || generation_ != seen; });
            if (ending_) return;
            seen = generation_;
            const void* job = job_;
            void (*call)(const void*, std::size_t) = call_;
            lock.unlock();
            try {
                call(job, thread);
            } catch (...) {
                keep(std::current_exception());
            }
            lock.lock();
            if (--running_ == 0) done_.notify_one();
        }
    }
    void keep(std::exception_ptr e) {
        const std::lock_guard lock(mutex_);
        if (!error_) error_ = std::move(e);
    }

    std::mutex mutex_;
    std::condition_variable wake_;  // a job, or the end
    std::condition_variable done_;  // every helper has returned from the job
    const void* job_ = nullptr;
    void (*call_)(const void*, std::size_t) = nullptr;
    std::size_t generation_ = 0;  // of the job: one more for each
    std::size_t running_ = 0;     // helpers still in the job
    bool ending_ = false;
    std::exception_ptr error_;  // the job's first
    std::vector<std::jthread> helpers_;  // last: they stop and join before the rest goes
};

}  // namespace aoplan::detail
