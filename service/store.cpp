#include "store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <system_error>

#include <fmt/format.h>
#include <sqlite3.h>

#include "aoplan/errors.hpp"

namespace aoplan::service {
namespace {

constexpr const char* format_name = "aoplan-serve";
constexpr const char* format_version = "1";

// A prepared statement, finalised on every path.
class Statement {
public:
    Statement(sqlite3* db, const char* sql) {
        if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) stmt_ = nullptr;
    }
    ~Statement() { sqlite3_finalize(stmt_); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    [[nodiscard]] bool ok() const { return stmt_ != nullptr; }
    sqlite3_stmt* get() const { return stmt_; }
    [[nodiscard]] std::string text(int column) const {
        const unsigned char* t = sqlite3_column_text(stmt_, column);
        return t ? std::string(reinterpret_cast<const char*>(t), static_cast<std::size_t>(sqlite3_column_bytes(stmt_, column)))
                 : std::string();
    }

private:
    sqlite3_stmt* stmt_ = nullptr;
};

}  // namespace

// The statements of the writes, prepared on first use and kept: a batch then binds and steps
// them, without parsing SQL for each write.
struct Store::Statements {
    explicit Statements(sqlite3* db) : db(db) {}
    ~Statements() {
        for (auto& [sql, stmt] : prepared) sqlite3_finalize(stmt);
    }
    Statements(const Statements&) = delete;
    Statements& operator=(const Statements&) = delete;
    // nullptr when SQLite cannot prepare it (the message is the connection's).
    sqlite3_stmt* get(const char* sql) {
        auto it = prepared.find(sql);
        if (it != prepared.end()) return it->second;
        sqlite3_stmt* stmt = nullptr;
        if (sqlite3_prepare_v3(db, sql, -1, SQLITE_PREPARE_PERSISTENT, &stmt, nullptr) != SQLITE_OK) {
            sqlite3_finalize(stmt);
            return nullptr;
        }
        prepared.emplace(sql, stmt);
        return stmt;
    }
    // Steps a statement that returns no row, and resets it: whether it ran, and else SQLite's
    // message (taken before the reset).
    bool run(sqlite3_stmt* stmt, std::string& message) const {
        const bool ran = sqlite3_step(stmt) == SQLITE_DONE;
        if (!ran) message = sqlite3_errmsg(db);
        sqlite3_reset(stmt);
        sqlite3_clear_bindings(stmt);
        return ran;
    }
    sqlite3* db;
    std::map<std::string, sqlite3_stmt*> prepared;
};

void Store::fail(const std::string& what) const {
    throw InputError(path_, "", fmt::format("{} ({})", what, db_ ? sqlite3_errmsg(db_) : "cannot open"));
}

void Store::exec(const char* sql) const {
    char* message = nullptr;
    if (sqlite3_exec(db_, sql, nullptr, nullptr, &message) != SQLITE_OK) {
        const std::string text = message ? message : "unknown error";
        sqlite3_free(message);
        throw InputError(path_, "", fmt::format("the service's state file cannot be used: {} (is it damaged, or not an aoplan-serve file?)", text));
    }
}

Store::Store(const std::string& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw InputError(dir, "", "cannot create the state directory (" + ec.message() + ")");
    if (!std::filesystem::is_directory(dir)) throw InputError(dir, "", "--state-dir must be a directory");
    path_ = (std::filesystem::path(dir) / "aoplan-serve.sqlite").string();
    // One server per directory: two would interleave their writes.
    const std::string lock = (std::filesystem::path(dir) / "aoplan-serve.lock").string();
    lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd_ < 0) throw InputError(lock, "", "cannot open the state directory's lock file");
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
        ::close(lock_fd_);
        throw InputError(dir, "", "another aoplan serve uses this state directory");
    }
    if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE | SQLITE_OPEN_FULLMUTEX, nullptr) != SQLITE_OK) {
        const std::string why = db_ ? sqlite3_errmsg(db_) : "cannot open";
        sqlite3_close(db_);
        ::close(lock_fd_);
        throw InputError(path_, "", "cannot open the service's state file (" + why + ")");
    }
    try {
        // This connection is the file's only user (the lock above): SQLite then takes its locks
        // once, not for every transaction, and keeps the WAL's index in memory, not in a
        // shared -shm file (fewer system calls a commit).
        exec("PRAGMA locking_mode=EXCLUSIVE");
        // Damage shows first here: "file is not a database", "database disk image is malformed".
        {
            Statement check(db_, "PRAGMA quick_check");
            if (!check.ok()) fail("the service's state file cannot be read: it is damaged or not an aoplan-serve file");
            while (true) {
                const int rc = sqlite3_step(check.get());
                if (rc == SQLITE_DONE) break;
                if (rc != SQLITE_ROW) fail("the service's state file cannot be read: it is damaged or not an aoplan-serve file");
                if (check.text(0) != "ok") fail("the service's state file is damaged: " + check.text(0));
            }
        }
        exec("PRAGMA journal_mode=WAL");
        exec("PRAGMA synchronous=FULL");
        exec("PRAGMA foreign_keys=ON");
        bool fresh = true;
        {
            Statement tables(db_, "SELECT count(*) FROM sqlite_master");
            if (!tables.ok() || sqlite3_step(tables.get()) != SQLITE_ROW) fail("the service's state file cannot be read");
            fresh = sqlite3_column_int64(tables.get(), 0) == 0;
        }
        if (fresh) {
            // Events WITHOUT ROWID: one B-tree (not a table and its index), so fewer pages a
            // commit; files made before, with a rowid, are read and written the same way.
            exec("BEGIN IMMEDIATE;"
                 "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);"
                 "CREATE TABLE models(id TEXT PRIMARY KEY, body TEXT NOT NULL);"
                 "CREATE TABLE repairs(id TEXT PRIMARY KEY, seq INTEGER NOT NULL UNIQUE, model TEXT NOT NULL REFERENCES models(id), setup TEXT NOT NULL);"
                 "CREATE TABLE events(repair TEXT NOT NULL REFERENCES repairs(id) ON DELETE CASCADE, n INTEGER NOT NULL, body TEXT NOT NULL, "
                 "PRIMARY KEY(repair, n)) WITHOUT ROWID;");
            exec(fmt::format("INSERT INTO meta VALUES('format','{}'),('version','{}'); COMMIT;", format_name, format_version).c_str());
        }
        Statement meta(db_, "SELECT value FROM meta WHERE key = 'format'");
        if (!meta.ok() || sqlite3_step(meta.get()) != SQLITE_ROW || meta.text(0) != format_name)
            throw InputError(path_, "", "an SQLite file, but not an aoplan-serve state file (no aoplan-serve format mark): move it away or give another --state-dir");
        Statement version(db_, "SELECT value FROM meta WHERE key = 'version'");
        if (!version.ok() || sqlite3_step(version.get()) != SQLITE_ROW || version.text(0) != format_version)
            throw InputError(path_, "", fmt::format("an aoplan-serve state file of another format version (this server reads version {})", format_version));
        // Repair ids are never given twice, even after the newest repair is deleted: the last
        // sequence number is kept apart from the rows.
        exec("CREATE TRIGGER IF NOT EXISTS last_repair_seq AFTER INSERT ON repairs BEGIN "
             "INSERT OR REPLACE INTO meta(key, value) VALUES('last_repair_seq', NEW.seq); END");
        statements_ = std::make_unique<Statements>(db_);
    } catch (...) {
        sqlite3_close(db_);
        ::close(lock_fd_);
        throw;
    }
}

