// A load client of `aoplan serve` for bench/service_bench.py: CLIENTS threads, each with one
// kept-alive connection, start REPAIRS repairs each, meet, then send `done` events (the first
// task of each answer's "next"), walking their repairs in turn until every one is complete, one
// request at a time each, as the Python clients of the bench do. Written in C++ so that the
// clients' own cost (parsing each answer, sending the next event) is small beside the server's
// on a machine of few cores; the bench reports both.
//
// Each answer is checked as a controller would: status 200, then the whole text parsed as JSON
// (nlohmann's SAX parser: a syntax error anywhere is an error), keeping what the next event
// needs (the repair's id, "complete", the first task of "next", which is sent back as it is)
// rather than a JSON tree of the whole answer (the plan and the state, 13 KB on sparse40).
//
//     service_load PORT MODEL_FILE CLIENTS REPAIRS
//
// Prints "started" when every repair is started, then one JSON line: {"events", "seconds",
// "client_cpu_seconds", "errors"} of the events' phase.
//
//     service_load PORT MODEL_FILE latency RUNS
//
// The latency of bench/service_bench.py's seizure from C++, one connection: RUNS times, a
// repair of p30 started, its first next task done, the attachment its plan's first releasing
// disassembly task releases seized (only this request timed, its answer read as above), the
// repair removed. Prints one JSON line: {"runs", "seconds" (each seizure's), "errors"}.

#include <time.h>

#include <atomic>
#include <barrier>
#include <chrono>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <httplib.h>
#include <nlohmann/json.hpp>

namespace {

using nlohmann::json;

double process_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

struct Totals {
    std::atomic<long> events{0};
    std::atomic<long> errors{0};
};

// The answer's JSON, or null (counted as an error) when the request failed.
json post(httplib::Client& client, const std::string& path, const std::string& body, Totals& totals) {
    auto res = client.Post(path, body, "application/json");
    if (!res || res->status >= 400) {
        ++totals.errors;
        return nullptr;
    }
    return json::parse(res->body);
}

// What the walk takes from the answer of a repair.
struct Repair {
    std::string id;
    bool complete = false;
    json next_task;  // the first of "next"; null when "next" is empty
};

// A SAX handler (nlohmann::json::sax_parse) that keeps the top-level "id" and "complete" and
// builds a JSON value of the first element of the top-level "next" only.
class RepairReader {
public:
    using string_t = json::string_t;

    explicit RepairReader(Repair& out) : out_(out) {}

    bool null() { return value(nullptr); }
    bool boolean(bool b) {
        if (depth_ == 1 && key_ == "complete") out_.complete = b;
        return value(b);
    }
    bool number_integer(json::number_integer_t n) { return value(n); }
    bool number_unsigned(json::number_unsigned_t n) { return value(n); }
    bool number_float(json::number_float_t x, const string_t&) { return value(x); }
    bool string(string_t& s) {
        if (depth_ == 1 && key_ == "id") out_.id = s;
        return value(s);
    }
    bool binary(json::binary_t&) { return false; }
    bool start_object(std::size_t) { return open(json::object()); }
    bool start_array(std::size_t) { return open(json::array()); }
    bool end_object() { return close(); }
    bool end_array() { return close(); }
    bool key(string_t& k) {
        if (!open_.empty())
            member_ = k;
        else if (depth_ == 1)
            key_ = k;
        return true;
    }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) { return false; }

private:
    // Inside the task being built: added to the innermost open value.
    json* add(json v) {
        json& into = *open_.back();
        if (into.is_object()) return &(into[member_] = std::move(v));
        into.push_back(std::move(v));
        return &into.back();
    }
    template <typename T>
    bool value(T&& v) {
        if (!open_.empty()) add(json(std::forward<T>(v)));
        return true;
    }
    bool open(json empty) {
        if (!open_.empty()) {
            open_.push_back(add(std::move(empty)));
        } else if (depth_ == 2 && key_ == "next" && !took_next_) {
            took_next_ = true;
            out_.next_task = std::move(empty);
            open_.push_back(&out_.next_task);
        }
        ++depth_;
        return true;
    }
    bool close() {
        --depth_;
        if (!open_.empty()) open_.pop_back();
        return true;
    }

    Repair& out_;
    int depth_ = 0;
    std::string key_;     // the top-level key whose value is being read
    std::string member_;  // the key inside the task being built
    bool took_next_ = false;
    std::vector<json*> open_;  // the task being built and its open values, innermost last
};

// The repair of the answer, or nothing (counted as an error) when the request failed or the
// answer is not JSON.
std::optional<Repair> post_repair(httplib::Client& client, const std::string& path, const std::string& body, Totals& totals) {
    auto res = client.Post(path, body, "application/json");
    Repair r;
    RepairReader reader(r);
    if (!res || (res->status != 200 && res->status != 201) || !json::sax_parse(res->body, &reader) || r.id.empty()) {
        ++totals.errors;
        return std::nullopt;
    }
    return r;
}

