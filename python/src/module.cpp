// aoplan._aoplan: the library behind the Python module (python/aoplan/__init__.py, which takes
// the arguments apart and turns the documents into Python objects). Every function answers with
// the JSON text of the document that `aoplan COMMAND --json` prints (io/documents.hpp), so the
// two front ends cannot drift apart.
//
// Long work runs on a thread of its own while the calling thread, holding the GIL only briefly,
// checks for signals every 50 ms: Python runs its signal handlers on the main thread alone, so
// Ctrl-C raises KeyboardInterrupt there, and the library, which polls the call's interruption
// flag (TerminationCondition), stops soon after.

#include <atomic>
#include <chrono>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "aoplan/aoplan.hpp"

namespace py = pybind11;
using namespace aoplan;

namespace {

// Where an input comes from: a file (or "-"), or its text, with the name messages give it.
struct Source {
    std::string value;
    bool is_path = true;
    std::string name;
};

Source to_source(const py::tuple& t) {
    return {t[0].cast<std::string>(), t[1].cast<bool>(), t[2].cast<std::string>()};
}

Model model_from(const Source& s) { return s.is_path ? load_model(s.value) : parse_model(s.value, s.name); }
Resources resources_from(const Source& s) { return s.is_path ? load_resources(s.value) : parse_resources(s.value, s.name); }
RepairState state_from(const Source& s, const Model& m) { return s.is_path ? load_state(s.value, m) : parse_state(s.value, s.name, m); }

// Arguments are checked as the command line checks its options; a Python caller gets the
// same InputError, naming the argument.
constexpr const char* arguments = "arguments";

Mode mode_named(const std::string& name) {
    if (name == "assembly") return Mode::assembly;
    if (name == "disassembly") return Mode::disassembly;
    throw InputError(arguments, "mode", "expected \"assembly\" or \"disassembly\", found \"" + name + "\"");
}

Criterion criterion_named(const std::string& name) {
    if (auto c = parse_criterion(name)) return *c;
    throw InputError(arguments, "criterion", "expected \"tasks\", \"time\", \"makespan\" or \"changes\", found \"" + name + "\"");
}

struct Limits {
    std::string generator = "fast";
    std::size_t max_nodes = 0;
    double time_limit = 0;
    double max_memory_mb = 0;
    std::size_t threads = 0;