Store::~Store() {
    statements_.reset();  // finalised before the connection closes
    sqlite3_close(db_);
    ::close(lock_fd_);
}

struct Store::PendingWrite {
    const char* sql;
    const std::vector<std::string>& texts;
    const std::vector<std::int64_t>& numbers;
    bool done = false;
    std::string error;  // empty: committed
};

// The caller that finds no commit under way commits everything queued, its own write with it;
// the others wait for the commit that holds theirs. A write is acknowledged (returns) only once
// the transaction holding it has committed, so nothing acknowledged is lost.
void Store::write(const char* sql, const std::vector<std::string>& texts, const std::vector<std::int64_t>& numbers) {
    PendingWrite w{sql, texts, numbers, false, {}};
    std::unique_lock lock(queue_mutex_);
    queue_.push_back(&w);
    // The commit that gathers its batch is woken once, by the write that completes it.
    if (gathering_ && queue_.size() == last_batch_) queue_grew_.notify_one();
    while (!w.done) {
        if (committing_) {
            committed_.wait(lock);
            continue;
        }
        committing_ = true;
        // The writers answered by the last commit are on their way back: wait a little for
        // them (never longer than half a commit, and not at all for a lone writer).
        if (queue_.size() < last_batch_) {
            gathering_ = true;
            queue_grew_.wait_for(lock, last_commit_ / 2, [&] { return queue_.size() >= last_batch_; });
            gathering_ = false;
        }
        std::vector<PendingWrite*> batch;
        batch.swap(queue_);
        last_batch_ = batch.size();
        lock.unlock();
        const auto start = std::chrono::steady_clock::now();
        try {
            commit(batch);
        } catch (const std::exception& e) {  // out of memory, say: the batch fails, the queue goes on
            for (PendingWrite* p : batch) p->error = std::string("cannot write the service's state file (") + e.what() + ")";
        }
        const auto took = std::chrono::steady_clock::now() - start;
        lock.lock();
        for (PendingWrite* p : batch) p->done = true;  // under queue_mutex_, where the writers read it
        last_commit_ = took;
        ++commits_;
        writes_ += batch.size();
        committing_ = false;
        // Told after the lock is let go, so that the writers woken do not wake only to wait for
        // it; this caller's own write was in the batch.
        lock.unlock();
        committed_.notify_all();
        break;
    }
    if (!w.error.empty()) throw InputError(path_, "", w.error);
}

