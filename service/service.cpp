#include "service.hpp"

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aoplan/errors.hpp"
#include "aoplan/io/json_writer.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/io/session_json.hpp"

namespace aoplan::service {
namespace {

using nlohmann::json;

constexpr const char* request_body = "request body";

// The same text gives the same id, so a client that posts its model again (after a restart of
// its own) finds it: FNV-1a, 64 bits.
std::string model_id(const std::string& text) {
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return fmt::format("m-{:016x}", h);
}

Reply json_reply(int status, const json& doc) { return {status, doc.dump()}; }

}  // namespace

// Threads kept for the events stored while they are applied, each taking one job at a time, as
// many as are asked for at once. Not a thread made for each: on a loaded machine a new thread
// waits behind the busy processes for its first turn (milliseconds), where one woken from sleep
// runs at once.
class Service::Writers {
public:
    Writers() = default;
    Writers(const Writers&) = delete;
    Writers& operator=(const Writers&) = delete;
    ~Writers() {
        {
            std::lock_guard lock(mutex_);
            stopping_ = true;
        }
        wake_.notify_all();
        for (std::thread& t : threads_) t.join();
    }

    std::future<std::string> run(std::function<std::string()> job) {
        std::packaged_task<std::string()> task(std::move(job));
        std::future<std::string> done = task.get_future();
        std::lock_guard lock(mutex_);
        // Every job has a thread: one of those asleep, or a new one, started before the job is
        // queued: if no thread can be had, run() throws with nothing queued, so that no job
        // outlives the request whose data it refers to.
        if (jobs_.size() + 1 > asleep_) threads_.emplace_back([this] { work(); });
        jobs_.push_back(std::move(task));
        wake_.notify_one();
        return done;
    }

private:
    void work() {
        std::unique_lock lock(mutex_);
        for (;;) {
            ++asleep_;
            wake_.wait(lock, [&] { return !jobs_.empty() || stopping_; });
            --asleep_;
            if (jobs_.empty()) return;  // stopping
            std::packaged_task<std::string()> task = std::move(jobs_.front());
            jobs_.pop_front();
            lock.unlock();
            task();
            lock.lock();
        }
    }

    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<std::packaged_task<std::string()>> jobs_;
    std::vector<std::thread> threads_;
    std::size_t asleep_ = 0;  // threads waiting for a job
    bool stopping_ = false;
};

Reply error_reply(int status, const std::string& message) { return json_reply(status, {{"error", message}, {"status", status}}); }

struct Service::StoredModel {
    std::string id;
    std::string text;
    std::shared_ptr<const aoplan::Model> model;
    std::unique_ptr<const JsonlWriter> writer;  // of *model: its ids escaped once
};

struct Service::Repair {
    std::string id;
    std::shared_ptr<const StoredModel> model;
    std::mutex mutex;  // one event at a time, in order
    std::unique_ptr<RepairSession> session;
    std::unique_ptr<RepairAnswerWriter> answer;  // of session, under mutex
    bool unstored = false;  // an event was applied but could not be stored, or stored and not applied
    bool removed = false;   // deleted while a request held it: answer as for an unknown id
};

Service::Service(std::unique_ptr<Store> store, ReplanLimits limits)
    : store_(std::move(store)), writers_(std::make_unique<Writers>()), limits_(limits) {
    if (!store_) return;
    const std::string file = store_->path();
    for (auto& [id, text] : store_->models()) {
        auto m = std::make_shared<StoredModel>();
        m->id = id;
        m->model = std::make_shared<const aoplan::Model>(parse_model(text, fmt::format("{} (model {})", file, id)));
        m->writer = std::make_unique<const JsonlWriter>(*m->model);
        m->text = std::move(text);
        models_[id] = std::move(m);
    }
    for (StoredRepair& stored : store_->repairs()) {
        const std::string where = fmt::format("{} (repair {})", file, stored.id);
        auto it = models_.find(stored.model);
        if (it == models_.end()) throw InputError(where, "", fmt::format("the repair's model {} is missing: the file is damaged", stored.model));
        auto r = std::make_shared<Repair>();
        r->id = stored.id;
        r->model = it->second;
        const aoplan::Model& model = *r->model->model;
        // Replayed without the time limit: a replan cut short by it now would refuse a stored
        // event or pick another plan than the answer gave. Ctrl-C still stops the start; the memory
        // limit holds.
        ReplanLimits replay = limits_;
        replay.time_limit = 0;
        r->session = std::make_unique<RepairSession>(r->model->model, parse_setup(parse_request(stored.setup, where), where, model), replay);
        for (std::size_t k = 0; k < stored.events.size(); ++k) {
            const std::string at = fmt::format("{} (repair {}, event {})", file, stored.id, k + 1);
            r->session->apply(parse_event(parse_request(stored.events[k], at), at, model));
        }
        r->session->set_limits(limits_);
        r->answer = std::make_unique<RepairAnswerWriter>(*r->model->writer);
        repairs_[stored.id] = std::move(r);
    }
    last_seq_ = store_->last_repair_seq();
}

Service::~Service() = default;

std::size_t Service::repair_count() const {
    std::shared_lock lock(mutex_);
    return repairs_.size();
}

Reply Service::health() const {
    std::shared_lock lock(mutex_);
    json doc = {{"status", "ok"}, {"models", models_.size()}, {"repairs", repairs_.size()}, {"durable", store_ != nullptr}};
    if (store_) {
        const Store::Counts counts = store_->counts();
        doc["journal"] = {{"writes", counts.writes}, {"commits", counts.commits}};
    }
    return json_reply(200, doc);
}

Reply Service::add_model(const std::string& body) {
    aoplan::Model model;
    try {
        model = parse_model(body, request_body);
    } catch (const InputError& e) {
        return error_reply(400, e.what());
    }
    const std::string id = model_id(body);
    {
        std::shared_lock lock(mutex_);
        if (auto it = models_.find(id); it != models_.end()) {
            if (it->second->text != body) return error_reply(409, "another model has the same id " + id + ": post it with a change of spacing");
            return json_reply(200, {{"id", id}, {"parts", it->second->model->part_ids()}});
        }
    }
    auto m = std::make_shared<StoredModel>();
    m->id = id;
    m->text = body;
    m->model = std::make_shared<const aoplan::Model>(std::move(model));
    m->writer = std::make_unique<const JsonlWriter>(*m->model);
    try {
        if (store_) store_->add_model(id, body);
    } catch (const InputError& e) {
        return error_reply(503, std::string("the model was not stored: ") + e.what());
    }
    std::unique_lock lock(mutex_);
    models_.emplace(id, m);
    return json_reply(201, {{"id", id}, {"parts", m->model->part_ids()}});
}

Reply Service::get_model(const std::string& id) const {
    std::shared_lock lock(mutex_);
    auto it = models_.find(id);
    if (it == models_.end()) return error_reply(404, fmt::format("unknown model \"{}\"", id));
    return {200, fmt::format("{{\"id\":{},\"model\":{}}}", json(id).dump(), it->second->text)};
}

Reply Service::remove_model(const std::string& id) {
    std::unique_lock no_repair_made(model_use_);
    {
        std::shared_lock lock(mutex_);
        if (models_.find(id) == models_.end()) return error_reply(404, fmt::format("unknown model \"{}\"", id));
        for (const auto& [rid, r] : repairs_)
            if (r->model->id == id)
                return error_reply(409, fmt::format("model {} is in use by repair {}: delete its repairs first (DELETE /v1/repairs/{})", id, rid, rid));
    }
    try {
        if (store_) store_->remove_model(id);
    } catch (const InputError& e) {
        return error_reply(503, std::string("the model was not removed: ") + e.what());
    }
    std::unique_lock lock(mutex_);
    models_.erase(id);
    return json_reply(200, {{"id", id}, {"removed", true}});
}

std::string Service::answer(Repair& r) { return r.answer->write(*r.session, r.id, r.model->id); }

Reply Service::add_repair(const std::string& body) {
    json doc;
    try {
        doc = parse_request(body, request_body);
    } catch (const InputError& e) {
        return error_reply(400, e.what());
    }
    if (!doc.is_object() || !doc.contains("model") || !doc["model"].is_string())
        return error_reply(400, "request body: /model: expected the id of a model (POST /v1/models gives it)");
    std::shared_lock model_kept(model_use_);
    std::shared_ptr<const StoredModel> model;
    {
        std::shared_lock lock(mutex_);
        auto it = models_.find(doc["model"].get<std::string>());
        if (it == models_.end()) return error_reply(404, fmt::format("request body: /model: unknown model \"{}\"", doc["model"].get<std::string>()));
        model = it->second;
    }
    auto r = std::make_shared<Repair>();
    r->model = model;
    std::string setup_text;
    try {
        RepairSetup setup = parse_setup(doc, request_body, *model->model);
        setup_text = to_json(*model->model, setup).dump();
        r->session = std::make_unique<RepairSession>(model->model, std::move(setup), limits_);
        r->answer = std::make_unique<RepairAnswerWriter>(*model->writer);
    } catch (const InputError& e) {
        return error_reply(400, e.what());
    }
    std::int64_t seq = 0;
    {
        std::unique_lock lock(mutex_);
        seq = ++last_seq_;
    }
    r->id = fmt::format("r-{}", seq);
    // Stored outside the maps' lock, so that other clients' requests do not wait for this
    // fsync: the repair is unknown to them until it is stored (a number lost to a failed
    // store is never given again; the file keeps the repairs in the order of their numbers).
    try {
        if (store_) store_->add_repair(r->id, seq, model->id, setup_text);
    } catch (const InputError& e) {
        return error_reply(503, std::string("the repair was not stored: ") + e.what());
    }
    {
        std::unique_lock lock(mutex_);
        repairs_.emplace(r->id, r);
    }
    std::lock_guard lock(r->mutex);
    return {201, answer(*r)};
}

std::shared_ptr<Service::Repair> Service::find_repair(const std::string& id) const {
    std::shared_lock lock(mutex_);
    auto it = repairs_.find(id);
    return it == repairs_.end() ? nullptr : it->second;
}

// A repair deleted while the request waited for it is unknown; one whose last event was applied
// but not stored (or stored but not applied) answers nothing more until a restart gives what was
// stored.
std::optional<Reply> Service::unavailable(const Repair& r) {
    if (r.removed) return error_reply(404, fmt::format("unknown repair \"{}\"", r.id));
    if (r.unstored)
        return error_reply(503, fmt::format("repair {}: an event could not be stored; restart the server to resume from what was stored", r.id));
    return std::nullopt;
}

Reply Service::get_repair(const std::string& id) const {
    auto r = find_repair(id);
    if (!r) return error_reply(404, fmt::format("unknown repair \"{}\"", id));
    std::lock_guard lock(r->mutex);
    if (auto refusal = unavailable(*r)) return *refusal;
    return {200, answer(*r)};
}

Reply Service::list_repairs() const {
    std::vector<std::shared_ptr<Repair>> all;
    {
        std::shared_lock lock(mutex_);
        for (const auto& [id, r] : repairs_) all.push_back(r);
    }
    json list = json::array();
    for (const auto& r : all) {
        std::lock_guard lock(r->mutex);
        list.push_back({{"id", r->id}, {"model", r->model->id}, {"events", r->session->events()},
                        {"part", faulty_json(r->session->model(), r->session->state().faulty)}});
    }
    return json_reply(200, {{"repairs", list}});
}

Reply Service::add_event(const std::string& id, const std::string& body) {
    auto r = find_repair(id);
    if (!r) return error_reply(404, fmt::format("unknown repair \"{}\"", id));
    std::lock_guard lock(r->mutex);
    if (auto refusal = unavailable(*r)) return *refusal;
    const aoplan::Model& model = r->session->model();
    RepairEvent event;
    try {
        event = parse_event(parse_request(body, request_body), request_body, model);
    } catch (const InputError& e) {
        return error_reply(400, e.what());
    }
    const auto n = static_cast<std::int64_t>(r->session->events() + 1);
    const auto store = [&] {
        try {
            store_->add_event(id, n, to_json(model, event).dump());
            return std::string();
        } catch (const InputError& e) {
            return std::string("the event was not stored: ") + e.what();
        }
    };
    // An event that replans is stored while it is applied, on another thread (Writers): the
    // commit's fsync and the replan take about as long (a tenth to a few milliseconds each), and
    // handing the write over tens of microseconds, which an event that keeps its plan
    // (microseconds) does not repay: that one is applied, then stored, as without a journal.
    // The event is checked before it is handed over, so that applying it cannot refuse it;
    // either way the answer waits for both, under the repair's lock, so that the repair's
    // events stay in order.
    std::string not_stored;
    if (!store_ || r->session->keeps_plan(event)) {
        try {
            r->session->apply(event);
        } catch (const InputError& e) {
            return error_reply(409, e.what());
        }
        if (store_) not_stored = store();
    } else {
        try {
            r->session->check_event(event);
        } catch (const InputError& e) {
            return error_reply(409, e.what());
        }
        std::future<std::string> stored = writers_->run(store);
        try {
            r->session->apply(event);
        } catch (...) {
            // Stored (most likely) and not applied: like an event applied and not stored, the
            // repair answers nothing more until a restart gives what was stored.
            stored.wait();
            r->unstored = true;
            throw;
        }
        try {
            not_stored = stored.get();
        } catch (...) {
            r->unstored = true;  // applied, and whether stored is not known
            throw;
        }
    }
    if (!not_stored.empty()) {
        r->unstored = true;
        return error_reply(503, not_stored);
    }
    return {200, answer(*r)};
}

Reply Service::remove_repair(const std::string& id) {
    auto r = find_repair(id);
    if (!r) return error_reply(404, fmt::format("unknown repair \"{}\"", id));
    std::lock_guard repair_lock(r->mutex);
    if (r->removed) return error_reply(404, fmt::format("unknown repair \"{}\"", id));
    try {
        if (store_) store_->remove_repair(id);  // under the repair's lock only, as events are
    } catch (const InputError& e) {
        return error_reply(503, std::string("the repair was not removed: ") + e.what());
    }
    {
        std::unique_lock lock(mutex_);
        repairs_.erase(id);
    }
    r->removed = true;  // requests that found it before the erase wait on its mutex
    return json_reply(200, {{"id", id}, {"removed", true}});
}

}  // namespace aoplan::service