    [[nodiscard]] GraphSettings settings(const std::atomic<bool>* interrupted) const {
        auto g = parse_split_generator(generator);
        if (!g) throw InputError(arguments, "generator", "expected \"fast\", \"connected\" or \"naive\", found \"" + generator + "\"");
        if (!(time_limit >= 0) || !(max_memory_mb >= 0) || time_limit > 1e9 || max_memory_mb > 1e12)
            throw InputError(arguments, time_limit >= 0 && time_limit <= 1e9 ? "max_memory" : "time_limit",
                             "expected a finite number, 0 or more");
        if (threads > 256) throw InputError(arguments, "threads", "expected a whole number from 0 (every core) to 256");
        return graph_settings(*g, max_nodes, time_limit, max_memory_mb, threads, interrupted);
    }
    [[nodiscard]] Deadline deadline() const {
        return time_limit > 0 ? Deadline(std::chrono::duration<double>(time_limit)) : Deadline();
    }
};

Limits limits_from(const py::dict& d) {
    Limits l;
    if (d.contains("generator")) l.generator = d["generator"].cast<std::string>();
    if (d.contains("max_nodes")) l.max_nodes = d["max_nodes"].cast<std::size_t>();
    if (d.contains("time_limit")) l.time_limit = d["time_limit"].cast<double>();
    if (d.contains("max_memory")) l.max_memory_mb = d["max_memory"].cast<double>();
    if (d.contains("threads")) l.threads = d["threads"].cast<std::size_t>();
    return l;
}

// A call's own interruption flag, which the graph settings point at: shared by the call and
// what it loads, so that it lives as long as both.
using Flag = std::shared_ptr<std::atomic<bool>>;
Flag new_flag() { return std::make_shared<std::atomic<bool>>(false); }

// The model and what is compiled from it, with the resources in force.
struct Loaded {
    Loaded(Model m, std::optional<Resources> resources, const Limits& limits, Flag flag)
        : interrupted(std::move(flag)), model(std::move(m)), feasibility(model, std::move(resources)), limits(limits) {
        feasibility.set_graph_settings(limits.settings(interrupted.get()));
    }
    Flag interrupted;
    Model model;
    Feasibility feasibility;
    Limits limits;
};

std::unique_ptr<Loaded> load(const Source& model, const std::optional<Source>& resources, const Limits& limits, Flag flag) {
    Model m = model_from(model);
    std::optional<Resources> in_force = resources ? std::optional<Resources>(resources_from(*resources)) : m.resources;
    return std::make_unique<Loaded>(std::move(m), std::move(in_force), limits, std::move(flag));
}

// Runs `work` on a thread of its own with the GIL released, checking for signals meanwhile; on
// a pending KeyboardInterrupt (or any exception a signal handler raised) it sets `interrupted`,
// waits for the work to stop and raises that exception.
template <class F>
auto interruptible(std::atomic<bool>& interrupted, F&& work) -> decltype(work()) {
    using Result = decltype(work());
    std::packaged_task<Result()> task(std::forward<F>(work));
    std::future<Result> result = task.get_future();
    std::thread worker;
    {
        py::gil_scoped_release released;
        worker = std::thread(std::move(task));
    }
    for (;;) {
        bool ready = false;
        {
            py::gil_scoped_release released;
            ready = result.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready;
        }
        if (ready) break;
        if (PyErr_CheckSignals() != 0) {
            interrupted.store(true);
            {
                py::gil_scoped_release released;
                worker.join();
            }
            throw py::error_already_set();
        }
    }
    {
        py::gil_scoped_release released;
        worker.join();
    }
    return result.get();
}

// The answer of a command: its document, and when no plan exists, why (what the command line
// says on standard error with status 1).
using Answer = std::pair<std::string, std::optional<std::string>>;

// Loading runs on the work thread too: a large model takes a while to read.
std::string check(const Source& model) {
    const Flag flag = new_flag();
    return interruptible(*flag, [&] {
        const std::unique_ptr<Loaded> l = load(model, std::nullopt, Limits{}, flag);
        return check_document(model.is_path ? input_name(model.value) : model.name, l->model, model_warnings(l->feasibility))
            .dump();
    });
}

Answer count(const Source& model, const std::optional<Source>& resources, const std::string& mode, const py::dict& limits) {
    const Limits settings = limits_from(limits);
    const Mode m = mode_named(mode);
    const Flag flag = new_flag();
    return interruptible(*flag, [&]() -> Answer {
        const std::unique_ptr<Loaded> l = load(model, resources, settings, flag);
        const GraphCounts counts = count_full_graph(l->feasibility, m);
        std::optional<std::string> reason;
        if (counts.trees == 0) reason = no_full_plan_reason(l->feasibility, m, counts);
        return {count_document(m, counts), reason};
    });
}

std::string graph(const Source& model, const std::optional<Source>& resources, const std::string& mode, const py::dict& limits) {
    const Limits settings = limits_from(limits);
    const Mode m = mode_named(mode);
    const Flag flag = new_flag();
    return interruptible(*flag, [&] {
        const std::unique_ptr<Loaded> l = load(model, resources, settings, flag);
        check_memory_estimate(l->feasibility, m, graph_node_bytes, graph_hyperarc_bytes);
        AndOrGraph g(l->feasibility, m);
        g.expand_all();
        std::ostringstream out;
        write_graph_json(out, g, CostModel(l->feasibility), document_envelope(schema_id::graph));
        return out.str();
    });
}

Answer rank_full(const Source& model, const std::optional<Source>& resources, const std::string& mode,
                 const std::string& criterion, bool best, std::size_t wanted, const py::dict& limits) {
    const Limits settings = limits_from(limits);
    const Mode m = mode_named(mode);
    const Criterion c = criterion_named(criterion);
    const Flag flag = new_flag();
    return interruptible(*flag, [&]() -> Answer {
        const std::unique_ptr<Loaded> l = load(model, resources, settings, flag);
        const FullPlanRanking r = rank_full_plans(l->feasibility, m, c, wanted, l->limits.deadline(), l->limits.time_limit);
        std::optional<std::string> reason;
        if (r.plans.empty()) reason = no_full_plan_reason(l->feasibility, m);
        return {ranking_document(l->model, c, best, r).dump(), reason};
    });
}

// What a repair is asked for: the faulty parts (replace) or a state file (replan), the extra
// spares and whether spare modules are used.
struct RepairArgs {
    std::vector<std::string> parts;
    std::optional<Source> state;
    std::vector<std::string> spares;
    bool modules = false;
};

RepairArgs repair_args_from(const py::dict& d) {
    RepairArgs a;
    a.parts = d["parts"].cast<std::vector<std::string>>();
    if (!d["state"].is_none()) a.state = to_source(d["state"].cast<py::tuple>());
    a.spares = d["spares"].cast<std::vector<std::string>>();
    a.modules = d["modules"].cast<bool>();
    return a;
}

// A repair's model (the product as it stands, for a replan), its compiled form and the request.
struct Repair {
    std::unique_ptr<Loaded> loaded;
    RepairRequest request;
};

Repair repair_of(const Source& model, const std::optional<Source>& resources, const RepairArgs& a, const Limits& limits,
                 Flag flag) {
    Repair r;
    auto spares = [&](const Model& m) {
        PartSet out;
        for (const std::string& id : a.spares) out.insert(part_named(m, id, arguments, "spares"));
        return out;
    };
    if (!a.state) {
        r.loaded = load(model, resources, limits, std::move(flag));
        for (const std::string& id : a.parts) r.request.faulty.insert(part_named(r.loaded->model, id, arguments, "parts"));
        if (r.request.faulty.empty()) throw InputError(arguments, "parts", "no faulty part given");
        r.request.extra_spares = spares(r.loaded->model);
        r.request.use_modules = a.modules;
        return r;
    }
    const Model original = model_from(model);
    const RepairState state = state_from(*a.state, original);
    std::optional<Resources> in_force = resources ? std::optional<Resources>(resources_from(*resources)) : original.resources;
    r.loaded = std::make_unique<Loaded>(model_now(original, state), resources_now(in_force, state), limits, std::move(flag));
    forbid_failed(r.loaded->feasibility, state);
    r.request = request_from(state, spares(r.loaded->model), a.modules);
    return r;
}

Answer repair_count(const Source& model, const std::optional<Source>& resources, const py::dict& args, const py::dict& limits) {
    const RepairArgs a = repair_args_from(args);
    const Limits settings = limits_from(limits);
    const Flag flag = new_flag();
    return interruptible(*flag, [&]() -> Answer {
        const Repair r = repair_of(model, resources, a, settings, flag);
        const Loaded& l = *r.loaded;
        ReplacePart repair(l.feasibility, r.request);
        const RepairCounts c = repair.count();
        std::optional<std::string> reason;
        if (c.plans == 0) reason = no_repair_plan_reason(l.model, r.request.faulty, repair);
        return {repair_count_document(l.model, r.request.faulty, c), reason};
    });
}

Answer rank_repair(const Source& model, const std::optional<Source>& resources, const py::dict& args,
                   const std::string& criterion, bool best, std::size_t wanted, const py::dict& limits) {
    const RepairArgs a = repair_args_from(args);
    const Limits settings = limits_from(limits);
    const Criterion c = criterion_named(criterion);
    const Flag flag = new_flag();
    return interruptible(*flag, [&]() -> Answer {
        const Repair r = repair_of(model, resources, a, settings, flag);
        const Loaded& l = *r.loaded;
        ReplacePart repair(l.feasibility, r.request);
        const RepairPlanRanking ranking =
            rank_repair_plans(repair, CostModel(l.feasibility), c, wanted, l.limits.deadline(), l.limits.time_limit);
        std::optional<std::string> reason;
        if (ranking.plans.empty()) reason = no_repair_plan_reason(l.model, r.request.faulty, repair);
        return {ranking_document(l.model, r.request.faulty, c, best, ranking).dump(), reason};
    });
}

// Plans one by one, as the lines of --jsonl (without their '\n'), taken in batches so that a
// long list does not start a thread per plan. The parts are built on first use, on the work
// thread, since building a graph's first nodes can be long too.
class PlanStream {
public:
    PlanStream(std::unique_ptr<Loaded> loaded, Mode mode) : loaded_(std::move(loaded)), mode_(mode) {}
    explicit PlanStream(Repair repair) : loaded_(std::move(repair.loaded)), request_(std::move(repair.request)) {}