// One transaction for the batch. A statement that fails (a constraint) is undone alone, as
// SQLite undoes a failed statement, and only its caller is told; a failed commit fails them all.
// Sets the writes' errors; write() marks them done.
void Store::commit(const std::vector<PendingWrite*>& batch) {
    std::lock_guard lock(mutex_);
    std::string message;
    const auto error = [&](const char* what) { return fmt::format("{} ({})", what, message.empty() ? sqlite3_errmsg(db_) : message.c_str()); };
    const auto fail_all = [&](const std::string& why) {
        for (PendingWrite* w : batch) w->error = why;
    };
    sqlite3_stmt* begin = statements_->get("BEGIN IMMEDIATE");
    if (!begin || !statements_->run(begin, message)) return fail_all(error("cannot write the service's state file"));
    for (PendingWrite* w : batch) {
        sqlite3_stmt* s = statements_->get(w->sql);
        message.clear();
        if (!s) {
            w->error = error("cannot write the service's state file");
            continue;
        }
        int k = 1;
        // SQLITE_STATIC: the texts outlive the step, and run() resets the statement after it.
        for (const std::string& t : w->texts) sqlite3_bind_text(s, k++, t.data(), static_cast<int>(t.size()), SQLITE_STATIC);
        for (std::int64_t n : w->numbers) sqlite3_bind_int64(s, k++, n);
        if (!statements_->run(s, message)) {
            // A full disk or an I/O error can undo the whole transaction, the batch's earlier
            // writes with it: then every write of the batch failed, and none may run outside it.
            if (sqlite3_get_autocommit(db_)) return fail_all(error("cannot write the service's state file"));
            w->error = error("cannot write the service's state file");
        }
    }
    sqlite3_stmt* commit = statements_->get("COMMIT");
    message.clear();
    if (!commit || !statements_->run(commit, message)) {
        const std::string why = error("cannot commit to the service's state file");
        sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
        return fail_all(why);
    }
}

Store::Counts Store::counts() {
    std::lock_guard lock(queue_mutex_);
    return {writes_, commits_};
}

void Store::add_model(const std::string& id, const std::string& text) {
    write("INSERT OR IGNORE INTO models(id, body) VALUES(?, ?)", {id, text}, {});
}

void Store::add_repair(const std::string& id, std::int64_t seq, const std::string& model, const std::string& setup) {
    write("INSERT INTO repairs(id, model, setup, seq) VALUES(?, ?, ?, ?)", {id, model, setup}, {seq});
}

void Store::add_event(const std::string& repair, std::int64_t n, const std::string& event) {
    write("INSERT INTO events(repair, body, n) VALUES(?, ?, ?)", {repair, event}, {n});
}

void Store::remove_repair(const std::string& id) { write("DELETE FROM repairs WHERE id = ?", {id}, {}); }

void Store::remove_model(const std::string& id) { write("DELETE FROM models WHERE id = ?", {id}, {}); }

std::vector<std::pair<std::string, std::string>> Store::models() const {
    std::lock_guard lock(mutex_);
    std::vector<std::pair<std::string, std::string>> out;
    Statement s(db_, "SELECT id, body FROM models ORDER BY id");
    if (!s.ok()) fail("cannot read the service's state file");
    int rc = 0;
    while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) out.emplace_back(s.text(0), s.text(1));
    if (rc != SQLITE_DONE) fail("cannot read the service's state file");
    return out;
}

std::vector<StoredRepair> Store::repairs() const {
    std::lock_guard lock(mutex_);
    std::vector<StoredRepair> out;
    {
        Statement s(db_, "SELECT id, model, setup FROM repairs ORDER BY seq");
        if (!s.ok()) fail("cannot read the service's state file");
        int rc = 0;
        while ((rc = sqlite3_step(s.get())) == SQLITE_ROW) out.push_back({s.text(0), s.text(1), s.text(2), {}});
        if (rc != SQLITE_DONE) fail("cannot read the service's state file");
    }
    Statement e(db_, "SELECT body, n FROM events WHERE repair = ? ORDER BY n");
    if (!e.ok()) fail("cannot read the service's state file");
    for (StoredRepair& r : out) {
        sqlite3_reset(e.get());
        sqlite3_bind_text(e.get(), 1, r.id.data(), static_cast<int>(r.id.size()), SQLITE_TRANSIENT);
        int rc = 0;
        while ((rc = sqlite3_step(e.get())) == SQLITE_ROW) {
            if (sqlite3_column_int64(e.get(), 1) != static_cast<std::int64_t>(r.events.size()) + 1)
                throw InputError(path_, "", fmt::format("the service's state file is damaged: repair {} misses event {}", r.id, r.events.size() + 1));
            r.events.push_back(e.text(0));
        }
        if (rc != SQLITE_DONE) fail("cannot read the service's state file");
    }
    return out;
}

std::int64_t Store::last_repair_seq() const {
    std::lock_guard lock(mutex_);
    Statement s(db_, "SELECT max(coalesce((SELECT CAST(value AS INTEGER) FROM meta WHERE key = 'last_repair_seq'), 0), "
                     "coalesce((SELECT max(seq) FROM repairs), 0))");
    if (!s.ok() || sqlite3_step(s.get()) != SQLITE_ROW) fail("cannot read the service's state file");
    return sqlite3_column_int64(s.get(), 0);
}

}  // namespace aoplan::service
