#pragma once
// The service's durable state (DESIGN §13): models, repairs and every event, in one SQLite file
// (WAL, synchronous=FULL: a commit is on disk when it returns), every write committed before the
// answer is sent. Reading it back gives everything acknowledged, in order.
//
// Writes that arrive while a commit is on its way to the disk are committed together, in one
// transaction, by the next commit (group commit): each is still on disk before its caller
// returns, and each is whole or absent, but concurrent clients share one fsync instead of
// queueing for one each (docs/DECISIONS.md, "The service's journal"). A commit that follows a
// batch of k writes waits, for at most half the time the last commit took, until k are queued
// again: clients that were answered together then meet in one commit again, instead of half of
// them arriving just after the next commit has started.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

struct sqlite3;

namespace aoplan::service {

struct StoredRepair {
    std::string id;
    std::string model;
    std::string setup;                // JSON text
    std::vector<std::string> events;  // JSON texts, in order
};

class Store {
public:
    // Opens or creates DIR/aoplan-serve.sqlite; InputError naming the file when it is damaged,
    // not ours, or in use by another server.
    explicit Store(const std::string& dir);
    ~Store();
    Store(const Store&) = delete;
    Store& operator=(const Store&) = delete;

    [[nodiscard]] const std::string& path() const { return path_; }

    void add_model(const std::string& id, const std::string& text);
    void add_repair(const std::string& id, std::int64_t seq, const std::string& model, const std::string& setup);
    // The event numbered n (1, 2, ...) of the repair.
    void add_event(const std::string& repair, std::int64_t n, const std::string& event);
    void remove_repair(const std::string& id);
    void remove_model(const std::string& id);

    [[nodiscard]] std::vector<std::pair<std::string, std::string>> models() const;
    [[nodiscard]] std::vector<StoredRepair> repairs() const;  // in the order they were made
    [[nodiscard]] std::int64_t last_repair_seq() const;

    // Writes and commits so far (GET /v1/health): how many writes a commit carries.
    struct Counts {
        std::uint64_t writes = 0;
        std::uint64_t commits = 0;
    };
    [[nodiscard]] Counts counts();

private:
    struct PendingWrite;
    struct Statements;
    void exec(const char* sql) const;
    void commit(const std::vector<PendingWrite*>& batch);
    void write(const char* sql, const std::vector<std::string>& texts, const std::vector<std::int64_t>& numbers);
    [[noreturn]] void fail(const std::string& what) const;

    std::string path_;
    sqlite3* db_ = nullptr;
    int lock_fd_ = -1;
    mutable std::mutex mutex_;  // the connection
    std::unique_ptr<Statements> statements_;  // prepared once, under mutex_

    std::mutex queue_mutex_;  // guards queue_ and committing_
    std::condition_variable committed_;
    std::condition_variable queue_grew_;  // told only while a commit waits for its batch
    bool gathering_ = false;
    std::vector<PendingWrite*> queue_;  // writes waiting for the next commit
    bool committing_ = false;          // a caller is committing a batch now
    std::size_t last_batch_ = 0;       // writes in the last commit
    std::chrono::steady_clock::duration last_commit_{};  // how long it took
    std::uint64_t writes_ = 0;
    std::uint64_t commits_ = 0;
};

}  // namespace aoplan::service