    [[nodiscard]] std::string head() const {
        return request_ ? repair_plan_list_head(loaded_->model, request_->faulty) : plan_list_head(mode_);
    }

    std::vector<std::string> next(std::size_t most) {
        const std::unique_lock busy = claim();
        return interruptible(*loaded_->interrupted, [&] {
            std::vector<std::string> lines;
            start();
            for (; lines.size() < most; ++listed_) {
                stop_listing_at_limits(loaded_->feasibility.graph_settings(), listed_);
                std::string line;
                if (request_) {
                    auto plan = repair_->next_plan_parts();
                    if (!plan) break;
                    repair_lines_->append_line(line, *plan);
                } else {
                    auto tree = trees_->next();
                    if (!tree) break;
                    tree_lines_->append_line(line, *tree);
                }
                line.pop_back();  // the '\n'
                lines.push_back(std::move(line));
            }
            return lines;
        });
    }

    // Why no plan exists (once the stream has given none).
    std::string why_no_plan() {
        const std::unique_lock busy = claim();
        return interruptible(*loaded_->interrupted, [&] {
            start();
            return request_ ? no_repair_plan_reason(loaded_->model, request_->faulty, *repair_)
                            : no_full_plan_reason(loaded_->feasibility, mode_);
        });
    }

private:
    // The stream runs without the GIL: a second Python thread on the same iterator is refused,
    // as a generator refuses it, instead of driving one enumerator from two threads.
    std::unique_lock<std::mutex> claim() {
        std::unique_lock lock(busy_, std::try_to_lock);
        if (!lock.owns_lock()) throw py::value_error("this plans() iterator is already running in another thread");
        return lock;
    }