template <typename Start, typename Finish>
void run_client(int port, const std::string& model, int repairs, Start& start, Finish& finish, Totals& totals) {
    httplib::Client client("127.0.0.1", port);
    client.set_keep_alive(true);
    client.set_tcp_nodelay(true);
    client.set_read_timeout(60, 0);
    const json added = post(client, "/v1/models", model, totals);
    const char* parts[] = {"p30", "p0", "p5", "p39", "p10"};
    std::deque<Repair> live;
    for (int k = 0; k < repairs && !added.is_null(); ++k) {
        auto r = post_repair(client, "/v1/repairs", json{{"model", added["id"]}, {"faulty", {parts[k % 5]}}}.dump(), totals);
        if (r) live.push_back(std::move(*r));
    }
    start.arrive_and_wait();
    while (!live.empty()) {
        Repair r = std::move(live.back());
        live.pop_back();
        if (r.complete || r.next_task.is_null()) continue;
        auto next = post_repair(client, "/v1/repairs/" + r.id + "/events", json{{"done", r.next_task}}.dump(), totals);
        if (!next) continue;
        ++totals.events;
        live.push_front(std::move(*next));
    }
    finish.arrive_and_wait();
}

// The seizure latency (see the top): each seizure's seconds; an error ends the runs.
std::vector<double> seizure_latency(int port, const std::string& model, int runs, Totals& totals) {
    httplib::Client client("127.0.0.1", port);
    client.set_keep_alive(true);
    client.set_tcp_nodelay(true);
    client.set_read_timeout(60, 0);
    std::vector<double> out;
    const json added = post(client, "/v1/models", model, totals);
    for (int k = 0; k < runs && !added.is_null() && totals.errors == 0; ++k) {
        const json started = post(client, "/v1/repairs", json{{"model", added["id"]}, {"faulty", {"p30"}}}.dump(), totals);
        if (started.is_null() || started["next"].empty()) break;
        const std::string events = "/v1/repairs/" + started["id"].get<std::string>() + "/events";
        const json done = post(client, events, json{{"done", started["next"][0]}}.dump(), totals);
        if (done.is_null()) break;
        json bolt;
        for (const json& step : done["plan"]["disassembly"])
            if (step.contains("releases") && !step["releases"].empty()) {
                bolt = step["releases"][0];
                break;
            }
        if (bolt.is_null()) break;
        const std::string body = json{{"seized", {bolt}}}.dump();
        const auto t = std::chrono::steady_clock::now();
        const auto after = post_repair(client, events, body, totals);
        out.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count());
        if (!after) break;
        auto removed = client.Delete("/v1/repairs/" + started["id"].get<std::string>());
        if (!removed || removed->status != 200) ++totals.errors;
    }
    if (static_cast<int>(out.size()) < runs) ++totals.errors;
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 5) {
        std::cerr << "usage: service_load PORT MODEL_FILE CLIENTS REPAIRS | service_load PORT MODEL_FILE latency RUNS\n";
        return 2;
    }
    const int port = std::stoi(argv[1]);
    std::ifstream in(argv[2]);
    if (!in) {
        std::cerr << "error: cannot read " << argv[2] << '\n';
        return 2;
    }
    std::stringstream text;
    text << in.rdbuf();
    const std::string model = text.str();
    if (std::string(argv[3]) == "latency") {
        Totals totals;
        const std::vector<double> seconds = seizure_latency(port, model, std::stoi(argv[4]), totals);
        std::cout << json{{"runs", seconds.size()}, {"seconds", seconds}, {"errors", totals.errors.load()}}.dump() << std::endl;
        return totals.errors.load() == 0 ? 0 : 1;
    }
    const int clients = std::stoi(argv[3]);
    const int repairs = std::stoi(argv[4]);

    Totals totals;
    double cpu0 = 0;
    std::chrono::steady_clock::time_point wall0;
    // The last to arrive starts the clock (every repair started) and, at the end, stops it.
    std::barrier start(clients, [&]() noexcept {
        wall0 = std::chrono::steady_clock::now();
        cpu0 = process_cpu_seconds();
        std::cout << "started" << std::endl;  // the bench reads the server's CPU time here
    });
    double seconds = 0;
    double cpu = 0;
    std::barrier finish(clients, [&]() noexcept {
        seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        cpu = process_cpu_seconds() - cpu0;
    });
    std::vector<std::thread> threads;
    for (int k = 0; k < clients; ++k)
        threads.emplace_back([&] { run_client(port, model, repairs, start, finish, totals); });
    for (std::thread& t : threads) t.join();
    std::cout << json{{"events", totals.events.load()}, {"seconds", seconds}, {"client_cpu_seconds", cpu}, {"errors", totals.errors.load()}}.dump()
              << std::endl;
    return totals.errors.load() == 0 ? 0 : 1;
}
