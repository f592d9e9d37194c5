// A load client of `aoplan serve` for bench/service_bench.py: CLIENTS threads, each with one
// kept-alive connection, start REPAIRS repairs each, meet, then send `done` events (the first
// task of each answer's "next"), walking their repairs in turn until every one is complete, one
// request at a time each, as the Python clients of the bench do. Written in C++ so that the
// clients' own cost (parsing each answer, sending the next event) is small beside the server's
// on a machine of few cores; the bench reports both.
//
//     service_load PORT MODEL_FILE CLIENTS REPAIRS
//
// Prints "started" when every repair is started, then one JSON line: {"events", "seconds",
// "client_cpu_seconds", "errors"} of the events' phase.

#include <time.h>

#include <atomic>
#include <barrier>
#include <chrono>
#include <cstdio>
#include <deque>
#include <fstream>
#include <iostream>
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

template <typename Start, typename Finish>
void run_client(int port, const std::string& model, int repairs, Start& start, Finish& finish, Totals& totals) {
    httplib::Client client("127.0.0.1", port);
    client.set_keep_alive(true);
    client.set_tcp_nodelay(true);
    client.set_read_timeout(60, 0);
    const json added = post(client, "/v1/models", model, totals);
    const char* parts[] = {"p30", "p0", "p5", "p39", "p10"};
    std::deque<json> live;
    for (int k = 0; k < repairs && !added.is_null(); ++k) {
        json r = post(client, "/v1/repairs", json{{"model", added["id"]}, {"faulty", {parts[k % 5]}}}.dump(), totals);
        if (!r.is_null()) live.push_back(std::move(r));
    }
    start.arrive_and_wait();
    while (!live.empty()) {
        json r = std::move(live.back());
        live.pop_back();
        if (r["complete"].get<bool>() || r["next"].empty()) continue;
        json next = post(client, "/v1/repairs/" + r["id"].get<std::string>() + "/events", json{{"done", r["next"][0]}}.dump(), totals);
        if (next.is_null()) continue;
        ++totals.events;
        live.push_front(std::move(next));
    }
    finish.arrive_and_wait();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 5) {
        std::cerr << "usage: service_load PORT MODEL_FILE CLIENTS REPAIRS\n";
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