    void start() {
        if (writer_) return;
        writer_.emplace(loaded_->model);
        if (request_) {
            repair_.emplace(loaded_->feasibility, *request_);
            repair_lines_.emplace(*writer_);
        } else {
            graph_.emplace(loaded_->feasibility, mode_);
            space_.emplace(*graph_, goals_);
            trees_.emplace(*space_, graph_->root());
            tree_lines_.emplace(*writer_, *graph_);
        }
    }

    std::unique_ptr<Loaded> loaded_;
    Mode mode_ = Mode::assembly;
    std::optional<RepairRequest> request_;
    std::size_t listed_ = 0;
    std::mutex busy_;  // claim()
    std::optional<JsonlWriter> writer_;
    // Full plans.
    std::optional<AndOrGraph> graph_;
    SinglePartGoals goals_;
    std::optional<SearchSpace> space_;
    std::optional<TreeEnumerator> trees_;
    std::optional<TreeJsonlWriter> tree_lines_;
    // Repair plans.
    std::optional<ReplacePart> repair_;
    std::optional<RepairJsonlWriter> repair_lines_;
};

std::unique_ptr<PlanStream> full_plans(const Source& model, const std::optional<Source>& resources, const std::string& mode,
                                       const py::dict& limits) {
    const Limits settings = limits_from(limits);
    const Mode m = mode_named(mode);
    const Flag flag = new_flag();
    return interruptible(*flag, [&] { return std::make_unique<PlanStream>(load(model, resources, settings, flag), m); });
}

std::unique_ptr<PlanStream> repair_plans(const Source& model, const std::optional<Source>& resources, const py::dict& args,
                                         const py::dict& limits) {
    const RepairArgs a = repair_args_from(args);
    const Limits settings = limits_from(limits);
    const Flag flag = new_flag();
    return interruptible(*flag, [&] { return std::make_unique<PlanStream>(repair_of(model, resources, a, settings, flag)); });
}

const char* kind_name(LimitExceeded::Kind k) {
    switch (k) {
        case LimitExceeded::Kind::nodes: return "nodes";
        case LimitExceeded::Kind::time: return "time";
        case LimitExceeded::Kind::memory: return "memory";
        case LimitExceeded::Kind::interrupted: return "interrupted";
    }
    return "";
}

}  // namespace

