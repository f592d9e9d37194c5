#pragma once
// The service's requests, without HTTP (DESIGN §13, docs/SERVICE.md): models and repairs kept in
// memory (each repair a warm aoplan::RepairSession), stored durably before each answer when a
// Store is given. Every request is answered with a status and a JSON body; bad requests get 4xx
// and the messages the CLI gives. Repairs are independent: events of one repair are applied one
// at a time and in order, those of different repairs in parallel.

#include <atomic>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <shared_mutex>
#include <string>

#include "aoplan/model/model.hpp"
#include "aoplan/repair/repair_session.hpp"
#include "store.hpp"

namespace aoplan::service {

struct Reply {
    int status = 200;
    std::string body;  // JSON
};

class Service {
public:
    // With a store, loads every model and repair it holds (InputError naming the file when it
    // cannot be read back).
    Service(std::unique_ptr<Store> store, ReplanLimits limits);
    ~Service();

    Reply add_model(const std::string& body);
    Reply get_model(const std::string& id) const;
    // Refused (409) while a repair uses the model.
    Reply remove_model(const std::string& id);
    Reply add_repair(const std::string& body);
    Reply get_repair(const std::string& id) const;
    Reply list_repairs() const;
    Reply add_event(const std::string& id, const std::string& body);
    Reply remove_repair(const std::string& id);
    Reply health() const;

    [[nodiscard]] std::size_t repair_count() const;

private:
    struct StoredModel;
    struct Repair;

    [[nodiscard]] std::shared_ptr<Repair> find_repair(const std::string& id) const;
    // The repair as it stands (to_json(session) with its and its model's ids), under its mutex.
    [[nodiscard]] static std::string answer(Repair& r);
    [[nodiscard]] static std::optional<Reply> unavailable(const Repair& r);

    std::unique_ptr<Store> store_;
    // Threads that store events while they are applied (add_event): gone before store_.
    class Writers;
    std::unique_ptr<Writers> writers_;
    ReplanLimits limits_;
    mutable std::shared_mutex mutex_;  // the maps; each repair has its own
    // Held shared while a repair is made, so that its model cannot go meanwhile; whole while a
    // model is removed.
    std::shared_mutex model_use_;
    std::map<std::string, std::shared_ptr<const StoredModel>> models_;
    std::map<std::string, std::shared_ptr<Repair>> repairs_;
    std::int64_t last_seq_ = 0;
};

// {"error": message, "status": code}
[[nodiscard]] Reply error_reply(int status, const std::string& message);

}  // namespace aoplan::service