PYBIND11_MODULE(_aoplan, m) {
    m.doc() = "aoplan's library; use the aoplan package, not this module";
    m.attr("version") = aoplan::version;

    // The exception classes are the package's (python/aoplan/errors.py), looked up when raised
    // (sys.modules holds it): their attributes are set here from the C++ exception.
    py::module_::import("aoplan.errors");
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const InputError& e) {
            const py::object type = py::module_::import("aoplan.errors").attr("InputError");
            const py::object error = type(e.what(), e.file(), e.place());
            PyErr_SetObject(type.ptr(), error.ptr());
        } catch (const LimitExceeded& e) {
            if (e.kind() == LimitExceeded::Kind::interrupted) {
                PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
                return;
            }
            const py::object type = py::module_::import("aoplan.errors").attr("LimitExceeded");
            const py::object error = type(e.what(), kind_name(e.kind()), e.nodes(), e.hyperarcs(), e.seconds());
            PyErr_SetObject(type.ptr(), error.ptr());
        }
    });

    m.def("check", [](const py::tuple& model) { return check(to_source(model)); });
    auto resources = [](const py::object& r) {
        return r.is_none() ? std::optional<Source>() : std::optional<Source>(to_source(r.cast<py::tuple>()));
    };
    m.def("count", [=](const py::tuple& model, const py::object& r, const std::string& mode, const py::dict& limits) {
        return count(to_source(model), resources(r), mode, limits);
    });
    m.def("graph", [=](const py::tuple& model, const py::object& r, const std::string& mode, const py::dict& limits) {
        return graph(to_source(model), resources(r), mode, limits);
    });
    m.def("rank_full", [=](const py::tuple& model, const py::object& r, const std::string& mode, const std::string& criterion,
                           bool best, std::size_t wanted, const py::dict& limits) {
        return rank_full(to_source(model), resources(r), mode, criterion, best, wanted, limits);
    });
    m.def("repair_count", [=](const py::tuple& model, const py::object& r, const py::dict& args, const py::dict& limits) {
        return repair_count(to_source(model), resources(r), args, limits);
    });
    m.def("rank_repair", [=](const py::tuple& model, const py::object& r, const py::dict& args, const std::string& criterion,
                             bool best, std::size_t wanted, const py::dict& limits) {
        return rank_repair(to_source(model), resources(r), args, criterion, best, wanted, limits);
    });
    py::class_<PlanStream>(m, "PlanStream")
        .def_property_readonly("head", &PlanStream::head)
        .def("next", &PlanStream::next)
        .def("why_no_plan", &PlanStream::why_no_plan);
    m.def("full_plans", [=](const py::tuple& model, const py::object& r, const std::string& mode, const py::dict& limits) {
        return full_plans(to_source(model), resources(r), mode, limits);
    });
    m.def("repair_plans", [=](const py::tuple& model, const py::object& r, const py::dict& args, const py::dict& limits) {
        return repair_plans(to_source(model), resources(r), args, limits);
    });
}
